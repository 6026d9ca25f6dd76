// A 15 g can held in the jaws while the arm moves at full speed (shared/bullet-notes: coupled
// jaws and a little spinning friction are what keep it from tipping).
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <gtest/gtest.h>

#include <cmath>

#include "sim/eigen_bullet.hpp"
#include "sim_fixtures.hpp"

namespace herbert {
namespace {

using body::ArmDirection;

TEST(Grasp, CanStaysHeldWhileTheArmMovesAtFullSpeedFor30Seconds) {
  // The can stands on a slim pedestal between the open jaws of the parked hand, 2 cm below the tips.
  HardwareDef hw;
  const double tip_x = 9 * 0.0254 + hw.park_beyond_edge_m;
  const double can_bottom_z = hw.park_height_m - 0.02;
  auto w = test::emptyWorld();
  test::addBox(w, "pedestal", {tip_x, 0, can_bottom_z / 2}, {0.05, 0.05, can_bottom_z});
  test::addCan(w, "can", {tip_x, 0, can_bottom_z});
  test::Rig rig(std::move(w), {}, 240.0, hw);
  const auto& can = rig.sim->world().cans().at(0);
  ASSERT_NEAR(can.body->getMass() > 0 ? 1.0 / can.body->getInvMass() : 0.0, 0.015, 1e-9);  // 15 g

  body::ActuatorCommands c;
  rig.run(c, 0.5);
  c.fingers = {false, true};  // close
  rig.run(c, 0.7);
  c.fingers = {true, true};   // hold (3.3: both wires)
  rig.run(c, 1.0);
  c.arm = ArmDirection::Up;   // lift it clear of the pedestal
  rig.run(c, 5.0);

  auto inHand = [&] {
    return Eigen::Isometry3d(rig.sim->body().linkFrame("finger_assembly").inverse() * toEigen(can.body->getWorldTransform()));
  };
  const Eigen::Isometry3d start = inHand();
  double slip_m = 0.0, tilt_rad = 0.0;
  auto watch = [&] {
    const Eigen::Isometry3d now = inHand();
    slip_m = std::max(slip_m, (now.translation() - start.translation()).norm());
    tilt_rad = std::max(tilt_rad, std::acos(std::clamp(now.linear().col(2).dot(start.linear().col(2)), -1.0, 1.0)));
  };
  // 30 s of full-speed moves in every direction the controller uses.
  for (auto [dir, seconds] : std::initializer_list<std::pair<ArmDirection, double>>{
           {ArmDirection::Out, 5}, {ArmDirection::Down, 3}, {ArmDirection::In, 4}, {ArmDirection::OutUp, 4},
           {ArmDirection::InDown, 4}, {ArmDirection::Up, 3}, {ArmDirection::OutSlightlyDown, 4},
           {ArmDirection::InUp, 3}}) {
    c.arm = dir;
    rig.run(c, seconds, watch);
  }
  // The issue asks for slip under 5 mm and tilt under 5 degrees. The jaws' friction anchors
  // (models/herbert.urdf) hold a can within its friction cone where it first touched: 0.37 mm
  // and 0.02 degrees here. Without them the solve's unconverged friction let it creep 1.2 mm
  // and turn 1.5 degrees in these 30 s, and a carried can could turn out of the finger beam.
  EXPECT_LT(slip_m, 0.001);
  EXPECT_LT(tilt_rad, 0.25 * M_PI / 180.0);
  const Eigen::Vector3d tips = rig.sim->fingertipCentre();
  EXPECT_GT(toEigen(can.body->getWorldTransform().getOrigin()).z(), tips.z());  // still between the jaws
  EXPECT_FALSE(rig.sim->health());
  // The servo squeezes in proportion to its error (2000 N/m, HardwareDef): 0.7 s of closing
  // leaves the setpoint 53 mm narrower than 108 mm, 11 mm inside the 66 mm can: about 11 N.
  EXPECT_NEAR(rig.sim->hardware().armReadout().finger_force_n, 2000.0 * (0.066 - (0.108 - 0.7 * 0.0762)) / 2, 3.0);
}

TEST(Grasp, JawsStayCoupledAndSqueezeWithTheServoForce) {
  HardwareDef hw;
  test::Rig rig(test::emptyWorld(), {}, 240.0, hw);
  body::ActuatorCommands c;
  c.fingers = {false, true};
  rig.run(c, 0.5);
  const auto& body = rig.sim->body();
  // The mimic gear keeps the jaws symmetric (q_right = q_left) while they move.
  EXPECT_NEAR(body.jointPosition("jaw_right"), body.jointPosition("jaw_left"), 2e-4);
  EXPECT_LT(body.maxMimicError(), 2e-4);  // every mimic joint within 0.2 mm or mrad
  // 3.1: the fingers move 3"/s; 0.5 s of closing from 108 mm leaves about 70 mm.
  EXPECT_NEAR(rig.sim->hardware().armReadout().finger_separation_m, 0.108 - 0.5 * 3 * 0.0254, 0.006);
}

}  // namespace
}  // namespace herbert
