// The URDF-to-btMultiBody builder: structure, masses, frames, loop closure at the start.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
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

// Contact points of Herbert's links get solver rows only within contactReach_m: two 240 Hz
// steps at kMaxApproach_mps, 2 x 1 m/s / 240 = 8.33 mm (expected to 1e-12). The base stands
// 1 cm over the floor (its planar slides carry it): Bullet keeps floor points of it, inside its
// breaking threshold, but they lie beyond the reach, so none is solved; every manifold
// with a link of Herbert carries the reach.
TEST(RobotBody, ContactPointsBeyondTheReachGetNoSolverRow) {
  test::Rig rig(test::emptyWorld());
  rig.run({}, 0.1);
  EXPECT_NEAR(robot::contactReach_m(1.0 / 240), 2.0 / 240, 1e-12);
  auto* dispatcher = rig.sim->physics().dynamics().getDispatcher();
  int floor_points = 0;
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    const auto* link0 = btMultiBodyLinkCollider::upcast(m->getBody0());
    const auto* link1 = btMultiBodyLinkCollider::upcast(m->getBody1());
    if (link0 == nullptr && link1 == nullptr) continue;
    EXPECT_NEAR(m->getContactProcessingThreshold(), robot::contactReach_m(rig.sim->step_s()), 1e-12);
    const int link = link0 != nullptr ? link0->m_link : link1->m_link;
    if (link != robot::kPlanarYaw) continue;  // the base
    for (int k = 0; k < m->getNumContacts(); ++k) {
      ++floor_points;
      EXPECT_GT(m->getContactPoint(k).getDistance(), m->getContactProcessingThreshold());
    }
  }
  EXPECT_GT(floor_points, 0);  // kept by Bullet (3 after 0.1 s here; 4 in the office), or the test could not tell
}

// `<friction_anchor/>` in a link's URDF contact reaches Bullet as CF_HAS_FRICTION_ANCHOR on that
// link's collider, and on no other: the jaws have it, the rest of the arm and the base do not.
TEST(RobotBody, OnlyTheJawsHoldTheirContactsByFrictionAnchors) {
  test::Rig rig(test::emptyWorld());
  const auto& body = rig.sim->body();
  const int jaws[] = {body.jointLink("jaw_left"), body.jointLink("jaw_right")};
  int anchored = 0;
  for (int link = 0; link < body.multibody().getNumLinks(); ++link) {
    const bool anchor = body.multibody().getLink(link).m_collider->getCollisionFlags() &
                        btCollisionObject::CF_HAS_FRICTION_ANCHOR;
    EXPECT_EQ(anchor, link == jaws[0] || link == jaws[1]) << link;
    anchored += anchor;
  }
  EXPECT_EQ(anchored, 2);
}

TEST(RobotBody, StartsParkedWithClosedLoops) {
  test::Rig rig(test::emptyWorld());
  EXPECT_LT(rig.sim->body().maxLoopGap(), 1e-6);
  const auto& g = rig.sim->hardware().geometry();
  const Eigen::Vector3d tips = rig.sim->fingertipCentre();
  // HardwareDef's park is the controller's parking spot, kHome: 2.5" beyond the edge, 34" up.
  EXPECT_NEAR(tips.x(), g.base_radius_m + 2.5 * 0.0254, 1e-6);
  EXPECT_NEAR(tips.z(), 34 * 0.0254, 1e-6);
  EXPECT_NEAR(rig.sim->handPitch(), 0.0, 1e-9);
}

// Report 3.5: parked, "the robot folds the four links of the arm against each other causing its
// hand to be positioned directly in front of the main body" (controller/arm_space.hpp, kHome).
// Expected from herbert_dims.py and kHome (closed form: wrist level with the shoulder, both bars
// 86 degrees from the horizontal): the elbow 19 mm beyond the front edge and 1.598 m up, above
// the body's 1.22 m top and the striper (camera 1.26 m, laser 1.44 m); the hand plate's back edge
// (0.05 m behind the wrist) 14 mm clear of the body; the front parallelogram rod's far end (0.06 m
// ahead of the wrist, radius 6 mm) the arm's farthest point, 0.1295 m beyond the edge. The old park
// (0.13 m out, 0.66 m up) put the elbow 0.51 m beyond the edge at 1.26 m.
TEST(RobotBody, ParksFoldedAboveTheFrontEdge) {
  test::Rig rig(test::emptyWorld());
  const auto& body = rig.sim->body();
  const double edge_m = rig.sim->hardware().geometry().base_radius_m;
  const Eigen::Vector3d elbow = body.linkFrame("elbow_bracket").translation();
  EXPECT_NEAR(elbow.x() - edge_m, 0.019, 0.002);
  EXPECT_NEAR(elbow.z(), 1.598, 0.002);
  const Eigen::Isometry3d hand = body.linkFrame("hand");
  EXPECT_NEAR((hand * Eigen::Vector3d(-0.05, 0, 0)).x() - edge_m, 0.014, 0.001);
  EXPECT_NEAR((hand * Eigen::Vector3d(0.066, 0, 0)).x() - edge_m, 0.1295, 0.001);
  for (const char* link : {"upper_arm", "rod_upper", "forearm", "rod_fore", "finger_assembly", "jaw_left", "jaw_right",
                           "hand_ir_left", "hand_ir_right", "tip_switch_left_front", "tip_switch_right_front"})
    EXPECT_LT(body.linkFrame(link).translation().x() - edge_m, 0.1295) << link;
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
