#include "sim/trial.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <xxhash.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "sensors/sensor_set.hpp"
#include "sim/colony_brain.hpp"
#include "sim/trial_judge.hpp"
#include "sim/trial_loop.hpp"
#include "sim/robot_description.hpp"
#include "sim/scheduler.hpp"
#include "sim/simulation.hpp"
#include "sim/world_def.hpp"

namespace herbert {

std::string_view toString(Outcome outcome) {
  switch (outcome) {
    case Outcome::Success: return "success";
    case Outcome::Failure: return "failure";
    case Outcome::Timeout: return "timeout";
    case Outcome::PhysicsError: return "physics_error";
  }
  return "unknown";
}

namespace {

using namespace scenario;

/// How often the end conditions are judged: often enough to stop promptly, cheap enough to ignore.
constexpr double kJudgePeriod_s = 0.1;

/// Streams every recorded number, bit for bit, into an XXH3-64 digest.
class Digest {
 public:
  Digest() : state_(XXH3_createState()) { XXH3_64bits_reset(state_.get()); }
  void add(double v) { XXH3_64bits_update(state_.get(), &v, sizeof v); }
  std::string hex() const {
    char out[17];
    std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(XXH3_64bits_digest(state_.get())));
    return out;
  }

 private:
  struct Free {
    void operator()(XXH3_state_t* s) const { XXH3_freeState(s); }
  };
  std::unique_ptr<XXH3_state_t, Free> state_;
};

TraceFrame record(const Simulation& sim) {
  TraceFrame f;
  f.time_s = sim.time_s();
  const auto pose = sim.body().basePose();
  f.base_x_m = pose.x_m;
  f.base_y_m = pose.y_m;
  f.base_yaw_rad = pose.yaw_rad;
  for (const auto& j : sim.body().movableJoints()) f.joint_positions.push_back(sim.body().jointPosition(j));
  const Eigen::Vector3d tips = sim.fingertipCentre();
  f.hand_x_m = tips.x();
  f.hand_y_m = tips.y();
  f.hand_z_m = tips.z();
  f.hand_pitch_rad = sim.handPitch();
  for (const auto& can : sim.world().cans()) {
    const btVector3 p = can.body->getWorldTransform().getOrigin();
    f.cans.insert(f.cans.end(), {p.x(), p.y(), p.z(), Simulation::tilt(can)});
  }
  return f;
}

void digest(Digest& d, const TraceFrame& f) {
  for (double v : {f.time_s, f.base_x_m, f.base_y_m, f.base_yaw_rad, f.hand_x_m, f.hand_y_m, f.hand_z_m, f.hand_pitch_rad})
    d.add(v);
  for (double v : f.joint_positions) d.add(v);
  for (double v : f.cans) d.add(v);
}

/// Latches the script's steps that are due by the simulation's time.
std::string at(double t_s) {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << " at t=" << t_s << " s";
  return out.str();
}

}  // namespace

robot::PlanarPose drawStart(const scenario::StartPose& s, Rng& placements) {
  robot::PlanarPose p{s.at_m.x(), s.at_m.y(), s.heading_rad};
  if (!s.choices_m.empty()) {
    const auto n = static_cast<double>(s.choices_m.size());
    const auto pick = std::min(s.choices_m.size() - 1, static_cast<std::size_t>(uniform(placements, 0.0, n)));
    p.x_m = s.choices_m[pick].x();
    p.y_m = s.choices_m[pick].y();
  }
  if (s.region_max_m) {
    p.x_m = uniform(placements, s.at_m.x(), s.region_max_m->x());
    p.y_m = uniform(placements, s.at_m.y(), s.region_max_m->y());
  }
  if (s.heading_max_rad) p.yaw_rad = uniform(placements, s.heading_rad, *s.heading_max_rad);
  return p;
}

