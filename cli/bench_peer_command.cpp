#include "cli/bench_peer_command.hpp"

#include <LinearMath/btScalar.h>

#include <array>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "cli/bench_peer_runs.hpp"
#include "cli/bench_stages.hpp"
#include "cli/bench_io.hpp"
#include "cli/exit_status.hpp"
#include "cli/scenario_input.hpp"
#include "cli/seed_option.hpp"
#include "sim/atomic_file.hpp"
#include "sim/input_error.hpp"

namespace herbert::cli {
namespace {

using nlohmann::ordered_json;

/// The runs of each round, in the order they alternate: each engine alone, then with its rays.
enum Run { kBulletPhysics = 0, kBullet, kMujocoPhysics, kMujoco, kRuns };

struct PeerBench {
  std::string scenario;
  std::uint64_t seed = 0;
  double rate_hz = 0.0;
  double seconds = 0.0;
  int repeats = 1;
  int cpu = -1;
  std::array<EngineRun, kRuns> fastest;
  std::array<std::vector<double>, kRuns> all_wall_s;
  StartComparison start;

  /// How many times faster Bullet steps than MuJoCo: MuJoCo's time per step over Bullet's.
  double ratio(Run bullet, Run mujoco, bool cpu_time) const {
    const auto per_step = [&](Run r) { return cpu_time ? fastest[r].cpuUsPerStep() : fastest[r].usPerStep(); };
    return per_step(bullet) > 0.0 ? per_step(mujoco) / per_step(bullet) : 0.0;
  }
};

std::string bulletVersion() {
  const int v = btGetVersion();
  return std::to_string(v / 100) + "." + std::to_string(v % 100);
}

ordered_json runJson(const EngineRun& r, const std::vector<double>& all_wall_s) {
  return {
      {"steps", r.steps},
      {"simulated_s", r.simulated_s},
      {"wall_s", r.wall_s},
      {"wall_s_of_each_run", all_wall_s},
      {"us_per_step", r.usPerStep()},
      {"cpu_s", r.cpu_s},
      {"cpu_us_per_step", r.cpuUsPerStep()},
      {"real_time_factor", r.realTimeFactor()},
      {"build_s", r.build_s},
      {"rays_per_step", r.rays_per_step},
      {"contacts_at_end", r.contacts},
      {"base_moved_m", r.base_moved_m},
  };
}

ordered_json toJson(const PeerBench& b) {
  ordered_json bullet = runJson(b.fastest[kBullet], b.all_wall_s[kBullet]);
  bullet["engine"] = "Bullet " + bulletVersion() + " btMultiBody (double)";
  bullet["stage"] = "physics + one ray per ring IR";
  bullet["solver_iterations"] = b.start.bullet_solver_iterations;
  bullet["solver_tolerance_ns"] = b.start.bullet_solver_tolerance_ns;
  bullet["physics_alone"] = runJson(b.fastest[kBulletPhysics], b.all_wall_s[kBulletPhysics]);
  ordered_json mujoco = runJson(b.fastest[kMujoco], b.all_wall_s[kMujoco]);
  const peer::MujocoModelSummary& m = b.start.mujoco;
  mujoco["engine"] = "MuJoCo " + peer::mujocoVersion();
  mujoco["stage"] = "mj_step (physics + rangefinders)";
  mujoco["physics_alone"] = runJson(b.fastest[kMujocoPhysics], b.all_wall_s[kMujocoPhysics]);
  mujoco["model"] = {{"bodies", m.bodies},         {"joints", m.joints},          {"dofs", m.dofs},
                     {"geoms", m.geoms},           {"rangefinders", m.rangefinders}, {"actuators", m.actuators},
                     {"equalities", m.equalities}, {"solver", m.solver},          {"solver_iterations", m.iterations},
                     {"solver_tolerance", m.tolerance}, {"integrator", m.integrator}, {"cone", m.cone},
                     {"timestep_s", m.timestep_s}};
  std::string warnings;
  for (Run r : {kMujocoPhysics, kMujoco})
    if (!b.fastest[r].warnings.empty()) warnings += (warnings.empty() ? "" : ", ") + b.fastest[r].warnings;
  mujoco["warnings"] = warnings;
  return {
      {"scenario", b.scenario},
      {"seed", b.seed},
      {"physics_rate_hz", b.rate_hz},
      {"seconds", b.seconds},
      {"repeats", b.repeats},
      {"cpu", b.cpu},
      {"bullet", bullet},
      {"mujoco", mujoco},
      {"bullet_over_mujoco_speed", b.ratio(kBullet, kMujoco, false)},
      {"bullet_over_mujoco_speed_cpu", b.ratio(kBullet, kMujoco, true)},
      {"bullet_over_mujoco_speed_physics_alone", b.ratio(kBulletPhysics, kMujocoPhysics, false)},
      {"start_rays", {{"rays", b.start.rays.rays},
                      {"both_hit", b.start.rays.both_hit},
                      {"one_hit", b.start.rays.one_hit},
                      {"max_difference_m", b.start.rays.max_difference_m}}},
  };
}

std::string table(const PeerBench& b) {
  const std::array<std::string, kRuns> labels = {"Bullet " + bulletVersion() + " physics alone", "  + ring rays",
                                                 "MuJoCo " + peer::mujocoVersion() + " physics alone",
                                                 "  + rangefinders"};
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << b.scenario << " seed " << b.seed << ", " << b.seconds
      << " simulated s per run (fastest of " << b.repeats << ", runs alternating) at " << std::setprecision(0)
      << b.rate_hz << " Hz, on " << (b.cpu >= 0 ? "CPU " + std::to_string(b.cpu) : std::string("an unpinned CPU"))
      << '\n';
  out << std::left << std::setw(32) << "engine" << std::right << std::setw(8) << "steps" << std::setw(10) << "wall s"
      << std::setw(10) << "us/step" << std::setw(12) << "cpu us/step" << std::setw(12) << "real time" << std::setw(6)
      << "rays" << std::setw(10) << "contacts" << '\n';
  for (int i = 0; i < kRuns; ++i) {
    const EngineRun& r = b.fastest[i];
    out << std::left << std::setw(32) << labels[i] << std::right << std::setw(8) << r.steps << std::setprecision(3)
        << std::setw(10) << r.wall_s << std::setprecision(1) << std::setw(10) << r.usPerStep() << std::setw(12)
        << r.cpuUsPerStep() << std::setw(11) << r.realTimeFactor() << 'x' << std::setw(6) << r.rays_per_step
        << std::setw(10) << r.contacts << '\n';
  }
  const peer::MujocoModelSummary& m = b.start.mujoco;
  out << std::setprecision(2) << "Bullet / MuJoCo speed, with the rays: " << b.ratio(kBullet, kMujoco, false)
      << " (in CPU time " << b.ratio(kBullet, kMujoco, true) << "); physics alone: "
      << b.ratio(kBulletPhysics, kMujocoPhysics, false) << '\n'
      << "solvers: Bullet sequential impulse, up to " << b.start.bullet_solver_iterations << " sweeps (tolerance "
      << std::scientific << std::setprecision(0) << b.start.bullet_solver_tolerance_ns << std::fixed << " N s); MuJoCo "
      << m.solver << ", up to " << m.iterations << " iterations (tolerance " << std::scientific << std::setprecision(0)
      << m.tolerance << std::fixed << "), " << m.integrator << ", " << m.cone << " cones\n"
      << "MuJoCo model: " << m.bodies << " bodies, " << m.joints << " joints, " << m.geoms << " geoms, " << m.actuators
      << " position servos, " << m.equalities << " equalities, " << m.rangefinders << " rangefinders\n"
      << "start rays: " << b.start.rays.both_hit << " of " << b.start.rays.rays << " hit in both engines, within "
      << std::setprecision(1) << 1e3 * b.start.rays.max_difference_m << " mm; " << b.start.rays.one_hit
      << " hit in one only\n";
  for (Run r : {kMujocoPhysics, kMujoco})
    if (!b.fastest[r].warnings.empty()) out << "MuJoCo warned (" << labels[r] << "): " << b.fastest[r].warnings << '\n';
  return out.str();
}

}  // namespace

CLI::App* addBenchPeerCommand(CLI::App& app, BenchPeerOptions& options) {
  CLI::App* bench = app.add_subcommand(
      "bench-peer", "Step the scenario's scene in Bullet and in MuJoCo on one core and compare their speed");
  bench->add_option("SCENARIO", options.scenario_file, "Scenario file (default scenarios/office.yaml)");
  bench->add_option("--seconds", options.seconds, "Simulated seconds each run steps (default 20)")
      ->check(CLI::PositiveNumber);
  bench->add_option("--repeats", options.repeats, "Rounds of the four runs, the fastest of each reported (default 3)")
      ->check(CLI::Range(1, 100));
  addSeedOption(*bench, options.seed);
  bench->add_option("--json", options.json_file, "Also write the numbers as JSON to FILE ('-': stdout, the table to stderr)");
  bench->footer(
      "Each round runs four: Bullet alone, a fresh trial of the scenario and seed with its commands at their "
      "defaults (base held, arm stopped: `herbert bench`'s physics stage); the same plus one ray per ring IR (30) "
      "along its axis every step; MuJoCo alone (sensors off); and MuJoCo with its rangefinders. "
      "MuJoCo: the same URDF through MuJoCo's URDF compiler, the same world's walls, furniture and cans where the "
      "trial put them, the base and driven joints held by position servos, one rangefinder per ring IR, mj_step "
      "every step. Not equal: the solvers (Bullet's sequential impulse sweeps until no impulse changes by its tolerance, MuJoCo's "
      "Newton to a tolerance), contact models (Bullet's margins and friction product, MuJoCo's soft constraints "
      "and friction maximum, a mesh's convex hull), the rays (Bullet's stop at the IR's reach and pass through "
      "the robot; MuJoCo's are unbounded and pass through the base only), and the trial's own IR cones at 20 Hz "
      "(here one ray per IR each step in both). The process is pinned to one CPU. Exit status: 0 measured, 2 bad input or usage, 1 internal error.");
  return bench;
}

int benchPeer(const BenchPeerOptions& options) {
  auto inputs = openBenchInputs(options.scenario_file, options.json_file);
  if (!inputs) return kExitBadInput;
  const scenario::ScenarioDef& def = inputs->def;

  PeerBench bench;
  bench.scenario = def.name;
  bench.seed = options.seed.value_or(def.seed);
  bench.rate_hz = def.physics_rate_hz;
  bench.seconds = options.seconds;
  bench.repeats = options.repeats;
  bench.cpu = pinToOneCpu();
  try {
    bench.start = compareAtStart(def, bench.seed);
    // Run by run within each round, so a burst of load elsewhere hits every run alike.
    for (int round = 0; round < options.repeats; ++round)
      for (int r = 0; r < kRuns; ++r) {
        const bool rays = r == kBullet || r == kMujoco;
        const EngineRun run = r < kMujocoPhysics ? runBullet(def, bench.seed, options.seconds, rays)
                                                 : runMujoco(def, bench.seed, options.seconds, rays);
        bench.all_wall_s[r].push_back(run.wall_s);
        if (round == 0 || run.wall_s < bench.fastest[r].wall_s) bench.fastest[r] = run;
      }
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }

  const std::string json = toJson(bench).dump(2);
  writeBenchResults(*inputs, options.json_file, table(bench), json);
  return kExitRan;
}

}  // namespace herbert::cli
