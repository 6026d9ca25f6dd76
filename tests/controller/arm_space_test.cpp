// The 8 position predicates of figure 3-11 (report 3.5) from the hand's x-z.

#include "controller/arm_space.hpp"

#include <gtest/gtest.h>

namespace herbert::controller::arm_space {
namespace {

TEST(ArmSpace, TheWorkspaceIsTwelveAndAHalfInchesWideCentredTwentyInchesOut) {
  EXPECT_NEAR(kSpaceInner_m, 13.75 * 0.0254, 1e-12);  // 20" - 12.5"/2
  EXPECT_NEAR(kSpaceFar_m, 26.25 * 0.0254, 1e-12);
  EXPECT_NEAR(kSpaceTop_m, 0.9906, 1e-12);  // 39"
}

TEST(ArmSpace, HomeAndYard) {
  const Predicates home = predicates(kHome);
  EXPECT_TRUE(home.at_home);
  EXPECT_TRUE(home.in_yard);
  EXPECT_TRUE(home.behind_space);
  EXPECT_FALSE(home.in_space);
  // 3" off: outside the 4" AT-HOME square, inside the looser yard.
  const Predicates near = predicates({.x_m = kHome.x_m + 3 * 0.0254, .z_m = kHome.z_m});
  EXPECT_FALSE(near.at_home);
  EXPECT_TRUE(near.in_yard);
  EXPECT_TRUE(near.beyond_home);
  EXPECT_FALSE(near.above_home);
}

TEST(ArmSpace, TheWorkspaceBoundaries) {
  EXPECT_TRUE(predicates({.x_m = 0.30, .z_m = 0.5}).behind_space);  // nearer than the inner edge
  const Predicates band = predicates({.x_m = 0.38, .z_m = 0.5});    // between the two inner lines
  EXPECT_FALSE(band.behind_space);
  EXPECT_FALSE(band.in_space);
  const Predicates inside = predicates({.x_m = 0.5, .z_m = 0.3});
  EXPECT_TRUE(inside.in_space);
  EXPECT_FALSE(inside.beyond_space);
  EXPECT_FALSE(inside.above_space);
  EXPECT_FALSE(inside.above_home);
  EXPECT_TRUE(predicates({.x_m = 0.70, .z_m = 0.3}).beyond_space);
  EXPECT_TRUE(predicates({.x_m = 0.5, .z_m = 0.96}).above_space);  // within 2" of the 39" top
}

}  // namespace
}  // namespace herbert::controller::arm_space
