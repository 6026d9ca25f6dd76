// The URDF-to-btMultiBody builder: structure, masses, frames, loop closure at the start.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>
#include <urdf_model/model.h>

#include <cmath>

#include "sim/arm_kinematics.hpp"
#include "sim_fixtures.hpp"

namespace herbert {
namespace {

TEST(RobotBody, HasOneBulletLinkPerMovingJointPlusThePlanarBase) {
  test::Rig rig(test::emptyWorld());
  const auto& body = rig.sim->body();
  // 9 moving URDF joints (shoulder, elbow, two rods, bracket, wrist, finger pivot, two jaws),
  // the root link, and the two virtual slides.
  EXPECT_EQ(body.movableJoints().size(), 9u);
  EXPECT_EQ(body.multibody().getNumLinks(), 2 + 1 + 9);
  EXPECT_NEAR(body.totalMass(), 40.0 + 4.5, 1e-9);  // herbert_dims: base 40 kg + arm 4.5 kg
}

TEST(RobotBody, MergedLinksKeepTheirMassAndFramesSitWhereTheUrdfSays) {
  robot::PlanarPose start{1.0, -2.0, M_PI / 2};
  test::Rig rig(test::emptyWorld(), start);
  const auto& body = rig.sim->body();
  const Eigen::Vector3d compass = body.linkFrame("compass").translation();  // a copy: the frame is a temporary
  EXPECT_NEAR(compass.z(), 24 * 0.0254, 1e-6);  // 5.1: compass about 24" up
  EXPECT_NEAR(compass.x(), 1.0, 1e-6);
  EXPECT_NEAR(compass.y(), -2.0, 1e-6);
  // Ring sensor 0 sits on the rim, half a spacing left of the heading (+y here).
  const auto ir = body.linkFrame("ir_bottom_00");
  const double a = M_PI / 2 + 0.5 * 2 * M_PI / 16;
  EXPECT_NEAR(ir.translation().x(), 1.0 + 9 * 0.0254 * std::cos(a), 1e-6);
  EXPECT_NEAR(ir.translation().y(), -2.0 + 9 * 0.0254 * std::sin(a), 1e-6);
  const Eigen::Vector3d beam = ir.linear().col(0);
  EXPECT_NEAR(beam.dot(Eigen::Vector3d(std::cos(a), std::sin(a), 0)), 1.0, 1e-9);  // looks radially out
}

TEST(RobotBody, StartsParkedWithClosedLoops) {
  test::Rig rig(test::emptyWorld());
  EXPECT_LT(rig.sim->body().maxLoopGap(), 1e-6);
  const auto& g = rig.sim->hardware().geometry();
  const Eigen::Vector3d tips = rig.sim->fingertipCentre();
  EXPECT_NEAR(tips.x(), g.base_radius_m + 0.13, 1e-6);  // HardwareDef park: 0.13 m beyond the edge
  EXPECT_NEAR(tips.z(), 0.66, 1e-6);
  EXPECT_NEAR(rig.sim->handPitch(), 0.0, 1e-9);
}

TEST(RobotBody, JointLimitsStopTheArm) {
  test::Rig rig(test::emptyWorld());
  body::ActuatorCommands c;
  c.arm = body::ArmDirection::InUp;  // drives the shoulder up past its 94 degree stop
  rig.run(c, 30.0);
  const double upper = test::herbertUrdf().model->getJoint("shoulder")->limits->upper;
  EXPECT_LT(rig.sim->body().jointPosition("shoulder"), upper + 0.01);  // the limit holds to 0.6 degrees
  EXPECT_FALSE(rig.sim->health());
}

TEST(RobotBody, CrossedHandIrsPointInwardAndDown) {
  test::Rig rig(test::emptyWorld());
  for (const char* side : {"hand_ir_left", "hand_ir_right"}) {
    const auto f = rig.sim->body().linkFrame(side);
    const Eigen::Vector3d d = f.linear().col(0);
    EXPECT_NEAR(std::asin(-d.z()), M_PI / 6, 1e-6) << side;  // 3.2: 30 degrees down
    const double inward = std::atan2(-std::copysign(1.0, f.translation().y()) * d.y(), d.x());
    EXPECT_NEAR(inward, M_PI / 4, 1e-6) << side;             // 3.2: 45 degrees inward
  }
}

}  // namespace
}  // namespace herbert
