#include "cli/merge_command.hpp"

#include <iostream>

#include "batch/merge.hpp"
#include "batch/results_db.hpp"
#include "cli/exit_status.hpp"

namespace herbert::cli {

CLI::App* addMergeCommand(CLI::App& app, MergeOptions& options) {
  CLI::App* merge = app.add_subcommand("merge", "Join the shards of one batch (herbert batch --shard i/n) into one database");
  merge->add_option("OUT", options.out_file, "The database to write; must not exist")->required();
  merge->add_option("DB", options.inputs, "The shards' results.sqlite files")->required();
  merge->footer("Exit status: 0 merged, 2 an input is not a results database, holds another batch, or repeats a trial; 1 internal error.");
  return merge;
}

int mergeCommand(const MergeOptions& options) {
  try {
    const std::size_t trials = batch::mergeDatabases(options.out_file, options.inputs);
    std::cout << options.out_file << ": " << trials << " trials from " << options.inputs.size() << " databases\n";
    return kExitRan;
  } catch (const batch::ResultsDbError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
}

}  // namespace herbert::cli
