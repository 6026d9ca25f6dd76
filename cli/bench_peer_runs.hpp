#pragma once
// The two timed runs behind `herbert bench-peer`: a Bullet trial's physics with one ray per ring
// IR each step, and the same scene in MuJoCo with one rangefinder per ring IR, each stepped at
// the scenario's physics rate for the same simulated time. Wall clock: a benchmark may read it.

#include <cstdint>
#include <string>
#include <vector>

#include "peer/mujoco_scene.hpp"
#include "sim/scenario_def.hpp"

namespace herbert::cli {

struct EngineRun {
  std::int64_t steps = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;        ///< of the stepping alone (the scene built before)
  /// CPU time of the stepping thread over the same: less moved than wall time by other
  /// processes taking the core, not by their share of its caches.
  double cpu_s = 0.0;
  double build_s = 0.0;       ///< building the scene (not counted above)
  int rays_per_step = 0;      ///< ring rays (Bullet) or rangefinders (MuJoCo)
  int contacts = 0;           ///< contact points after the last step
  double base_moved_m = 0.0;  ///< how far the held base drifted
  std::string warnings;       ///< MuJoCo's warnings, if any

  double usPerStep() const { return steps > 0 ? 1e6 * wall_s / static_cast<double>(steps) : 0.0; }
  double cpuUsPerStep() const { return steps > 0 ? 1e6 * cpu_s / static_cast<double>(steps) : 0.0; }
  double realTimeFactor() const { return wall_s > 0.0 ? simulated_s / wall_s : 0.0; }
};

/// What the two scenes see at the start, ray by ray: where both hit, how far apart they read.
struct RayAgreement {
  int rays = 0;
  int both_hit = 0;            ///< within the Bullet ray's reach
  int one_hit = 0;             ///< one engine hit within that reach, the other did not
  double max_difference_m = 0.0;
};

/// Steps a fresh Bullet trial (TrialLoop, physics stage), with its ring rays or without. Throws
/// InputError, std::runtime_error if the physics diverges.
EngineRun runBullet(const scenario::ScenarioDef& scenario, std::uint64_t seed, double seconds, bool with_rays);
/// Steps the MuJoCo scene of a fresh trial of the same scenario and seed, its sensors (the
/// rangefinders) on or off. Throws as runBullet.
EngineRun runMujoco(const scenario::ScenarioDef& scenario, std::uint64_t seed, double seconds, bool with_rays);

/// Both scenes as built, before a step: their ring ranges side by side and their make-up.
struct StartComparison {
  RayAgreement rays;
  peer::MujocoModelSummary mujoco;
  int bullet_solver_iterations = 0;
  double bullet_solver_tolerance_ns = 0.0;  ///< the impulse change below which its sweeps stop
};
StartComparison compareAtStart(const scenario::ScenarioDef& scenario, std::uint64_t seed);

}  // namespace herbert::cli