void playScript(const std::vector<scenario::ScriptStep>& script, std::size_t& next_step, const Simulation& sim,
                body::ActuatorCommands& commands) {
  while (next_step < script.size() && script[next_step].at_s <= sim.time_s() + 0.5 * sim.step_s()) {
    const auto& s = script[next_step++];
    if (s.translate) commands.translate = *s.translate;
    if (s.rotate) commands.rotate = *s.rotate;
    if (s.arm) commands.arm = *s.arm;
    if (s.fingers) commands.fingers = *s.fingers;
  }
}

TrialResult runTrial(const ScenarioDef& scenario, std::uint64_t seed, const TrialHooks& hooks) {
  // A filmed colony shows the LOVPs' report whether or not it reads it; a script never had one.
  const bool filmed_colony = hooks.observer && scenario.controller.kind == scenario::ControllerKind::Colony;
  TrialLoop loop(scenario, seed, filmed_colony ? TrialLoop::Striper::Always : TrialLoop::Striper::ForTheColony);
  Simulation& sim = loop.sim();
  TrialResult result;
  result.scenario = scenario.name;
  result.seed = seed;
  const int recorder = loop.clock().add("recorder", 1.0 / scenario.trace_rate_hz);
  const int judge = loop.clock().add("judge", kJudgePeriod_s);
  if (hooks.trace) {
    TraceHeader header;
    header.joint_names = sim.body().movableJoints();
    for (const auto& can : sim.world().cans()) header.can_names.push_back(can.name);
    hooks.trace->begin(header);
  }
  if (hooks.observer) hooks.observer->begin(sim);
  Digest trace_digest;
  Judge judging(scenario, sim);
  const auto total_steps = static_cast<std::int64_t>(std::llround(scenario.duration_s / sim.step_s()));
  static const std::vector<InCharge> kScripted;
  static const std::vector<std::string> kNoModules;
  static const std::optional<vision::CanReport> kNoCan;

  auto finish = [&](Outcome outcome, std::string reason) {
    result.outcome = outcome;
    result.reason = std::move(reason);
    result.sim_time_s = sim.time_s();
    result.steps = sim.steps();
    result.trace_digest = trace_digest.hex();
    result.measures = judging.measures();
    return result;
  };

  for (std::int64_t step = 0;; ++step) {
    if (loop.clock().due(recorder, step)) {
      const TraceFrame frame = record(sim);
      digest(trace_digest, frame);
      if (hooks.trace) hooks.trace->frame(frame);
    }
    if (loop.clock().due(judge, step) || step == total_steps) {
      if (auto fell = judging.failure()) return finish(Outcome::Failure, *fell + at(sim.time_s()));
      const auto unmet = judging.unmet();
      if (!unmet && (scenario.stop_on_success || step == total_steps) && !scenario.success.empty())
        return finish(Outcome::Success, "every success criterion held" + at(sim.time_s()));
      if (step == total_steps)
        return scenario.success.empty()
                   ? finish(Outcome::Success, "ran its full duration")
                   : finish(Outcome::Timeout, "the duration ran out: " + *unmet + at(sim.time_s()));
    }
    if (auto bad = loop.step()) return finish(Outcome::PhysicsError, *bad + at(sim.time_s()));
    judging.afterStep();
    const auto& brain = loop.brain();
    if (brain && brain->changed() && hooks.control)
      hooks.control->row({sim.time_s(), brain->inCharge(), brain->active()});
    if (hooks.observer)
      hooks.observer->afterStep(sim, {loop.sensors().readings(), brain ? brain->inCharge() : kScripted,
                                      brain ? brain->active() : kNoModules, brain ? brain->lastCan() : kNoCan});
  }
}

body::SensorReadings senseAt(const ScenarioDef& scenario, std::uint64_t seed, double at_s) {
  TrialLoop loop(scenario, seed);
  loop.runTo(at_s);
  loop.sensors().sampleAll(loop.sim());
  return loop.sensors().readings();
}

}  // namespace herbert
