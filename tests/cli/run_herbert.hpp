#pragma once
// Runs the built `herbert` binary (HERBERT_CLI) as a separate process, as a user would, and
// captures its exit status and output.

#include <string>
#include <vector>

namespace herbert::test_support {

struct CliRun {
  int status = -1;  ///< the exit status; 128 + signal number if it was killed
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

CliRun runHerbert(const std::vector<std::string>& args);
/// Runs `args` (args[0] the program, looked up in PATH) as runHerbert runs herbert.
CliRun runProgram(const std::vector<std::string>& args);
/// Runs a shell command line, stdout and stderr captured, as runHerbert runs herbert.
CliRun runShell(const std::string& command);
/// One word for /bin/sh, whatever it holds.
std::string shellQuoted(const std::string& word);

}  // namespace herbert::test_support
