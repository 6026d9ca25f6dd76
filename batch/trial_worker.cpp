#include "batch/trial_worker.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "batch/trial_record.hpp"
#include "sim/control_csv.hpp"
#include "sim/trace_csv.hpp"
#include "sim/trial.hpp"

namespace herbert::batch {
namespace {

struct TrialFault {
  std::int64_t index = -1;
  std::string kind;  ///< "abort", "throw" or "hang"
};

std::optional<TrialFault> faultFromEnvironment() {
  const char* text = std::getenv(kTrialFaultVariable);
  if (!text) return std::nullopt;
  const std::string spec = text;
  const auto colon = spec.find(':');
  if (colon == std::string::npos) throw std::runtime_error(std::string(kTrialFaultVariable) + " must be K:abort|throw|hang");
  return TrialFault{std::stoll(spec.substr(0, colon)), spec.substr(colon + 1)};
}

void injectFault(const TrialFault& fault) {
  if (fault.kind == "abort") std::abort();
  if (fault.kind == "throw") throw std::runtime_error("test fault thrown in trial " + std::to_string(fault.index));
  if (fault.kind == "hang")
    for (;;) pause();
}

/// The trial, its trace and control rows kept in traces_dir/<k>/ when there is a traces_dir.
TrialResult runKept(const scenario::ScenarioDef& def, const TrialTask& task, const std::filesystem::path& traces_dir) {
  if (traces_dir.empty()) return runTrial(def, task.seed);
  const std::filesystem::path dir = traces_dir / std::to_string(task.index);
  std::filesystem::create_directories(dir);
  CsvTraceSink trace((dir / "trace.csv").string());
  CsvControlSink control((dir / "control.csv").string());
  TrialResult result = runTrial(def, task.seed, {.trace = &trace, .control = &control});
  trace.close();
  control.close();
  return result;
}

}  // namespace

int serveTrials(const scenario::ScenarioDef& def, const std::filesystem::path& traces_dir) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() == 1) return 1;  // the batch died before the line above took effect
  // Answers go to the pipe that is stdout now; anything else printed goes to stderr, so a stray
  // message can never be read as an answer.
  FILE* answers = fdopen(dup(STDOUT_FILENO), "w");
  if (!answers) return 1;
  dup2(STDERR_FILENO, STDOUT_FILENO);
  const std::optional<TrialFault> fault = faultFromEnvironment();

  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream fields(line);
    TrialTask task;
    if (!(fields >> task.index >> task.seed)) throw std::runtime_error("worker: malformed task line '" + line + "'");
    TrialRecord record;
    try {
      if (fault && fault->index == task.index) injectFault(*fault);
      record = recordOf(task, runKept(def, task, traces_dir));
    } catch (const std::exception& e) {
      record = unfinished(task, kOutcomeCrashed, std::string("trial threw: ") + e.what());
    }
    const std::string json = toJsonLine(record) + "\n";
    if (std::fputs(json.c_str(), answers) < 0 || std::fflush(answers) != 0) return 1;
  }
  std::fclose(answers);
  return 0;
}

}  // namespace herbert::batch
