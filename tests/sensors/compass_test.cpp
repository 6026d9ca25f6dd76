// The flux-gate compass in worlds/office.yaml (report 5.1, figure 5-4): never more than 45
// degrees off, pulled more than 10 degrees near iron, locally smooth, cardinals not orthogonal
// somewhere, settling in about 0.1 s.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "sensors/compass.hpp"
#include "sensors/sensor_maps.hpp"
#include "sim_fixtures.hpp"

namespace herbert::sensors {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
/// Herbert's base radius, 9" (report 1), and the compass's height, 24" (5.1).
constexpr double kRadius_m = 9 * 0.0254;
constexpr double kCompassHeight_m = 0.6096;
constexpr double kGrid_m = 0.25;

const world::WorldDef& office() {
  static const world::WorldDef w = world::loadWorld(test::sourcePath("worlds/office.yaml"));
  return w;
}

FluxGateCompass unit(std::uint64_t seed) {
  Rng calibration = stream(seed, "unit_calibration");
  return FluxGateCompass({}, MagneticField(office()), calibration);
}

struct Survey {
  std::map<std::pair<long, long>, PerceivedCardinals> at;  ///< by grid index
};

Survey survey(const FluxGateCompass& compass) {
  Survey s;
  for (const auto& p : freeFloor(office(), kGrid_m, kRadius_m))
    s.at[{std::lround(p.x() / kGrid_m), std::lround(p.y() / kGrid_m)}] =
        perceivedCardinals(compass, {p.x(), p.y(), kCompassHeight_m});
  return s;
}

// Two units (the default unit 1 and another), every free spot of the office on a 0.25 m
// grid: 5.1: "the compass never deviates more than 45 degrees from the true direction over our
// test area"; figure 5-4: pronounced shifts near iron (over 10 degrees within 1.2 m of one);
// "locally consistent to about 3 bits" (neighbours 0.25 m apart within 22.5 degrees, half of
// a 3-bit step); cardinals "not orthogonal"
// somewhere (some gap between neighbouring cardinals 10 degrees off a right angle).
TEST(Compass, OfficeNorthIsWithin45DegreesEverywhereAndShiftedNearIron) {
  for (std::uint64_t seed : {1, 2}) {
    const FluxGateCompass compass = unit(seed);
    const Survey s = survey(compass);
    ASSERT_GT(s.at.size(), 500u);
    double worst = 0, worst_near_iron = 0, worst_step = 0, worst_skew = 0;
    for (const auto& [key, p] : s.at) {
      const double error = std::abs(p.northError(office().north_rad));
      worst = std::max(worst, error);
      for (const auto& iron : office().iron)
        if ((iron.at_m.head<2>() - p.at_m).norm() < 1.2) worst_near_iron = std::max(worst_near_iron, error);
      worst_skew = std::max(worst_skew, p.worstNonOrthogonality());
      for (const auto& step : {std::pair<long, long>{1, 0}, {0, 1}}) {
        const auto next = s.at.find({key.first + step.first, key.second + step.second});
        if (next != s.at.end())
          worst_step = std::max(worst_step, std::abs(angleDifference(next->second.north_rad, p.north_rad)));
      }
    }
    RecordProperty("unit_" + std::to_string(seed) + "_worst_error_deg", std::to_string(worst / kDeg));
    RecordProperty("unit_" + std::to_string(seed) + "_near_iron_deg", std::to_string(worst_near_iron / kDeg));
    RecordProperty("unit_" + std::to_string(seed) + "_worst_step_deg", std::to_string(worst_step / kDeg));
    RecordProperty("unit_" + std::to_string(seed) + "_worst_skew_deg", std::to_string(worst_skew / kDeg));
    EXPECT_LT(worst, 45 * kDeg) << "unit " << seed;
    EXPECT_GT(worst_near_iron, 10 * kDeg) << "unit " << seed;
    EXPECT_LT(worst_step, 22.5 * kDeg) << "unit " << seed;
    EXPECT_GT(worst_skew, 10 * kDeg) << "unit " << seed;
  }
}

// Far from iron (the middle of the east room) the compass agrees with the world's north within
// the unit's own hard-iron deviation: asin(2.5 / 19.1) = 7.5 degrees, plus 1 for the rebar.
TEST(Compass, FarFromIronNorthIsTrueWithinTheUnitsDeviation) {
  const auto p = perceivedCardinals(unit(1), {12.5, 8.0, kCompassHeight_m});
  EXPECT_LT(std::abs(p.northError(office().north_rad)), 8.5 * kDeg);
}

// 5.1: "it takes about a tenth of a second to settle". A quarter turn at t = 0, sampled at the
// compass rate: after 0.1 s the reading is within 5 degrees of its final value (first order:
// 5% of the step left, 3 degrees); after 20 ms still more than 20 degrees away.
TEST(Compass, SettlesInATenthOfASecond) {
  FluxGateCompass compass = unit(1);
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.translation() = Eigen::Vector3d(12.5, 8.0, kCompassHeight_m);
  compass.sample(frame, 0.0, nullptr);
  frame.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double final_rad = compass.settledHeading(frame);
  double at_20ms = 0, at_100ms = 0;
  for (int k = 1; k <= 5; ++k) {
    const auto r = compass.sample(frame, 0.02 * k, nullptr);
    const double off = std::abs(angleDifference(r.heading_from_north_rad, final_rad));
    if (k == 1) at_20ms = off;
    if (k == 5) at_100ms = off;
  }
  EXPECT_GT(at_20ms, 20 * kDeg);
  EXPECT_LT(at_100ms, 5 * kDeg);
}

// The output word: 256 counts (1.4 degrees each); facing perceived north reads 0 or 255.
TEST(Compass, OutputIsQuantizedToItsCounts) {
  FluxGateCompass compass = unit(1);
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.translation() = Eigen::Vector3d(12.5, 8.0, kCompassHeight_m);
  const auto r = compass.sample(frame, 0.0, nullptr);
  EXPECT_DOUBLE_EQ(r.heading_from_north_rad, 2 * std::numbers::pi * r.heading_counts / 256);
  EXPECT_NEAR(r.heading_from_north_rad, compass.settledHeading(frame), 0.71 * kDeg + 1e-9);
}

TEST(Compass, SameUnitSeedSameHardIronOtherSeedDifferent) {
  EXPECT_EQ(unit(5).hardIron(), unit(5).hardIron());
  EXPECT_NE(unit(5).hardIron(), unit(6).hardIron());
}

}  // namespace
}  // namespace herbert::sensors
