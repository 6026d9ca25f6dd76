// The hand's sensors (report 3.2, figures 3-4 and 3-5): finger beam, tip switches, wrist switch
// and the crossed IRs.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <string>
#include <utility>

#include "sensors/hand_sensors.hpp"
#include "sensors/sensor_maps.hpp"
#include "sim/arm_kinematics.hpp"
#include "sim_fixtures.hpp"

namespace herbert::sensors {
namespace {

/// Where the parked hand's fingertips are (tests/sim/grasp_test.cpp): 9" base radius plus the
/// park distance ahead, at the park height.
const HardwareDef hardware;
const double kTipX = 9 * 0.0254 + hardware.park_beyond_edge_m;

/// A can on a slim pedestal, its bottom 2 cm below the parked fingertips, `lateral_m` to the left.
bool beamBrokenForCanAt(double lateral_m) {
  const double bottom_z = hardware.park_height_m - 0.02;
  auto w = test::emptyWorld();
  test::addBox(w, "pedestal", {kTipX, lateral_m, bottom_z / 2}, {0.05, 0.05, bottom_z});
  test::addCan(w, "can", {kTipX, lateral_m, bottom_z});
  test::Rig rig(std::move(w), {}, 240.0, hardware);
  rig.run({}, 0.2);
  const HandSensors hand({}, {});
  return hand.fingerBeamBroken(rig.sim->physics().dynamics(), rig.sim->body());
}

// 3.2: the beam "operates like the light beam in an elevator's door". A can between the open
// jaws (108 mm apart) breaks it; the same can 11 cm to the side, clear of the jaw's outside
// face at 66 mm, does not.
TEST(FingerBeam, BrokenByACanBetweenTheFingersNotBesideThem) {
  EXPECT_TRUE(beamBrokenForCanAt(0.0));
  EXPECT_FALSE(beamBrokenForCanAt(0.11));
  EXPECT_FALSE(beamBrokenForCanAt(-0.11));
}

/// Whether the beam reads broken, from clear and from broken, with a can on a pedestal between
/// the open jaws, its near side `gap_m` out beyond the beam's line at their back edge.
std::pair<bool, bool> beamWithCanBeyondBy(double gap_m) {
  // 5 cm below the tips: the can's top (12.2 cm up) stays under the jaws' roots, 3" up.
  const double bottom_z = hardware.park_height_m - 0.05;
  const auto beamAt = [&] {
    test::Rig probe(test::emptyWorld(), {}, 240.0, hardware);
    probe.run({}, 0.2);
    return probe.sim->body().linkFrame("finger_beam").translation();
  };
  const Eigen::Vector3d beam = beamAt();
  const double can_x = beam.x() + gap_m + 0.033;  // 0.033 m: the can's radius
  auto w = test::emptyWorld();
  test::addBox(w, "pedestal", {can_x, beam.y(), bottom_z / 2}, {0.04, 0.04, bottom_z});
  test::addCan(w, "can", {can_x, beam.y(), bottom_z});
  test::Rig rig(std::move(w), {}, 240.0, hardware);
  rig.run({}, 0.2);
  const HandSensors hand({}, {});
  auto& world = rig.sim->physics().dynamics();
  return {hand.fingerBeamBroken(world, rig.sim->body(), false), hand.fingerBeamBroken(world, rig.sim->body(), true)};
}

// The detector's hysteresis (HandSensorsDef, chosen 2 mm): a can 1 mm clear of the beam does not
// break it, but keeps a broken beam broken; 4 mm clear, the beam reads clear either way.
TEST(FingerBeam, OnceBrokenReadsClearOnlyTwoMillimetresClear) {
  EXPECT_NEAR(HandSensorsDef{}.finger_beam_hysteresis_m, 0.002, 1e-12);
  const auto [near_from_clear, near_from_broken] = beamWithCanBeyondBy(0.001);
  EXPECT_FALSE(near_from_clear);
  EXPECT_TRUE(near_from_broken);
  const auto [far_from_clear, far_from_broken] = beamWithCanBeyondBy(0.004);
  EXPECT_FALSE(far_from_clear);
  EXPECT_FALSE(far_from_broken);
}

// 3.2: "about 5 ounces" (1.39 N). Expected: open at 1.2 N, closed at 1.6 N.
TEST(TipSwitch, TripsBetween1_2And1_6Newtons) {
  const HandSensors hand({}, {});
  EXPECT_NEAR(hand.def().tip_trip_force_n, 1.39, 0.01);
  EXPECT_FALSE(hand.tipClosed(1.2));
  EXPECT_TRUE(hand.tipClosed(1.6));
}

// The hand parked 5 mm above a table and then driven down: no tip force before it touches; once
// the fingertips press on it (the servos push far harder than 1.4 N) a front tip switch closes.
TEST(TipSwitch, PressingTheTipsOnATableClosesAFrontTipAndTheWrist) {
  auto w = test::emptyWorld();
  const double top_z = hardware.park_height_m - 0.005;
  // The table reaches from 5 cm behind the tips forward, clear of the base's front edge.
  test::addBox(w, "table", {kTipX + 0.1, 0, top_z / 2}, {0.3, 0.3, top_z});
  test::Rig rig(std::move(w), {}, 240.0, hardware);
  const HandSensors hand({}, {});
  rig.run({}, 0.1);
  for (double f : hand.tipForces(rig.sim->physics().dynamics(), rig.sim->body(), rig.sim->step_s())) EXPECT_EQ(f, 0.0);
  body::ActuatorCommands c;
  c.arm = body::ArmDirection::Down;
  rig.run(c, 1.0);
  const auto forces = hand.tipForces(rig.sim->physics().dynamics(), rig.sim->body(), rig.sim->step_s());
  // Pressing down rocks the finger assembly back on its front-edge pivot (3.2: "an upward force
  // on the fingertips" trips the wrist too), so the front tips take the load.
  EXPECT_TRUE(hand.tipClosed(forces[0]) || hand.tipClosed(forces[2])) << forces[0] << ", " << forces[2] << " N";
  EXPECT_TRUE(hand.wristClosed(rig.sim->body().jointPosition(arm::kFingerPivotJoint)));
}

/// How long the arm takes to settle onto its servos after the start (the finger assembly is
/// thrown about while it does): readings before it are not "at rest".
constexpr double kSettle_s = 1.5;

double pivotAngle(const test::Rig& rig) { return rig.sim->body().jointPosition(arm::kFingerPivotJoint); }

// 3.2: the wrist switch trips at a backward torque "in excess of 3 ounce-inches" (0.021 N m).
// The pivot lifts off its stop at exactly that torque; the switch closes 0.35 degree later,
// which costs another 0.65 N m/rad (the 0.5 N m/rad spring plus 0.15 from the assembly's
// weight, 0.45 kg about 35 mm below the pivot on average, swinging back) x 0.0061 rad =
// 0.004 N m. Expected 0.025 N m, within 0.002 (the damper's lag on a ramp of 0.001 N m/s is
// 0.001 N m; the rest is the arm's jitter).
TEST(WristSwitch, TripsNear0_021NewtonMetres) {
  test::Rig rig(test::emptyWorld(), {}, 240.0, hardware);
  const HandSensors hand({}, {});
  rig.run({}, kSettle_s);
  const int pivot = rig.sim->body().jointLink(arm::kFingerPivotJoint);
  double torque = 0.015, tripped_at = -1.0;
  const double rate = 0.001;  // N m per s
  rig.run({}, 20.0, [&] {
    torque += rate * rig.sim->step_s();
    rig.sim->body().multibody().addJointTorque(pivot, torque);
    if (tripped_at < 0 && hand.wristClosed(pivotAngle(rig))) tripped_at = torque;
  });
  RecordProperty("wrist_trip_torque_nm", std::to_string(tripped_at));
  EXPECT_NEAR(tripped_at, 0.025, 0.002);
}

// With nothing touching the hand the switch stays open: at rest anywhere in the arm's reach
// (near and far from the body, floor to top) and while the arm drives at full speed in each
// of the 10 directions of figure 3-10. Expected: the pivot never rocks as far as the switch's
// 0.35 degree travel.
TEST(WristSwitch, StaysOpenAtRestAndWithTheArmMovingFreely) {
  const HandSensors hand({}, {});
  double wander = 0.0;
  const auto watch = [&](const test::Rig& rig) {
    wander = std::max(wander, pivotAngle(rig));
    EXPECT_FALSE(hand.wristClosed(pivotAngle(rig))) << "at " << rig.sim->time_s() << " s";
  };
  for (double beyond : {0.02, 0.13, 0.45})
    for (double height : {0.05, 0.66, 0.95}) {
      SCOPED_TRACE("parked " + std::to_string(beyond) + " m out, " + std::to_string(height) + " m up");
      HardwareDef parked = hardware;
      parked.park_beyond_edge_m = beyond;
      parked.park_height_m = height;
      test::Rig rig(test::emptyWorld(), {}, 240.0, parked);
      rig.run({}, kSettle_s);
      rig.run({}, 3.0, [&] { watch(rig); });
    }
  for (int d = 1; d <= body::kArmDirectionCount; ++d) {
    SCOPED_TRACE("arm direction " + std::to_string(d));
    test::Rig rig(test::emptyWorld(), {}, 240.0, hardware);
    rig.run({}, kSettle_s);
    body::ActuatorCommands c;
    c.arm = static_cast<body::ArmDirection>(d);
    rig.run(c, 4.0, [&] { watch(rig); });
    rig.run({}, 1.0, [&] { watch(rig); });
  }
  RecordProperty("max_pivot_wander_deg", std::to_string(wander * 180 / std::numbers::pi));
}

// Figure 3-5 and 3.6: "the response regions for the two sensors cross over the centerline when
// the hand is about 1" off the surface of the table": below that height both sensors see a can
// on the centreline (OVER's pattern), above it never both at once. OVER lifts the hand until the
// pattern clears and EXTEND then moves in (3.4), so on this hand the crossover must lie between
// two heights of its fingertips: above 43.5 mm, where a 122 mm can first fits under the
// crossbar 78.5 mm over the tips (below it the hand pushes the can), and below 96.6 mm, where
// the finger beam 1" over the tips would pass over the can's top. Measured: 50 mm (the scan
// steps 2.5 mm); with the heads at the plate's corners, 119 mm up, it was 38 mm and the hand
// pushed cans. Not the report's 1": these 3" jaws need their tips 44 mm up to take a can
// (models/tools/herbert_dims.py).
TEST(CrossedIr, SideFieldsCrossOverWhereTheHandCanTakeTheCan) {
  const SensorGeometry g = sensorGeometry(test::herbertUrdf());
  const double h = crossoverHeight({}, g);
  RecordProperty("crossover_height_m", std::to_string(h));
  EXPECT_GT(h, 0.122 - 0.0785);
  EXPECT_LT(h, 0.122 - 0.0254);
}

/// Where each sensor of a figure 3-5 map sees a can: the left's farthest-left cell, the right's
/// farthest-right, and the span of both fields across the hand (m, +y is left).
struct FieldExtent {
  int left = 0, right = 0;
  double left_max_y = -1, right_min_y = 1, min_y = 1, max_y = -1;
};

FieldExtent extentOf(const CrossedIrMap& map) {
  FieldExtent e;
  for (int iy = 0; iy < map.ny; ++iy)
    for (int ix = 0; ix < map.nx; ++ix) {
      const bool l = map.leftAt(ix, iy), r = map.rightAt(ix, iy);
      e.left += l;
      e.right += r;
      if (l) e.left_max_y = std::max(e.left_max_y, map.y(iy));
      if (r) e.right_min_y = std::min(e.right_min_y, map.y(iy));
      if (l || r) {
        e.min_y = std::min(e.min_y, map.y(iy));
        e.max_y = std::max(e.max_y, map.y(iy));
      }
    }
  return e;
}

// Figure 3-5's panels: at each of its three hand heights both sensors see a can somewhere ahead
// of the hand, and the fields together are wider than twice the 1.5" grab zone (3.6: "nearly
// three times the width"; measured 80 to 130 mm).
TEST(CrossedIr, EachPanelOfFigure3_5SeesACanOverAWideField) {
  const SensorGeometry g = sensorGeometry(test::herbertUrdf());
  for (double height : kFigure3_5Heights_m) {
    SCOPED_TRACE(std::to_string(height) + " m");
    const FieldExtent e = extentOf(crossedIrMap({}, g, height));
    RecordProperty("cells_at_" + std::to_string(std::lround(height * 1000)) + "mm",
                   std::to_string(e.left) + " left, " + std::to_string(e.right) + " right");
    EXPECT_GT(e.left, 0);
    EXPECT_GT(e.right, 0);
    EXPECT_GT(e.max_y - e.min_y, 2 * 0.038);
  }
}

// Above the crossover the beams are crossed, as TWIST reads them ("the activation of just the
// left sensor ... the can is offset to the right", 3.6): 5 mm over it each sensor sees a can only
// about or beyond the centreline from itself (within 10 mm, a can's third of a radius).
TEST(CrossedIr, AboveTheCrossoverEachSensorSeesTheFarSide) {
  const SensorGeometry g = sensorGeometry(test::herbertUrdf());
  const FieldExtent e = extentOf(crossedIrMap({}, g, crossoverHeight({}, g) + 0.005));
  ASSERT_GT(e.left, 0);
  ASSERT_GT(e.right, 0);
  EXPECT_LE(e.left_max_y, 0.01 + 1e-9);
  EXPECT_GE(e.right_min_y, -0.01 - 1e-9);
}

}  // namespace
}  // namespace herbert::sensors
