// Whole trials through runTrial: the shipped scripted scenarios do what their comments say,
// and a trial is a pure function of its scenario and seed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/trial.hpp"
#include "sim/trial_loop.hpp"
#include "sim_fixtures.hpp"

namespace herbert {
namespace {

TEST(Trial, SmokeScriptPicksUpTheCanFromTheBench) {
  const auto scenario = scenario::loadScenario(test::sourcePath("scenarios/smoke.yaml"));
  const TrialResult r = runTrial(scenario, scenario.seed);
  EXPECT_EQ(r.outcome, Outcome::Success) << r.reason;
  EXPECT_LT(r.sim_time_s, scenario.duration_s);  // stops as soon as the can is held
}

TEST(Trial, ScriptedOfficeScenarioFetchesTheBenchCan) {
  const auto scenario = scenario::loadScenario(test::sourcePath("scenarios/office-scripted.yaml"));
  const TrialResult r = runTrial(scenario, scenario.seed);
  EXPECT_EQ(r.outcome, Outcome::Success) << r.reason;
}

TEST(Trial, SameScenarioAndSeedGiveTheSameDigestInOneProcess) {
  const auto scenario = scenario::loadScenario(test::sourcePath("scenarios/random-start.yaml"));
  const TrialResult a = runTrial(scenario, 11);
  const TrialResult b = runTrial(scenario, 11);
  EXPECT_EQ(a.trace_digest, b.trace_digest);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_NE(runTrial(scenario, 12).trace_digest, a.trace_digest);  // another start pose is drawn
}

TEST(Trial, RunsAtTheScenarioPhysicsRate) {
  auto scenario = scenario::loadScenario(test::sourcePath("scenarios/random-start.yaml"));
  scenario.physics_rate_hz = 480;
  scenario.duration_s = 1.0;
  const TrialResult r = runTrial(scenario, 1);
  EXPECT_EQ(r.steps, 480);  // 1 s at 480 Hz
  EXPECT_NEAR(r.sim_time_s, 1.0, 1e-12);
}

/// Counts the steps after which the LOVPs had a report; watches nothing else.
struct CanReportCounter : TrialObserver {
  int with_report = 0;
  void begin(const Simulation&) override {}
  void afterStep(const Simulation&, const LoopView& view) override { with_report += view.last_can.has_value(); }
};

/// The who-is-in-charge rows as text, to compare two runs.
struct ControlText : ControlSink {
  std::string text;
  void row(const ControlRow& row) override {
    text += std::to_string(row.time_s);
    for (const InCharge& c : row.in_charge) text += " " + c.wire + "=" + c.module;
    for (const std::string& a : row.active) text += " " + a;
    text += "\n";
  }
};

// The Swivel experiment switches Seek off, so no module that runs reads the LOVPs' reports: the
// colony's trial makes no striper sweep, and its trace digest and control rows are those of the
// same trial sweeping as a video does (the LOVPs reported after 1.1 s there: expected at least
// one step with a report). The office colony, Seek on, sweeps.
TEST(Trial, AColonyThatCannotSeeCansDoesWithoutTheStriper) {
  auto swivel = scenario::loadScenario(test::sourcePath("scenarios/experiments/swivel.yaml"));
  swivel.duration_s = 20.0;  // ENGARDE and DESCEND have moved the arm by then
  {
    TrialLoop loop(swivel, swivel.seed);
    loop.runTo(3.0);
    EXPECT_FALSE(loop.striper()->lastSweep().has_value());
    EXPECT_FALSE(loop.striper()->hasContext());  // its workspace calibration needs no rendering
  }
  ControlText alone_control, watched_control;
  CanReportCounter counter;
  const TrialResult alone = runTrial(swivel, swivel.seed, {.control = &alone_control});
  const TrialResult watched = runTrial(swivel, swivel.seed, {.control = &watched_control, .observer = &counter});
  EXPECT_EQ(alone.trace_digest, watched.trace_digest);
  EXPECT_EQ(alone_control.text, watched_control.text);
  EXPECT_GT(counter.with_report, 0);

  const auto office = scenario::loadScenario(test::sourcePath("scenarios/office.yaml"));
  TrialLoop loop(office, office.seed);
  EXPECT_TRUE(loop.striper()->hasContext());  // made with the trial, not at its first sweep
  loop.runTo(1.2);
  EXPECT_TRUE(loop.striper()->lastSweep().has_value());
}

// `herbert bench` times each stage on the whole trial's path by replaying its commands. That
// path is reproduced exactly (the trial is deterministic; sensors and striper do not touch the
// physics): expected bit-identical end poses. Without the replay the physics stage holds the base
// where it started (expected: ends elsewhere, the office colony drives 0.13 m in 10 s).
TEST(Trial, ReplayingATrialsCommandsDrivesItsPathInEveryStage) {
  const auto office = scenario::loadScenario(test::sourcePath("scenarios/office.yaml"));
  constexpr double kSeconds = 10.0;
  std::vector<body::ActuatorCommands> applied;
  TrialLoop full(office, office.seed);
  while (full.sim().time_s() < kSeconds - 0.5 * full.sim().step_s()) {
    applied.push_back(full.commands());
    ASSERT_FALSE(full.step().has_value());
  }
  const robot::PlanarPose end = full.sim().body().basePose();
  const auto endOf = [&](TrialLoop::Stages stages, bool replayed) {
    TrialLoop loop(office, office.seed, TrialLoop::Striper::ForTheColony, stages);
    if (replayed) loop.replay(applied);
    loop.runTo(kSeconds);
    return loop.sim().body().basePose();
  };
  for (const TrialLoop::Stages stages : {TrialLoop::Stages::Physics, TrialLoop::Stages::Sensors,
                                         TrialLoop::Stages::Controller, TrialLoop::Stages::Everything}) {
    const robot::PlanarPose replayed = endOf(stages, true);
    EXPECT_EQ(replayed.x_m, end.x_m);
    EXPECT_EQ(replayed.y_m, end.y_m);
    EXPECT_EQ(replayed.yaw_rad, end.yaw_rad);
  }
  const robot::PlanarPose held = endOf(TrialLoop::Stages::Physics, false);
  EXPECT_GT(std::hypot(held.x_m - end.x_m, held.y_m - end.y_m), 0.05);
}

}  // namespace
}  // namespace herbert
