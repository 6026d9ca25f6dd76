// The soak's verdict (batch/soak.hpp): it passes only with no physics error, no non-finite
// value, and resident memory no more than the limit above the first trial's.

#include <gtest/gtest.h>

#include "batch/soak.hpp"

namespace herbert::batch {
namespace {

SoakTrial trial(std::int64_t index, Outcome outcome, double resident_mib, std::int64_t nonfinite = 0) {
  SoakTrial t;
  t.index = index;
  t.outcome = outcome;
  t.sim_time_s = 900.0;
  t.resident_mib = resident_mib;
  t.nonfinite_values = nonfinite;
  return t;
}

TEST(SoakVerdict, CleanFlatTrialsPassAndAddUpTheirHoursAndOutcomes) {
  const auto v = judgeSoak({trial(0, Outcome::Success, 150.0), trial(1, Outcome::Timeout, 151.0), trial(2, Outcome::Failure, 150.5),
                            trial(3, Outcome::Timeout, 150.0)},
                           kDefaultMaxGrowthMiB);
  EXPECT_TRUE(v.passed) << v.why;
  EXPECT_DOUBLE_EQ(v.sim_hours, 1.0);  // 4 x 900 s
  EXPECT_EQ(v.outcomes.at("timeout"), 2);
  EXPECT_EQ(v.outcomes.at("success"), 1);
  EXPECT_EQ(v.outcomes.at("failure"), 1);
  EXPECT_DOUBLE_EQ(v.growth_mib, 1.0);  // the largest after the first, 151, minus the first, 150
  EXPECT_DOUBLE_EQ(v.max_resident_mib, 151.0);
  EXPECT_DOUBLE_EQ(v.last_resident_mib, 150.0);
}

TEST(SoakVerdict, OnePhysicsErrorFails) {
  const auto v = judgeSoak({trial(0, Outcome::Timeout, 150.0), trial(1, Outcome::PhysicsError, 150.0)}, kDefaultMaxGrowthMiB);
  EXPECT_FALSE(v.passed);
  EXPECT_EQ(v.physics_errors, 1);
  EXPECT_EQ(v.why, "1 of 2 trials ended in a physics error");
}

TEST(SoakVerdict, ANonFiniteValueFails) {
  const auto v = judgeSoak({trial(0, Outcome::Timeout, 150.0), trial(1, Outcome::Timeout, 150.0, 3)}, kDefaultMaxGrowthMiB);
  EXPECT_FALSE(v.passed);
  EXPECT_EQ(v.nonfinite_values, 3);
}

TEST(SoakVerdict, GrowthAboveTheLimitFailsAndAtTheLimitPasses) {
  // A leak of 5 MiB a trial: 10 MiB above the first trial by the third.
  const std::vector<SoakTrial> leaking = {trial(0, Outcome::Timeout, 150.0), trial(1, Outcome::Timeout, 155.0),
                                          trial(2, Outcome::Timeout, 160.0)};
  EXPECT_FALSE(judgeSoak(leaking, 9.9).passed);
  EXPECT_TRUE(judgeSoak(leaking, 10.0).passed);
  EXPECT_DOUBLE_EQ(judgeSoak(leaking, 10.0).growth_mib, 10.0);
  // The first trial is the baseline: what it takes to warm up is not growth.
  EXPECT_DOUBLE_EQ(judgeSoak({trial(0, Outcome::Timeout, 300.0), trial(1, Outcome::Timeout, 290.0)}, 0.0).growth_mib, 0.0);
}

TEST(SoakVerdict, NoTrialsDoNotPass) {
  const auto v = judgeSoak({}, kDefaultMaxGrowthMiB);
  EXPECT_FALSE(v.passed);
  EXPECT_EQ(v.why, "no trial ran");
}

}  // namespace
}  // namespace herbert::batch
