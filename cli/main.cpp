// herbert: the command line of the Herbert simulator.
//   herbert run SCENARIO [--seed N] [--out DIR]
//   herbert check FILE...
// Exit status (exit_status.hpp): 0 ran, 2 bad input or usage, 1 internal error. No exception
// leaves main.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli/check_command.hpp"
#include "cli/exit_status.hpp"
#include "cli/run_command.hpp"

namespace {

int dispatch(int argc, char** argv) {
  using namespace herbert::cli;
  CLI::App app{"Herbert: a physics simulation of Connell's can-collecting robot (MIT AI-TR 1151, 1989)", "herbert"};
  app.require_subcommand(1);
  // Each subcommand: its options, and the action run once parsing has picked it.
  int status = kExitInternalError;
  RunOptions run_options;
  addRunCommand(app, run_options)->final_callback([&] { status = runScenario(run_options); });
  CheckOptions check_options;
  addCheckCommand(app, check_options)->final_callback([&] { status = checkFiles(check_options); });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a ParseError too, with status 0; every real usage error becomes 2.
    return app.exit(e) == 0 ? kExitRan : kExitBadInput;
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return dispatch(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "herbert: internal error: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "herbert: internal error: unknown exception\n";
  }
  return herbert::cli::kExitInternalError;
}
