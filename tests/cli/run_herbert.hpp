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

}  // namespace herbert::test_support
