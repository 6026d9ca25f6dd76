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

std::vector<body::ActuatorCommands> recordCommands(const scenario::ScenarioDef& scenario, std::uint64_t seed,
                                                   double seconds_asked) {
  TrialLoop loop(scenario, seed);
  const auto last_step = static_cast<std::int64_t>(std::llround(seconds_asked / loop.sim().step_s()));
  std::vector<body::ActuatorCommands> applied;
  applied.reserve(static_cast<std::size_t>(last_step));
  for (std::int64_t k = 0; k < last_step; ++k) {
    applied.push_back(loop.commands());
    loop.runTo(static_cast<double>(k + 1) * loop.sim().step_s());
  }
  return applied;
}

StageRun runStage(const scenario::ScenarioDef& scenario, std::uint64_t seed, TrialLoop::Stages stages, double seconds_asked,
                  std::vector<body::ActuatorCommands> applied) {
  StageRun run;
  run.stages = stages;
  const auto built = Clock::now();
  TrialLoop loop(scenario, seed, TrialLoop::Striper::ForTheColony, stages);
  loop.replay(std::move(applied));
  run.build_s = seconds(Clock::now() - built);
  const auto start = loop.sim().body().basePose();
  const std::int64_t first_step = loop.sim().steps();
  const SolverWork work_before = loop.sim().physics().solverWork();
  const double cpu_before = processCpu_s();
  const auto stepping = Clock::now();
  loop.runTo(seconds_asked);
  run.wall_s = seconds(Clock::now() - stepping);
  run.cpu_s = processCpu_s() - cpu_before;
  run.steps = loop.sim().steps() - first_step;
  const SolverWork work_after = loop.sim().physics().solverWork();
  run.physics = loop.sim().physics().def();
  run.solver = {work_after.steps - work_before.steps, work_after.sweeps - work_before.sweeps,
                work_after.capped - work_before.capped};
  run.simulated_s = static_cast<double>(run.steps) * loop.sim().step_s();
  const auto end = loop.sim().body().basePose();
  run.end = end;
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
