// The experiments' end conditions (sim/trial_judge.*): the grab zone at the base's first rest
// (report 4.4), touching the world (5.4), and a start drawn from a list of positions (3.7).

#include <gtest/gtest.h>

#include <set>

#include "sim/input_error.hpp"
#include "sim/trial_judge.hpp"
#include "sim/trial.hpp"
#include "sim_fixtures.hpp"

namespace herbert {
namespace {

TrialResult run(const std::string& file) {
  return runTrial(scenario::loadScenario(test::sourcePath("tests/data/judge/" + file)), 1);
}

double measure(const TrialResult& result, const std::string& name) {
  for (const auto& m : result.measures)
    if (m.name == name) return m.value;
  ADD_FAILURE() << "no measure " << name;
  return NAN;
}

// smoke.yaml's opening moves leave the lab's can at the workspace centre: at the rest (2.6 s of
// moves, then still_s = 2) it lies in the zone, within an inch of the centre both ways.
TEST(TrialJudge, TheCanInTheGrabZoneWhenTheBaseRestsIsASuccess) {
  const TrialResult r = run("grab-zone.yaml");
  EXPECT_EQ(r.outcome, Outcome::Success) << r.reason;
  EXPECT_NEAR(r.sim_time_s, 4.7, 0.3);  // the last move ends near 2.7 s, then 2 s still
  EXPECT_NEAR(measure(r, "can_across_m"), 0.0, 0.0254);
  EXPECT_NEAR(measure(r, "can_along_m"), 0.0, 0.0254);
}

// Started 0.1 m east, the base rests with the can 0.1 m left of the arm's plane: outside the
// zone's 1.5" (0.038 m) half-width, a failure at the rest, not a timeout.
TEST(TrialJudge, TheCanOutsideTheGrabZoneWhenTheBaseRestsIsAFailure) {
  const TrialResult r = run("grab-zone-off.yaml");
  EXPECT_EQ(r.outcome, Outcome::Failure) << r.reason;
  EXPECT_NE(r.reason.find("grab zone"), std::string::npos) << r.reason;
  EXPECT_NEAR(measure(r, "can_across_m"), 0.1, 0.01);
}

// Driving into the bench: the parked hand (tips 34" up, kHome) passes over the 0.75 m top, so
// the base's front edge meets the top's edge, about 2.9 s in (0.97 - 0.3 = 0.67 m at 0.25 m/s
// after the base's acceleration); the reason names the robot's link and the world's part.
TEST(TrialJudge, TouchingTheWorldFailsNamingLinkAndPart) {
  const TrialResult r = run("bump.yaml");
  EXPECT_EQ(r.outcome, Outcome::Failure) << r.reason;
  EXPECT_NE(r.reason.find("touched bench_1/"), std::string::npos) << r.reason;
  EXPECT_LT(r.sim_time_s, 4.0);
}

// 5.3: the task ends with "the can set down in the home area". A can standing upright inside
// the area between the hand's closing jaws is held, not set down: the trial runs out (3 s).
// The same kind of can standing on the lab's bench, clear of the hand, counts at once.
TEST(TrialJudge, OnlyACanSetDownCountsAsInTheArea) {
  const TrialResult held = run("can-in-hand.yaml");
  EXPECT_EQ(held.outcome, Outcome::Timeout) << held.reason;
  const TrialResult set_down = run("can-set-down.yaml");
  EXPECT_EQ(set_down.outcome, Outcome::Success) << set_down.reason;
  EXPECT_LT(set_down.sim_time_s, 0.1);
}

// A can let go of above the area is not set down while it still moves: standing on a post in
// the area it counts; given 0.1 m/s (five times the 0.02 m/s at which a can counts as at rest)
// it does not.
TEST(TrialJudge, ACanStillMovingIsNotSetDown) {
  auto w = test::emptyWorld();
  test::addBox(w, "post", {1.0, 0.0, 0.1}, {0.2, 0.2, 0.2});
  test::addCan(w, "can", {1.0, 0.0, 0.2});
  test::Rig rig(std::move(w));
  rig.run({}, 0.5);
  scenario::ScenarioDef def;
  def.success.push_back(scenario::CanInArea{Eigen::Vector2d(0.8, -0.2), Eigen::Vector2d(1.2, 0.2)});
  Judge judge(def, *rig.sim);
  EXPECT_FALSE(judge.unmet()) << *judge.unmet();
  rig.sim->world().cans().at(0).body->setLinearVelocity(btVector3(0.1, 0.0, 0.0));
  EXPECT_TRUE(judge.unmet());
}

TEST(TrialJudge, AnExceptedObjectMayBeTouched) {
  const TrialResult r = run("bump-allowed.yaml");
  EXPECT_EQ(r.outcome, Outcome::Success) << r.reason;
  EXPECT_DOUBLE_EQ(r.sim_time_s, 8.0);
}

TEST(TrialJudge, AnExceptedNameTheWorldLacksIsAnInputErrorWithItsLine) {
  try {
    run("bump-unknown.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 8);
    EXPECT_NE(std::string(e.what()).find("no_such_bench"), std::string::npos) << e.what();
  }
}

// A start listing four positions draws each of them: over 200 seeds the chance that one of the
// four never comes up is 4 * 0.75^200, about 1e-25.
TEST(TrialJudge, AStartListDrawsEveryPosition) {
  scenario::StartPose start;
  start.choices_m = {{-0.0381, 0.7}, {-0.0127, 0.7}, {0.0127, 0.7}, {0.0381, 0.7}};
  std::set<double> seen;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Rng placements = stream(seed, "placements");
    const auto pose = drawStart(start, placements);
    seen.insert(pose.x_m);
    EXPECT_DOUBLE_EQ(pose.y_m, 0.7);
  }
  EXPECT_EQ(seen, (std::set<double>{-0.0381, -0.0127, 0.0127, 0.0381}));
}

}  // namespace
}  // namespace herbert
