#include "cli/bench_command.hpp"

#include <array>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "cli/bench_stages.hpp"
#include "cli/bench_throughput.hpp"
#include "cli/bench_io.hpp"
#include "cli/exit_status.hpp"
#include "cli/seed_option.hpp"
#include "cli/scenario_input.hpp"
#include "sim/atomic_file.hpp"
#include "sim/input_error.hpp"
#include "sim/scenario_def.hpp"

namespace herbert::cli {
namespace {

using nlohmann::ordered_json;
using Stages = TrialLoop::Stages;

constexpr std::array kStages = {Stages::Physics, Stages::Sensors, Stages::Controller, Stages::Everything};
/// What each stage adds to the one before it.
constexpr std::array<const char*, 4> kAdds = {"", "sensors", "controller", "striper"};

struct Bench {
  std::string scenario;
  std::uint64_t seed = 0;
  double rate_hz = 0.0;
  double seconds = 0.0;
  int repeats = 1;
  int cpu = -1;
  double startup_s = 0.0;        ///< the process's first trial (the robot's meshes read by the input check)
  double startup_later_s = 0.0;  ///< one more (every mesh file already parsed, as a batch worker's later trials)
  std::array<StageRun, 4> stages;                  ///< each stage's fastest run
  std::array<std::vector<double>, 4> all_wall_s;  ///< every run's wall time, in order
  double peak_memory_mib = 0.0;

  /// Whether every stage's base ended where the full loop's did: the replay drove one path.
  bool samePath() const {
    const robot::PlanarPose& full = stages[3].end;
    for (const StageRun& s : stages)
      if (s.end.x_m != full.x_m || s.end.y_m != full.y_m || s.end.yaw_rad != full.yaw_rad) return false;
    return true;
  }

