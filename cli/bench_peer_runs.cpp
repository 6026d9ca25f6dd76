#include "cli/bench_peer_runs.hpp"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "peer/ring_rays.hpp"
#include "peer/scene_of_trial.hpp"
#include "sim/trial_loop.hpp"

namespace herbert::cli {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double threadCpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::int64_t stepsFor(const scenario::ScenarioDef& scenario, double seconds) {
  return std::max<std::int64_t>(1, std::llround(seconds * scenario.physics_rate_hz));
}

double moved(const robot::PlanarPose& a, const robot::PlanarPose& b) { return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m); }

int bulletContacts(Simulation& sim) {
  btDispatcher& dispatcher = *sim.physics().dynamics().getDispatcher();
  int points = 0;
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) points += dispatcher.getManifoldByIndexInternal(i)->getNumContacts();
  return points;
}

TrialLoop bulletLoop(const scenario::ScenarioDef& scenario, std::uint64_t seed) {
  return TrialLoop(scenario, seed, TrialLoop::Striper::ForTheColony, TrialLoop::Stages::Physics);
}

}  // namespace

EngineRun runBullet(const scenario::ScenarioDef& scenario, std::uint64_t seed, double seconds, bool with_rays) {
  EngineRun run;
  const auto built = Clock::now();
  TrialLoop loop = bulletLoop(scenario, seed);
  const peer::RingRays rays(loop.sensors());
  run.build_s = since(built);
  std::vector<double> ranges_m;
  const robot::PlanarPose start = loop.sim().body().basePose();
  run.steps = stepsFor(scenario, seconds);
  const double cpu_before = threadCpu_s();
  const auto stepping = Clock::now();
  for (std::int64_t i = 0; i < run.steps; ++i) {
    if (const auto bad = loop.step()) throw std::runtime_error(*bad);
    if (with_rays) rays.cast(loop.sim(), ranges_m);
  }
  run.wall_s = since(stepping);
  run.cpu_s = threadCpu_s() - cpu_before;
  run.simulated_s = static_cast<double>(run.steps) * loop.sim().step_s();
  run.rays_per_step = with_rays ? rays.count() : 0;
  run.contacts = bulletContacts(loop.sim());
  run.base_moved_m = moved(start, loop.sim().body().basePose());
  return run;
}

EngineRun runMujoco(const scenario::ScenarioDef& scenario, std::uint64_t seed, double seconds, bool with_rays) {
  EngineRun run;
  const auto built = Clock::now();
  TrialLoop loop = bulletLoop(scenario, seed);  // only read: where the trial puts everything
  peer::MujocoScene scene(peer::peerSceneOf(loop, scenario));
  scene.enableSensors(with_rays);
  run.build_s = since(built);
  const robot::PlanarPose start = scene.basePose();
  run.steps = stepsFor(scenario, seconds);
  const double cpu_before = threadCpu_s();
  const auto stepping = Clock::now();
  for (std::int64_t i = 0; i < run.steps; ++i) scene.step();
  run.wall_s = since(stepping);
  run.cpu_s = threadCpu_s() - cpu_before;
  run.simulated_s = scene.time_s();
  run.rays_per_step = with_rays ? scene.rangefinders() : 0;
  run.contacts = scene.contacts();
  run.base_moved_m = moved(start, scene.basePose());
  run.warnings = scene.warnings();
  return run;
}

StartComparison compareAtStart(const scenario::ScenarioDef& scenario, std::uint64_t seed) {
  TrialLoop loop = bulletLoop(scenario, seed);
  const peer::RingRays rays(loop.sensors());
  const peer::MujocoScene scene(peer::peerSceneOf(loop, scenario));
  StartComparison start;
  start.mujoco = scene.summary();
  const PhysicsWorldDef& solver = loop.sim().physics().def();
  start.bullet_solver_iterations = solver.solver_iterations;
  start.bullet_solver_tolerance_ns = solver.residual_threshold_ns;
  std::vector<double> bullet_m;
  rays.cast(loop.sim(), bullet_m);
  RayAgreement& a = start.rays;
  a.rays = rays.count();
  for (int i = 0; i < a.rays && i < scene.rangefinders(); ++i) {
    const double reach_m = rays.reach_m(i);
    const double mujoco_m = scene.range_m(i);
    const bool bullet_hit = bullet_m[i] >= 0.0, mujoco_hit = mujoco_m >= 0.0 && mujoco_m <= reach_m;
    if (bullet_hit && mujoco_hit) {
      ++a.both_hit;
      a.max_difference_m = std::max(a.max_difference_m, std::abs(bullet_m[i] - mujoco_m));
    } else if (bullet_hit != mujoco_hit) {
      ++a.one_hit;
    }
  }
  return start;
}

}  // namespace herbert::cli
