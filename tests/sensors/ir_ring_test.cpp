// The IR rings against figure 5-3 and figure 5-1 (report 5.1): ranges on white paper, their
// spread, black and inclined targets, faults, lamps, and thin legs between the beams.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sensors/ir_beam.hpp"
#include "sensors/ir_ring.hpp"
#include "sensors/sensor_maps.hpp"
#include "sensors/sensor_names.hpp"
#include "sim_fixtures.hpp"

namespace herbert::sensors {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

const SensorGeometry& geometry() {
  static const SensorGeometry g = sensorGeometry(test::herbertUrdf());
  return g;
}

IrRing bottomRing(std::uint64_t unit_seed, const SensorFaults& faults = {}) {
  Rng calibration = stream(unit_seed, "unit_calibration");
  return IrRing(bottomRingDef(), drawCalibration(bottomRingDef(), calibration), geometry().bottom_mounts, faults);
}


// Figure 5-3: 40 units x 16 sensors measured with the white 8.5x11" sheet. Expected: mean
// 0.61 m within 15% (the lognormal draw's mean is 0.61 m; its standard error over 640 sensors
// is 1.6%, so 15% is 9 standard errors), spread (std / mean) 0.40 within 0.30..0.50 (standard
// error about 0.02 here: 5 standard errors). Odds of a chance failure for a fresh set of
// seeds: below 1e-6.
TEST(IrRing, BottomRangesOnWhitePaperMatchFigure5_3) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::uint64_t unit = 1; unit <= 40; ++unit)
    for (double r : detectionRanges(bottomRing(unit), whitePaper(), {kSheetWidth_m, kSheetHeight_m})) {
      sum += r;
      sum2 += r * r;
      ++n;
    }
  const double mean = sum / n;
  const double spread = std::sqrt(sum2 / n - mean * mean) / mean;
  RecordProperty("mean_range_m", std::to_string(mean));
  RecordProperty("spread", std::to_string(spread));
  EXPECT_NEAR(mean, 0.61, 0.15 * 0.61);  // 5.1: "about 2 ft"
  EXPECT_GT(spread, 0.30);               // 5.1: "almost 40%"
  EXPECT_LT(spread, 0.50);
}

// The same unit's sensors all see 0.61 m x their own calibration: the sheet is seen at the
// calibrated range within 2% (the beam's rim rays only add half weight).
TEST(IrRing, MeasuredRangeIsTheCalibratedRange) {
  const IrRing ring = bottomRing(7);
  const auto ranges = detectionRanges(ring, whitePaper(), {kSheetWidth_m, kSheetHeight_m});
  for (int i = 0; i < ring.def().count; ++i) EXPECT_NEAR(ranges[i], ring.calibration().range_m[i], 0.02 * ranges[i]) << i;
}

// Figure 5-1 and 5.1: "black objects appear further away than white objects". Expected: a black
// wall (albedo 0.08) seen at 0.08 / 0.85 = 9% of a white one's range; required at most 60%.
TEST(IrRing, BlackWallIsSeenAtMostAt60PercentOfWhite) {
  const IrRing ring = bottomRing(3);
  const Eigen::Vector2d big(2.0, 2.0);
  const auto white = detectionRanges(ring, material("white_paper", 0.85, 0.05), big);
  const auto black = detectionRanges(ring, material("black_plastic", 0.08, 0.30), big);
  for (int i = 0; i < ring.def().count; ++i) {
    EXPECT_GT(white[i], 0.1) << i;
    EXPECT_LE(black[i], 0.60 * white[i]) << i;
  }
}

