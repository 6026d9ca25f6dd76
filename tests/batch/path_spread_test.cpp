// The path spread (batch/path_spread.hpp) against closed forms: parallel lines lie their
// separation apart whatever their sampling, a detour's apex is its distance, and resampling
// keeps the arc length's spacing and drops standing still.

#include <gtest/gtest.h>

#include "batch/path_spread.hpp"

namespace herbert::batch {
namespace {

constexpr double kExact_m = 1e-12;

TEST(PathSpread, ParallelLinesLieTheirSeparationApartWhateverTheirSampling) {
  const FloorPath coarse = {{0, 0}, {3, 0}};
  const FloorPath fine = resampledByArcLength({{0, 0.25}, {3, 0.25}}, 0.07);
  EXPECT_NEAR(hausdorffDistance_m(coarse, fine), 0.25, kExact_m);
  EXPECT_NEAR(hausdorffDistance_m(fine, coarse), 0.25, kExact_m);
}

TEST(PathSpread, ADetourIsAsFarAsItsApex) {
  // Along y = 0 from x = 0 to 4, one of them stepping out to (2, 0.6) and back.
  const FloorPath straight = {{0, 0}, {4, 0}};
  const FloorPath detour = {{0, 0}, {1.5, 0}, {2, 0.6}, {2.5, 0}, {4, 0}};
  EXPECT_NEAR(hausdorffDistance_m(straight, detour), 0.6, kExact_m);
  // A path that stops half-way is 2 m from the far end of the whole one.
  EXPECT_NEAR(hausdorffDistance_m(straight, {{0, 0}, {2, 0}}), 2.0, kExact_m);
}

TEST(PathSpread, TheSpreadIsTheFarthestPair) {
  const std::vector<FloorPath> paths = {{{0, 0}, {4, 0}}, {{0, 0.1}, {4, 0.1}}, {{0, -0.3}, {4, -0.3}}};
  EXPECT_NEAR(pathSpread_m(paths), 0.4, kExact_m);
  EXPECT_EQ(pathSpread_m({paths[0]}), 0.0);
}

TEST(PathSpread, ResamplingSpacesPointsByArcLengthAndDropsStandingStill) {
  // An L of 1 m east then 1 m north, with the robot standing at the corner for three samples.
  const FloorPath l = {{0, 0}, {1, 0}, {1, 0}, {1, 0}, {1, 1}};
  const FloorPath r = resampledByArcLength(l, 0.3);
  // 0, 0.3, 0.6, 0.9 along the first leg, then 1.2, 1.5, 1.8 (0.2, 0.5, 0.8 up the second), the end.
  ASSERT_EQ(r.size(), 8u);
  EXPECT_NEAR((r[3] - Eigen::Vector2d(0.9, 0)).norm(), 0.0, kExact_m);
  EXPECT_NEAR((r[4] - Eigen::Vector2d(1, 0.2)).norm(), 0.0, kExact_m);
  EXPECT_NEAR((r[6] - Eigen::Vector2d(1, 0.8)).norm(), 0.0, kExact_m);
  EXPECT_NEAR((r[7] - Eigen::Vector2d(1, 1)).norm(), 0.0, kExact_m);
  // A robot that never moved has a one-point path.
  EXPECT_EQ(resampledByArcLength({{2, 3}, {2, 3}}, 0.3).size(), 1u);
}

}  // namespace
}  // namespace herbert::batch
