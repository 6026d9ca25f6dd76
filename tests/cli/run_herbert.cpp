#include "tests/cli/run_herbert.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "tests/cli/scratch_dir.hpp"

namespace herbert::test_support {

std::string shellQuoted(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

CliRun runShell(const std::string& command) {
  const ScratchDir capture;
  const std::string line =
      command + " >" + shellQuoted((capture / "out").string()) + " 2>" + shellQuoted((capture / "err").string());
  const int raw = std::system(line.c_str());
  CliRun run;
  if (raw != -1 && WIFEXITED(raw)) run.status = WEXITSTATUS(raw);
  else if (raw != -1 && WIFSIGNALED(raw)) run.status = 128 + WTERMSIG(raw);
  run.out = readFile(capture / "out");
  run.err = readFile(capture / "err");
  return run;
}

CliRun runProgram(const std::vector<std::string>& args) {
  std::string command;
  for (const auto& a : args) command += (command.empty() ? "" : " ") + shellQuoted(a);
  return runShell(command);
}

CliRun runHerbert(const std::vector<std::string>& args) {
  std::vector<std::string> words = {HERBERT_CLI};
  words.insert(words.end(), args.begin(), args.end());
  return runProgram(words);
}

}  // namespace herbert::test_support