// Figure 5-1 (right): a matte surface follows the cosine law. Expected at 60 degrees:
// cos 60 = 0.5 of the square-on range, within 0.08 (the rim rays meet it 4 degrees either way).
TEST(IrRing, MatteWallAt60DegreesIsSeenAtHalfTheRange) {
  const IrRing ring = bottomRing(5);
  const Eigen::Vector2d big(3.0, 2.0);
  const world::Material matte = material("matte_white", 0.85, 0.0);
  const auto square = detectionRanges(ring, matte, big);
  const auto inclined = detectionRanges(ring, matte, big, 60 * kDeg);
  for (int i = 0; i < ring.def().count; ++i) EXPECT_NEAR(inclined[i] / square[i], 0.5, 0.08) << i;
}

// Per-unit calibration (the issue: "two simulated Herberts differ the way two real ones would").
TEST(IrRing, SameUnitSeedSameCalibrationOtherSeedDifferent) {
  const IrRing a = bottomRing(11), b = bottomRing(11), c = bottomRing(12);
  EXPECT_EQ(a.calibration().range_m, b.calibration().range_m);
  EXPECT_EQ(a.calibration().misalignment_rad, b.calibration().misalignment_rad);
  EXPECT_NE(a.calibration().range_m, c.calibration().range_m);
  EXPECT_NE(a.calibration().misalignment_rad, c.calibration().misalignment_rad);
}

// 5.1: "the average deviation is on the order of 5 degrees". Expected mean |misalignment| over
// 40 units x 16 sensors: 5 degrees within 1 (standard error 0.15 degree: odds below 1e-9).
TEST(IrRing, MeanMisalignmentIsFiveDegrees) {
  double sum = 0;
  int n = 0;
  for (std::uint64_t unit = 1; unit <= 40; ++unit) {
    const IrRing ring = bottomRing(unit);
    for (double m : ring.calibration().misalignment_rad) {
      sum += std::abs(m);
      ++n;
    }
  }
  EXPECT_NEAR(sum / n / kDeg, 5.0, 1.0);
}

// Herbert boxed in by white walls 0.15 m from his skin: every working sensor fires, the dead
// and blocked ones never do, over 200 noisy samples each.
TEST(IrRing, DeadAndBlockedSensorsNeverFire) {
  world::WorldDef w = test::emptyWorld();
  for (int k = 0; k < 8; ++k) {
    const double a = k * std::numbers::pi / 4;
    world::StaticPart part;
    part.name = "wall_" + std::to_string(k) + "/box";
    part.object = "wall_" + std::to_string(k);
    part.shape.box_size_m = {0.02, 0.4, 2.0};
    part.pose.translation() = Eigen::Vector3d(0.38 * std::cos(a), 0.38 * std::sin(a), 1.0);
    part.pose.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    w.parts.push_back(part);
  }
  test::Rig rig(w);
  SensorFaults faults;
  faults.dead = {bottomRingName(10), bottomRingName(11)};
  faults.blocked = {bottomRingName(0), bottomRingName(15)};
  const IrRing ring = bottomRing(1, faults);
  Rng noise = stream(1, "sensor_noise");
  const Eigen::Isometry3d base = rig.sim->body().linkFrame("base_link");
  for (int k = 0; k < 200; ++k) {
    const auto reading = ring.sample<body::kBottomRingSize>(rig.sim->physics().dynamics(), rig.def.materials, {},
                                                            base, 0.0, &noise);
    for (int i = 0; i < body::kBottomRingSize; ++i) {
      const auto& s = reading.sensors[i];
      const bool faulty = faults.dead.count(bottomRingName(i)) || faults.blocked.count(bottomRingName(i));
      EXPECT_EQ(s.detected, !faulty) << i;
      if (faulty) {
        EXPECT_EQ(s.bin, 0) << i;
      }
    }
  }
  EXPECT_EQ(ring.status(10), body::SensorStatus::Dead);
  EXPECT_EQ(ring.status(0), body::SensorStatus::Blocked);
}

