#pragma once
// `herbert merge OUT.sqlite DB...`: the shards of one batch joined (batch/merge.hpp).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace herbert::cli {

struct MergeOptions {
  std::string out_file;
  std::vector<std::string> inputs;
};

CLI::App* addMergeCommand(CLI::App& app, MergeOptions& options);
int mergeCommand(const MergeOptions& options);

}  // namespace herbert::cli
