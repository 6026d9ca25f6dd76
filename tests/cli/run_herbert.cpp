#include "tests/cli/run_herbert.hpp"

#include <sys/wait.h>

#include <cstdlib>

#include "tests/cli/scratch_dir.hpp"

namespace herbert::test_support {
namespace {

/// One word for /bin/sh, whatever it holds.
std::string quoted(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

CliRun runHerbert(const std::vector<std::string>& args) {
  const ScratchDir capture;
  std::string command = quoted(HERBERT_CLI);
  for (const auto& a : args) command += " " + quoted(a);
  command += " >" + quoted((capture / "out").string()) + " 2>" + quoted((capture / "err").string());
  const int raw = std::system(command.c_str());
  CliRun run;
  if (raw != -1 && WIFEXITED(raw)) run.status = WEXITSTATUS(raw);
  else if (raw != -1 && WIFSIGNALED(raw)) run.status = 128 + WTERMSIG(raw);
  run.out = readFile(capture / "out");
  run.err = readFile(capture / "err");
  return run;
}

}  // namespace herbert::test_support
