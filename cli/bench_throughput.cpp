#include "cli/bench_throughput.hpp"

#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "batch/results_db.hpp"
#include "cli/bench_io.hpp"
#include "cli/exit_status.hpp"
#include "cli/scenario_input.hpp"
#include "sim/atomic_file.hpp"
#include "sim/temp_dir.hpp"
#include "sim/input_error.hpp"

extern char** environ;

namespace herbert::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

constexpr std::array<int, 2> kJobs = {1, 2};

struct BatchRun {
  double wall_s = 0.0;
  double trials_s = 0.0;  ///< the trials' own wall times, summed (the database's wall_times)
  std::string summary;  ///< the batch's last line, its rate and interval, less the database it names (a temporary one)
};


std::string lastLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

/// Runs this binary's `batch` with stdout and stderr to `log`; throws std::runtime_error unless
/// the batch ran (exit 0, or 3: below its --min-success, every trial still run).
BatchRun runBatch(const std::string& scenario_file, std::int64_t trials, int jobs, const fs::path& out_dir,
                  const fs::path& log) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<std::string> args = {self, "batch", scenario_file, "--trials", std::to_string(trials),
                                   "--jobs", std::to_string(jobs), "--out", out_dir.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const auto started = Clock::now();
  const int spawned = posix_spawn(&pid, self.c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) throw std::runtime_error("cannot start " + self + " batch");
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("lost the batch process");
  BatchRun run;
  run.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  run.summary = lastLine(log);
  run.summary = run.summary.substr(0, run.summary.find(" -> "));
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  if (code != kExitRan && code != kExitBelowMinSuccess)
    throw std::runtime_error("herbert batch --jobs " + std::to_string(jobs) + " exited " + std::to_string(code) + ": " +
                             run.summary);
  for (const batch::TrialRecord& r : batch::ResultsDb((out_dir / "results.sqlite").string(), batch::ResultsDb::Mode::ReadOnly).records())
    run.trials_s += r.wall_time_s;
  return run;
}

struct Throughput {
  std::string scenario;
  std::int64_t trials = 0;
  int repeats = 1;
  long cpus_online = 0;
  std::array<std::vector<double>, 2> wall_s;  ///< every run, by kJobs index
  std::array<double, 2> busy{};               ///< the fastest run's share of jobs x wall time spent in trials
  std::array<std::string, 2> summary;

  std::size_t fastestRun(std::size_t j) const {
    return static_cast<std::size_t>(std::min_element(wall_s[j].begin(), wall_s[j].end()) - wall_s[j].begin());
  }
  double fastest(std::size_t j) const { return wall_s[j][fastestRun(j)]; }
  double trialsPerMinute(std::size_t j) const { return 60.0 * static_cast<double>(trials) / fastest(j); }
  double ratio() const { return trialsPerMinute(1) / trialsPerMinute(0); }
};

ordered_json toJson(const Throughput& t) {
  ordered_json runs = ordered_json::object();
  for (std::size_t j = 0; j < kJobs.size(); ++j)
    runs[std::to_string(kJobs[j])] = {{"wall_s", t.fastest(j)},
                                      {"wall_s_of_each_run", t.wall_s[j]},
                                      {"trials_per_minute", t.trialsPerMinute(j)},
                                      {"workers_busy", t.busy[j]},
                                      {"batch_summary", t.summary[j]}};
  return {{"scenario", t.scenario},
          {"trials", t.trials},
          {"repeats", t.repeats},
          {"cpus_online", t.cpus_online},
          {"jobs", runs},
          {"jobs_2_over_jobs_1", t.ratio()}};
}

std::string table(const Throughput& t) {
  std::ostringstream out;
  out << t.scenario << ": a batch of " << t.trials << " trials with --jobs 1 and --jobs 2 (fastest of " << t.repeats
      << ", alternating), " << t.cpus_online << " CPUs online\n"
      << std::left << std::setw(6) << "jobs" << std::right << std::setw(10) << "wall s" << std::setw(14)
      << "trials/min" << std::setw(16) << "workers busy" << '\n';
  for (std::size_t j = 0; j < kJobs.size(); ++j)
    out << std::left << std::setw(6) << kJobs[j] << std::right << std::fixed << std::setprecision(2) << std::setw(10)
        << t.fastest(j) << std::setw(14) << t.trialsPerMinute(j) << std::setprecision(1) << std::setw(15)
        << 100 * t.busy[j] << "%\n";
  out << std::setprecision(2) << "jobs 2 / jobs 1: " << t.ratio()
      << " (workers idle: start-up, and the batch's end, when one worker has no trial left)\n";
  return out.str();
}

}  // namespace

int benchThroughput(const BenchOptions& options) {
  auto inputs = openBenchInputs(options.scenario_file, options.json_file);
  if (!inputs) return kExitBadInput;
  const scenario::ScenarioDef& def = inputs->def;
  Throughput t;
  t.scenario = def.name;
  t.trials = options.trials.value_or(kThroughputTrials);
  t.repeats = options.repeats.value_or(1);
  t.cpus_online = sysconf(_SC_NPROCESSORS_ONLN);
  const TempDir dir("herbert-throughput");
  for (int round = 0; round < t.repeats; ++round)
    for (std::size_t j = 0; j < kJobs.size(); ++j) {
      const std::string name = "jobs" + std::to_string(kJobs[j]) + "-" + std::to_string(round);
      const BatchRun run = runBatch(options.scenario_file, t.trials, kJobs[j], dir.path() / name,
                                    dir.path() / (name + ".log"));
      t.wall_s[j].push_back(run.wall_s);
      if (t.fastestRun(j) == t.wall_s[j].size() - 1) t.busy[j] = run.trials_s / (kJobs[j] * run.wall_s);
      t.summary[j] = run.summary;
    }
  const std::string json = toJson(t).dump(2);
  writeBenchResults(*inputs, options.json_file, table(t), json);
  return kExitRan;
}

}  // namespace herbert::cli
