// The colony driving the simulated Herbert (issue 5's closed-loop checks), each from a scenario
// in tests/data/colony with some levels of competence switched off, judged from the trial's
// outcome, the who-is-in-charge trace and the physics.

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "sim/scenario_def.hpp"
#include "sim/simulation.hpp"
#include "sim/trial.hpp"
#include "sim_fixtures.hpp"

namespace herbert {
namespace {

/// The who-is-in-charge rows, kept in memory.
struct ControlLog final : ControlSink {
  std::vector<ControlRow> rows;
  void row(const ControlRow& r) override { rows.push_back(r); }

  /// The modules that drove `wire`, in the order they took it (repeats collapsed).
  std::vector<std::string> owners(const std::string& wire) const {
    std::vector<std::string> out;
    for (const auto& r : rows)
      for (const auto& w : r.in_charge)
        if (w.wire == wire && !w.module.empty() && (out.empty() || out.back() != w.module)) out.push_back(w.module);
    return out;
  }
};

/// Whether `sequence` appears in order (not necessarily adjacent) in `owners`.
bool inOrder(const std::vector<std::string>& owners, const std::vector<std::string>& sequence) {
  auto at = owners.begin();
  for (const auto& want : sequence) {
    at = std::find(at, owners.end(), want);
    if (at == owners.end()) return false;
  }
  return true;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += s + " ";
  return out;
}

/// Watches every step for the robot touching anything but the floor, and keeps the last readings.
struct Watch final : TrialObserver {
  int touches = 0;
  std::string first_touch;
  body::SensorReadings last;
  double max_pitch_rad = 0;
  void begin(const Simulation&) override {}
  void afterStep(const Simulation& sim, const LoopView& view) override {
    last = view.readings;
    auto& world = const_cast<Simulation&>(sim).physics().dynamics();
    btDispatcher* dispatcher = world.getDispatcher();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      const bool robot0 = btMultiBodyLinkCollider::upcast(manifold->getBody0()) != nullptr;
      const bool robot1 = btMultiBodyLinkCollider::upcast(manifold->getBody1()) != nullptr;
      if (robot0 == robot1) continue;  // the world with itself, or the robot with itself
      const btCollisionObject* other = robot0 ? manifold->getBody1() : manifold->getBody0();
      if (!other->isStaticObject()) continue;
      for (int k = 0; k < manifold->getNumContacts(); ++k) {
        const btManifoldPoint& p = manifold->getContactPoint(k);
        // The floor is the plane z = 0; nothing of the robot rests on it (the base rides on
        // its virtual planar joints).
        if (p.getDistance() <= 0.0 && p.getPositionWorldOnA().z() > 0.005) {
          if (touches++ == 0)
            first_touch = "at t=" + std::to_string(sim.time_s()) + " s, z=" + std::to_string(p.getPositionWorldOnA().z());
          break;
        }
      }
    }
  }
};

/// The base's heading and who drives its rotation, every step.
struct Turns final : TrialObserver {
  struct Sample {
    double time_s, yaw_rad;
    std::string rotate;  ///< the module in charge of the rotate wire, "" for none
  };
  std::vector<Sample> samples;
  void begin(const Simulation&) override {}
  void afterStep(const Simulation& sim, const LoopView& view) override {
    Sample s{sim.time_s(), sim.body().basePose().yaw_rad, ""};
    for (const auto& w : view.in_charge)
      if (w.wire == "rotate") s.rotate = w.module;
    samples.push_back(s);
  }
  /// How far the base turned from the start of the `n`th run of `module` on the rotate wire
  /// (0 first) to `settle_s` after it ended, in degrees; nullopt if there was no such run.
  std::optional<double> pulseTurnDeg(const std::string& module, int n, double settle_s) const {
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (samples[i].rotate != module || (i > 0 && samples[i - 1].rotate == module) || n-- > 0) continue;
      std::size_t end = i;
      while (end < samples.size() && samples[end].rotate == module) ++end;
      if (end == samples.size()) return std::nullopt;
      std::size_t after = end;
      while (after + 1 < samples.size() && samples[after].time_s < samples[end].time_s + settle_s) ++after;
      return (samples[after].yaw_rad - samples[i].yaw_rad) * 180 / M_PI;
    }
    return std::nullopt;
  }
};

TEST(ClosedLoop, EachAlignPulseTurnsTheBaseAboutFiveDegrees) {
  // Seek alone, the can 8 degrees to the right: ALIGN's "brief rotation pulse" per scan (4.3).
  // 3.6: "the minimum achievable turn is about 5 degrees", and ALIGN's pulse is the shortest
  // the base can make. Expected: each of the first two pulses turns it right by 4.5 degrees
  // within 1.5 (measured 0.7 s after the pulse, when the base has stopped and before the next
  // scan); a pulse the base's command period and deceleration stretch turns it 9.
  const auto scenario = scenario::loadScenario(test::sourcePath("tests/data/colony/align.yaml"));
  Turns turns;
  runTrial(scenario, scenario.seed, {.observer = &turns});
  for (int n = 0; n < 2; ++n) {
    const std::optional<double> turned = turns.pulseTurnDeg("ALIGN", n, 0.7);
    ASSERT_TRUE(turned) << "no ALIGN pulse " << n;
    EXPECT_NEAR(*turned, -4.5, 1.5) << "pulse " << n;
  }
}

