// Whole trials through runTrial: the shipped scripted scenarios do what their comments say,
// and a trial is a pure function of its scenario and seed.
#include <gtest/gtest.h>

#include "sim/trial.hpp"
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

}  // namespace
}  // namespace herbert