/// Herbert at the origin facing +x with one 2"-square leg standing `bearing` from straight
/// ahead, 0.35 m from his centre: which bottom sensors see it.
std::vector<int> seeingLeg(double bearing_rad) {
  world::WorldDef w = test::emptyWorld();
  test::addBox(w, "leg", {0.35 * std::cos(bearing_rad), 0.35 * std::sin(bearing_rad), 0.4}, {0.05, 0.05, 0.8});
  test::Rig rig(w);
  const IrRing ring = bottomRing(2);
  const auto reading = ring.sample<body::kBottomRingSize>(rig.sim->physics().dynamics(), rig.def.materials, {},
                                                          rig.sim->body().linkFrame("base_link"), 0.0, nullptr);
  std::vector<int> seen;
  for (int i = 0; i < body::kBottomRingSize; ++i)
    if (reading.sensors[i].detected) seen.push_back(i);
  return seen;
}

// 5.1: "the beams of the sensors are so narrow, the detection zones of adjacent sensors do not
// overlap": a leg on a beam's axis is seen; one turned half a spacing on slips between beams
// for at least one position in the sector (misalignment moves the gaps about).
TEST(IrRing, ThinLegOnABeamIsSeenAndOneBetweenBeamsCanSlipThrough) {
  const IrRing ring = bottomRing(2);
  const Eigen::Vector3d axis = ring.axis(0, Eigen::Isometry3d::Identity());
  EXPECT_FALSE(seeingLeg(std::atan2(axis.y(), axis.x())).empty());
  bool slipped = false;
  for (double b = 0; b < 22.5 * kDeg; b += 1.0 * kDeg) slipped = slipped || seeingLeg(b).empty();
  EXPECT_TRUE(slipped);
}

// 5.1: "bright lights can falsely trigger" single sensors. A bare incandescent lamp (ir_fraction
// 0.9) 0.8 m straight ahead of sensor 0 at its height fires it and no far neighbour; the same
// lamp with no near-IR does not.
TEST(IrRing, BrightIncandescentLampTriggersTheSensorFacingIt) {
  test::Rig rig(test::emptyWorld());
  const IrRing ring = bottomRing(4);
  const Eigen::Isometry3d base = rig.sim->body().linkFrame("base_link");
  world::LightDef lamp;
  lamp.name = "lamp";
  lamp.at_m = ring.origin(0, base) + 0.8 * ring.axis(0, base);
  lamp.ir_fraction = 0.9;
  const auto& world = rig.sim->physics().dynamics();
  EXPECT_TRUE(ring.sampleOne(0, world, rig.def.materials, {lamp}, base, nullptr).detected);
  EXPECT_FALSE(ring.sampleOne(8, world, rig.def.materials, {lamp}, base, nullptr).detected);
  lamp.ir_fraction = 0.0;
  EXPECT_FALSE(ring.sampleOne(0, world, rig.def.materials, {lamp}, base, nullptr).detected);
}

// A lamp's line of sight stops at the first object met: it is blocked exactly where the ray
// that finds the nearest hit finds one, here over a fan of segments through the office's walls,
// furniture and cans from the robot's start.
TEST(IrRing, BlockedRayAgreesWithTheNearestHit) {
  test::Rig rig(world::loadWorld(test::sourcePath("worlds/office.yaml")), {2.2, 9.4, 0});
  const auto& world = rig.sim->physics().dynamics();
  int blocked = 0, clear = 0;
  for (double heading = 0; heading < 2 * std::numbers::pi; heading += 2 * kDeg) {
    for (const double rise : {-0.2, 0.0, 0.3, 1.0}) {
      const Eigen::Vector3d from(2.2, 9.4, 0.3), to = from + 4 * Eigen::Vector3d(std::cos(heading), std::sin(heading), rise);
      const bool any = worldRayBlocked(world, from, to);
      EXPECT_EQ(any, castWorldRay(world, from, to).has_value()) << heading << " " << rise;
      ++(any ? blocked : clear);
    }
  }
  EXPECT_GT(blocked, 0);
  EXPECT_GT(clear, 0);
}

}  // namespace
}  // namespace herbert::sensors
