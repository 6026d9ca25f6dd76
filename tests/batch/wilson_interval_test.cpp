// The Wilson score interval against its closed form, z = 1.959964 (two-sided 95%):
//   centre = (p + z^2/2n) / (1 + z^2/n), half = z / (1 + z^2/n) * sqrt(p(1-p)/n + z^2/4n^2).

#include "batch/wilson_interval.hpp"

#include <gtest/gtest.h>

namespace herbert::batch {
namespace {

constexpr double kTolerance = 5e-5;  ///< the closed-form values below are given to 4-5 digits

TEST(WilsonInterval, NineOfTen) {
  // p = 0.9: centre 1.092073/1.384146 = 0.788988, half 1.416010 * sqrt(0.0186036) = 0.193137.
  const RateInterval i = wilsonInterval(9, 10);
  EXPECT_DOUBLE_EQ(i.rate, 0.9);
  EXPECT_NEAR(i.low, 0.59585, kTolerance);
  EXPECT_NEAR(i.high, 0.98212, kTolerance);
}

TEST(WilsonInterval, NoneOfFive) {
  // p = 0: low 0, high (z^2/n) / (1 + z^2/n) = 0.768292 / 1.768292 = 0.43448.
  const RateInterval i = wilsonInterval(0, 5);
  EXPECT_DOUBLE_EQ(i.rate, 0.0);
  EXPECT_DOUBLE_EQ(i.low, 0.0);
  EXPECT_NEAR(i.high, 0.43448, kTolerance);
}

TEST(WilsonInterval, FortyOfForty) {
  // p = 1: low 1 / (1 + z^2/n) = 1 / 1.0960365 = 0.91238, high 1.
  const RateInterval i = wilsonInterval(40, 40);
  EXPECT_DOUBLE_EQ(i.rate, 1.0);
  EXPECT_NEAR(i.low, 0.91238, kTolerance);
  EXPECT_DOUBLE_EQ(i.high, 1.0);
}

TEST(WilsonInterval, NoTrialsIsTheWholeRange) {
  const RateInterval i = wilsonInterval(0, 0);
  EXPECT_EQ(i.rate, 0.0);
  EXPECT_EQ(i.low, 0.0);
  EXPECT_EQ(i.high, 1.0);
}

}  // namespace
}  // namespace herbert::batch
