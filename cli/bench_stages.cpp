#include "cli/bench_stages.hpp"

#include <sched.h>
#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cmath>

namespace herbert::cli {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

double processCpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

std::string_view stageName(TrialLoop::Stages stages) {
  switch (stages) {
    case TrialLoop::Stages::Physics: return "physics";
    case TrialLoop::Stages::Sensors: return "sensors";
    case TrialLoop::Stages::Controller: return "controller";
    case TrialLoop::Stages::Everything: return "full";
  }
  return "unknown";
}

StageRun runStage(const scenario::ScenarioDef& scenario, std::uint64_t seed, TrialLoop::Stages stages, double seconds_asked) {
  StageRun run;
  run.stages = stages;
  const auto built = Clock::now();
  TrialLoop loop(scenario, seed, TrialLoop::Striper::ForTheColony, stages);
  run.build_s = seconds(Clock::now() - built);
  const auto start = loop.sim().body().basePose();
  const std::int64_t first_step = loop.sim().steps();
  const double cpu_before = processCpu_s();
  const auto stepping = Clock::now();
  loop.runTo(seconds_asked);
  run.wall_s = seconds(Clock::now() - stepping);
  run.cpu_s = processCpu_s() - cpu_before;
  run.steps = loop.sim().steps() - first_step;
  run.simulated_s = static_cast<double>(run.steps) * loop.sim().step_s();
  const auto end = loop.sim().body().basePose();
  run.base_moved_m = std::hypot(end.x_m - start.x_m, end.y_m - start.y_m);
  return run;
}

double timeStartUp(const scenario::ScenarioDef& scenario, std::uint64_t seed) {
  const auto started = Clock::now();
  const TrialLoop loop(scenario, seed);
  return seconds(Clock::now() - started);
}

double peakMemoryMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

int pinToOneCpu() {
  const int cpu = sched_getcpu();
  if (cpu < 0) return -1;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  return sched_setaffinity(0, sizeof one, &one) == 0 ? cpu : -1;
}

}  // namespace herbert::cli