TEST(ClosedLoop, TheArmDeploysFindsTheBenchSkimsAlongItAndGraspsTheCan) {
  // Local, Skim, Park, Path (with Grip and Cradle) on; every base level off. The can stands
  // 0.65 m from the robot's axis, inside the workspace; the hand lands on the bench short of it
  // and skims along the top to it (3.4, figure 3-14).
  const auto scenario = scenario::loadScenario(test::sourcePath("tests/data/colony/arm-bench.yaml"));
  ControlLog log;
  const TrialResult r = runTrial(scenario, scenario.seed, {.control = &log});
  EXPECT_EQ(r.outcome, Outcome::Success) << r.reason;
  const auto arm = log.owners("arm");
  // Deploy (ENGARDE), find the top (DESCEND until the wrist switch, then UNCRASH lifts off it),
  // skim out along it (SURFACE), stop on the finger beam (STOP), lift the can (HOIST).
  EXPECT_TRUE(inOrder(arm, {"ENGARDE", "DESCEND", "UNCRASH", "SURFACE", "STOP", "HOIST"})) << join(arm);
  EXPECT_TRUE(inOrder(log.owners("fingers_close"), {"GRAB"}));
}

TEST(ClosedLoop, TheHandGrabsACanPlacedBetweenTheFingers) {
  // Only Grip: the can stands on a post between the parked, open jaws, across the finger beam.
  // GRAB closes them (3.3) until they stop on the can: 66 mm apart (its diameter), give or take
  // 4 mm of pad compression and servo error.
  const auto scenario = scenario::loadScenario(test::sourcePath("tests/data/colony/grip.yaml"));
  ControlLog log;
  Watch watch;
  const TrialResult r = runTrial(scenario, scenario.seed, {.control = &log, .observer = &watch});
  EXPECT_EQ(r.outcome, Outcome::Success) << r.reason;
  EXPECT_TRUE(watch.last.hand.finger_beam_broken);
  EXPECT_NEAR(watch.last.arm.raw.finger_separation_m, 0.066, 0.004);
  EXPECT_TRUE(watch.last.arm.force.force_hi);  // squeezing noticeably (figure 3-7)
  EXPECT_TRUE(inOrder(log.owners("fingers_close"), {"GRAB"})) << join(log.owners("fingers_close"));
}

TEST(ClosedLoop, ACutWireOrASwitchedOffBoardTakesItsBehaviorOut) {
  // The Grip scenario again: with the finger beam's wire cut GRAB never sees the can, and with
  // the grip board switched off nothing drives the fingers; either way the jaws stay fully open
  // (108 mm, less 2 mm of servo error).
  auto scenario = scenario::loadScenario(test::sourcePath("tests/data/colony/grip.yaml"));
  for (auto cut : {true, false}) {
    scenario.controller.failed_wires = cut ? std::vector<std::string>{"finger_beam"} : std::vector<std::string>{};
    scenario.controller.boards_off = cut ? std::vector<std::string>{} : std::vector<std::string>{"grip"};
    ControlLog log;
    Watch watch;
    runTrial(scenario, scenario.seed, {.control = &log, .observer = &watch});
    EXPECT_NEAR(watch.last.arm.raw.finger_separation_m, 0.108, 0.002) << (cut ? "wire cut" : "board off");
    EXPECT_TRUE(watch.last.hand.finger_beam_broken);  // the can is there all the same
    const auto closers = log.owners("fingers_close");
    EXPECT_EQ(std::count(closers.begin(), closers.end(), "GRAB"), 0) << join(closers);
  }
}

TEST(ClosedLoop, TheBaseMakesItsWayAlongTheCorridorWithoutTouchingAnything) {
  // Stall, Avoid and Thigmo (5.2) for 20 s from beside the corridor's south wall: along the
  // corridor up to the mail door, into which HUG turns him at about 22 s (the door experiment,
  // scenarios/experiments/door.yaml, is where passing doors is judged).
  const auto scenario = scenario::loadScenario(test::sourcePath("tests/data/colony/wall-follow.yaml"));
  ControlLog log;
  Watch watch;
  TrialHooks hooks{.control = &log, .observer = &watch};
  struct Track final : TraceSink {
    double max_x = -1e9;
    void begin(const TraceHeader&) override {}
    void frame(const TraceFrame& f) override { max_x = std::max(max_x, f.base_x_m); }
  } track;
  hooks.trace = &track;
  const TrialResult r = runTrial(scenario, scenario.seed, hooks);
  EXPECT_EQ(r.outcome, Outcome::Success) << r.reason;
  EXPECT_DOUBLE_EQ(r.sim_time_s, 20.0);
  EXPECT_EQ(watch.touches, 0) << watch.first_touch;
  // TREK drives on: at least 3 m along the corridor in 20 s (0.25 m/s at most: 5 m).
  EXPECT_GE(track.max_x - scenario.start.at_m.x(), 3.0);
  // VEER keeps the wall out of the front quadrant.
  const auto rotate = log.owners("rotate");
  EXPECT_NE(std::find(rotate.begin(), rotate.end(), "VEER"), rotate.end()) << join(rotate);
}

}  // namespace
}  // namespace herbert
