// The hand's sensors (report 3.2, figures 3-4 and 3-5): finger beam, tip switches, wrist switch
// and the crossed IRs.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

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
  test::addBox(w, "table", {kTipX, 0, top_z / 2}, {0.3, 0.3, top_z});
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

// 3.2: the wrist switch trips at a backward torque "in excess of 3 ounce-inches" (0.021 N m).
// At rest the simulated pivot chatters on its stop by up to 0.5 degree, so the switch's travel
// is 1 degree: expected trip 0.021 N m plus the spring's 0.5 N m/rad x 1 degree = 0.030 N m;
// measured on a ramp of backward torque (0.005 N m/s), within 0.010 (the chatter).
TEST(WristSwitch, TripsNear0_021NewtonMetres) {
  test::Rig rig(test::emptyWorld(), {}, 240.0, hardware);
  const HandSensors hand({}, {});
  rig.run({}, 0.5);
  bool closed_at_rest = false;
  rig.run({}, 2.0, [&] {
    closed_at_rest = closed_at_rest || hand.wristClosed(rig.sim->body().jointPosition(arm::kFingerPivotJoint));
  });
  EXPECT_FALSE(closed_at_rest);
  const int pivot = rig.sim->body().jointLink(arm::kFingerPivotJoint);
  double torque = 0.0, tripped_at = -1.0;
  const double rate = 0.005;  // N m per s
  rig.run({}, 10.0, [&] {
    torque += rate * rig.sim->step_s();
    rig.sim->body().multibody().addJointTorque(pivot, torque);
    if (tripped_at < 0 && hand.wristClosed(rig.sim->body().jointPosition(arm::kFingerPivotJoint))) tripped_at = torque;
  });
  RecordProperty("wrist_trip_torque_nm", std::to_string(tripped_at));
  EXPECT_NEAR(tripped_at, 0.030, 0.010);
}

// Figure 3-5 and 3.7: "the response regions for the two sensors cross over the centerline when
// the hand is about 1" off the surface of the table": below some height both sensors see a can
// on the centreline. In models/herbert.urdf the IR heads sit 96 mm above the fingertips and
// 50 mm ahead of them, so the geometry sets that height: the beams meet the centreline 98 mm out
// (49 mm lower), and a centred can's near side, 40 mm nearer (20 mm less drop), is seen only
// while the beam is below its 122 mm rim there: h < 0.122 - 0.096 + 0.030 = 0.056 m. Expected
// 0.056 m within 0.012 (the cone's lower rim rays reach a little higher). The report's 25 mm
// would need the heads about 30 mm lower on the hand.
TEST(CrossedIr, SideFieldsCrossOverAboutAnInchAboveTheTable) {
  const SensorGeometry g = sensorGeometry(test::herbertUrdf());
  const double h = crossoverHeight({}, g);
  RecordProperty("crossover_height_m", std::to_string(h));
  EXPECT_NEAR(h, 0.056, 0.012);
  EXPECT_GT(h, 0.025);  // and at the report's inch they do cross
}

// Above the crossover each sensor sees a can only on the far side of the centreline from itself
// (the beams are crossed). Low down (fingertips 10 mm up) the fields together are wider than the
// 1.5" grab zone (3.7: "nearly three times the width"; here about 0.12 m).
TEST(CrossedIr, HighHandSeesSidesSeparatelyAndWiderThanTheGrabZone) {
  const SensorGeometry g = sensorGeometry(test::herbertUrdf());
  const CrossedIrMap map = crossedIrMap({}, g, 0.06);
  double min_y = 1, max_y = -1;
  bool left_any = false, right_any = false;
  for (int iy = 0; iy < map.ny; ++iy)
    for (int ix = 0; ix < map.nx; ++ix) {
      if (map.leftAt(ix, iy)) {
        left_any = true;
        EXPECT_LT(map.y(iy), 0.01);  // the left sensor looks right
      }
      if (map.rightAt(ix, iy)) {
        right_any = true;
        EXPECT_GT(map.y(iy), -0.01);
      }
    }
  EXPECT_TRUE(left_any);
  EXPECT_TRUE(right_any);
  const CrossedIrMap low = crossedIrMap({}, g, 0.01);
  for (int iy = 0; iy < low.ny; ++iy)
    for (int ix = 0; ix < low.nx; ++ix)
      if (low.leftAt(ix, iy) || low.rightAt(ix, iy)) {
        min_y = std::min(min_y, low.y(iy));
        max_y = std::max(max_y, low.y(iy));
      }
  EXPECT_GT(max_y - min_y, 2 * 0.038);
}

}  // namespace
}  // namespace herbert::sensors