  double fullToPhysics() const {
    const double physics = stages[0].realTimeFactor();
    return physics > 0.0 ? stages[3].realTimeFactor() / physics : 0.0;
  }
};

ordered_json toJson(const Bench& b) {
  ordered_json stages = ordered_json::object();
  for (std::size_t i = 0; i < b.stages.size(); ++i) {
    const StageRun& s = b.stages[i];
    stages[std::string(stageName(s.stages))] = {
        {"simulated_s", s.simulated_s},
        {"steps", s.steps},
        {"wall_s", s.wall_s},
        {"wall_s_of_each_run", b.all_wall_s[i]},
        {"cpu_s", s.cpu_s},
        {"real_time_factor", s.realTimeFactor()},
        {"wall_ms_per_simulated_s", s.msPerSimulatedSecond()},
        {"build_s", s.build_s},
        {"base_moved_m", s.base_moved_m},
        {"solver_sweeps_per_step", s.sweepsPerStep()},
        {"solver_capped_share", s.cappedShare()},
    };
  }
  ordered_json increments = ordered_json::object();
  for (std::size_t i = 1; i < b.stages.size(); ++i)
    increments[kAdds[i]] = b.stages[i].msPerSimulatedSecond() - b.stages[i - 1].msPerSimulatedSecond();
  return {
      {"scenario", b.scenario},
      {"seed", b.seed},
      {"physics_rate_hz", b.rate_hz},
      {"solver_iterations", b.stages[3].physics.solver_iterations},
      {"solver_tolerance_ns", b.stages[3].physics.residual_threshold_ns},
      {"seconds", b.seconds},
      {"repeats", b.repeats},
      {"cpu", b.cpu},
      {"stages", stages},
      {"increments_wall_ms_per_simulated_s", increments},
      {"same_path", b.samePath()},
      {"full_to_physics_ratio", b.fullToPhysics()},
      {"startup_s", b.startup_s},
      {"startup_later_s", b.startup_later_s},
      {"peak_memory_mib", b.peak_memory_mib},
  };
}

std::string table(const Bench& b) {
  static constexpr std::array<const char*, 4> kLabels = {"physics alone", "+ sensors (no striper)", "+ controller",
                                                         "+ striper (full loop)"};
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << b.scenario << " seed " << b.seed << ", " << b.seconds
      << " simulated s per stage (fastest of " << b.repeats << ") at " << std::setprecision(0) << b.rate_hz << " Hz, on "
      << (b.cpu >= 0 ? "CPU " + std::to_string(b.cpu) : std::string("an unpinned CPU")) << '\n';
  out << std::left << std::setw(24) << "stage" << std::right << std::setw(10) << "sim s" << std::setw(10) << "wall s"
      << std::setw(12) << "real time" << std::setw(14) << "ms/sim s" << std::setw(14) << "+ ms/sim s" << '\n';
  for (std::size_t i = 0; i < b.stages.size(); ++i) {
    const StageRun& s = b.stages[i];
    out << std::left << std::setw(24) << kLabels[i] << std::right << std::setprecision(3) << std::setw(10)
        << s.simulated_s << std::setw(10) << s.wall_s << std::setprecision(1) << std::setw(11) << s.realTimeFactor()
        << 'x' << std::setw(14) << s.msPerSimulatedSecond();
    if (i > 0) out << std::setw(14) << std::showpos << s.msPerSimulatedSecond() - b.stages[i - 1].msPerSimulatedSecond()
                   << std::noshowpos;
    out << '\n';
  }
  out << std::setprecision(2);
  if (b.samePath())
    out << "every stage drove the full loop's path (its commands replayed): the base moved " << b.stages[3].base_moved_m
        << " m\n";
  else
    out << "WARNING: the stages' bases ended in different places: something other than the commands moved the physics\n";
  const StageRun& full = b.stages[3];
  out << std::setprecision(1) << "solver (full loop): " << full.sweepsPerStep() << " sweeps a step of at most "
      << full.physics.solver_iterations << "; " << 100 * full.cappedShare() << "% of steps stopped there short of "
      << std::scientific << full.physics.residual_threshold_ns << std::fixed << " N s\n";
  out << std::setprecision(2) << "full loop / physics alone: " << b.fullToPhysics() << '\n'
      << std::setprecision(1) << "trial start-up: " << 1e3 * b.startup_s << " ms (a later trial in the process: "
      << 1e3 * b.startup_later_s << " ms); peak memory: " << b.peak_memory_mib
      << " MiB\n";
  return out.str();
}

}  // namespace

CLI::App* addBenchCommand(CLI::App& app, BenchOptions& options) {
  CLI::App* bench = app.add_subcommand(
      "bench", "Measure a trial's real-time factor stage by stage on one core, its start-up time and peak memory");
  bench->add_option("SCENARIO", options.scenario_file, "Scenario file (default scenarios/office.yaml)");
  CLI::Option* seconds = bench->add_option("--seconds", options.seconds, "Simulated seconds each stage runs (default 20)")
      ->check(CLI::PositiveNumber);
  bench->add_option("--repeats", options.repeats,
                    "Runs of each stage (default 3) or, with --throughput, of each batch (default 1), the fastest reported")
      ->check(CLI::Range(1, 100));
  addSeedOption(*bench, options.seed);
  bench->add_option("--json", options.json_file, "Also write the numbers as JSON to FILE ('-': stdout, the table to stderr)");
  CLI::Option* throughput = bench->add_flag(
      "--throughput", options.throughput,
      "Instead: run the scenario's batch (herbert batch) with --jobs 1 and --jobs 2 and compare trials per minute");
  bench->add_option("--trials", options.trials, "With --throughput: trials per batch (default 24)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000}))
      ->needs(throughput);
  throughput->excludes(seconds);
  throughput->excludes(bench->get_option("--seed"));
  bench->footer(
      "Four fresh trials of the same scenario and seed, each stepped for the simulated seconds asked: physics alone, "
      "+ every sensor but the striper, + the controller, + the striper (what `herbert run` does). Every stage applies the "
      "commands the whole trial applied at each step (recorded once, untimed), so all four drive the same path and each "
      "increment is that stage's own cost; the colony still ticks in the last two, its commands unused. Each stage is run "
      "--repeats times and its fastest run reported. A scripted scenario, or a colony that cannot act "
      "on what the striper sees (Seek switched off), does without its sweeps (as in `herbert run`): its last two stages "
      "are the same. The solver line gives its Gauss-Seidel sweeps a step over the full loop (it stops when no "
      "constraint row's impulse changed by more than its tolerance in a sweep, or at its cap). Start-up is the time to "
      "build one trial (world, robot, striper GL context, colony), the process's first and then one more, whose mesh "
      "files are already parsed (as a batch worker's trials after its first). The process is pinned to one CPU. With "
      "--throughput the batches run as child processes, unpinned, into a temporary directory, each timed from start to "
      "exit (start-up, every trial and the database included); rounds alternate --jobs 1 and --jobs 2. Exit status: 0 measured, 2 bad input or usage, 1 internal error.");
  return bench;
}

int benchScenario(const BenchOptions& options) {
  if (options.throughput) return benchThroughput(options);
  auto inputs = openBenchInputs(options.scenario_file, options.json_file);
  if (!inputs) return kExitBadInput;
  const scenario::ScenarioDef& def = inputs->def;

  Bench bench;
  bench.scenario = def.name;
  bench.seed = options.seed.value_or(def.seed);
  bench.rate_hz = def.physics_rate_hz;
  bench.seconds = options.seconds;
  bench.repeats = options.repeats.value_or(3);
  bench.cpu = pinToOneCpu();  // before the first GL context starts its threads
  try {
    bench.startup_s = timeStartUp(def, bench.seed);
    bench.startup_later_s = timeStartUp(def, bench.seed);
    const std::vector<body::ActuatorCommands> applied = recordCommands(def, bench.seed, options.seconds);
    // Round by round, so a burst of load elsewhere on the machine hits every stage alike.
    for (int round = 0; round < bench.repeats; ++round)
      for (std::size_t i = 0; i < kStages.size(); ++i) {
        const StageRun run = runStage(def, bench.seed, kStages[i], options.seconds, applied);
        bench.all_wall_s[i].push_back(run.wall_s);
        if (round == 0 || run.wall_s < bench.stages[i].wall_s) bench.stages[i] = run;
      }
  } catch (const InputError& e) {  // input only the trial itself could find wrong (a mesh, say)
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  bench.peak_memory_mib = peakMemoryMiB();

  const std::string json = toJson(bench).dump(2);
  writeBenchResults(*inputs, options.json_file, table(bench), json);
  return kExitRan;
}

}  // namespace herbert::cli
