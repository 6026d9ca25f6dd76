// The shipped URDF against the facts sheet (report 3.1, 3.2, 5.1).
#include <gtest/gtest.h>
#include <urdf_model/model.h>

#include <cmath>

#include "sim/arm_kinematics.hpp"
#include "sim_fixtures.hpp"

namespace herbert {
namespace {

using test::herbertUrdf;

TEST(RobotDescription, CarriesEverySensorFrame) {
  const auto& model = *herbertUrdf().model;
  for (const auto& frame : robot::requiredFrames()) EXPECT_TRUE(model.getLink(frame)) << frame;
  int bottom = 0, top = 0;
  for (const auto& [name, link] : model.links_) {
    bottom += name.rfind("ir_bottom_", 0) == 0;
    top += name.rfind("ir_top_", 0) == 0;
  }
  EXPECT_EQ(bottom, 16);  // 5.1: 16 sensors below the panels
  EXPECT_EQ(top, 14);     // 5.1: 14 above them
}

TEST(RobotDescription, ArmWeighsTenPounds) {
  const auto& model = *herbertUrdf().model;
  double arm_kg = 0.0;
  for (const auto& [name, link] : model.links_)
    if (name != model.getRoot()->name && link->inertial) arm_kg += link->inertial->mass;
  EXPECT_NEAR(arm_kg, 10 * 0.4536, 0.05);  // 3.1: "weighs only 10 pounds"
}

TEST(RobotDescription, BaseIs18InchesAcrossAndFourFeetTall) {
  const auto g = arm::ArmGeometry::fromDescription(herbertUrdf());
  EXPECT_NEAR(g.base_radius_m, 9 * 0.0254, 1e-6);
  const auto& col = herbertUrdf().model->getRoot()->collision_array.front();
  const auto& cyl = static_cast<const urdf::Cylinder&>(*col->geometry);
  EXPECT_NEAR(col->origin.position.z + cyl.length / 2, 48 * 0.0254, 1e-3);
}

TEST(RobotDescription, JawsOpenTo108mmAndAreThreeInchesLong) {
  const auto& model = *herbertUrdf().model;
  const auto jaw = model.getJoint("jaw_left");
  EXPECT_NEAR(2 * jaw->limits->upper, 4.25 * 0.0254, 1e-6);  // 3.1: opens to 4.25"
  ASSERT_TRUE(model.getJoint("jaw_right")->mimic);
  EXPECT_EQ(model.getJoint("jaw_right")->mimic->joint_name, "jaw_left");
  const auto& box = static_cast<const urdf::Box&>(*model.getLink("jaw_left")->collision_array.front()->geometry);
  EXPECT_NEAR(box.dim.z, 3 * 0.0254, 1e-6);                  // 3.1: 3" fingers
  EXPECT_GT(herbertUrdf().contacts.at("jaw_left").lateral_friction, 1.0);  // rubber tubes
  for (const char* link : {"jaw_left", "jaw_right"}) EXPECT_TRUE(herbertUrdf().contacts.at(link).friction_anchor) << link;
}

TEST(RobotDescription, DeclaresBothParallelogramClosuresAndVisualMeshes) {
  EXPECT_EQ(herbertUrdf().loop_closures.size(), 2u);
  EXPECT_GE(herbertUrdf().meshes.size(), 8u);  // every arm link and the base has an assimp mesh
}

TEST(RobotDescription, ReachesTheWholeLogicalWorkspace) {
  // 3.1: 12.5" wide by 39" high, centred 20" beyond the robot's edge, floor to top.
  const auto g = arm::ArmGeometry::fromDescription(herbertUrdf());
  const auto& shoulder = herbertUrdf().model->getJoint(arm::kShoulderJoint)->limits;
  const auto& elbow = herbertUrdf().model->getJoint(arm::kElbowJoint)->limits;
  const Eigen::Vector2d c = g.workspaceCentre();
  for (double dx : {-0.5, -0.25, 0.0, 0.25, 0.5})
    for (double z : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const Eigen::Vector2d tip(c.x() + dx * arm::kWorkspaceWidth_m, z * arm::kWorkspaceHeight_m);
      double a = 0, b = 0;
      ASSERT_TRUE(g.inverse(tip, a, b)) << tip.transpose();
      EXPECT_TRUE(a >= shoulder->lower && a <= shoulder->upper) << "shoulder " << a << " at " << tip.transpose();
      EXPECT_TRUE(b >= elbow->lower && b <= elbow->upper) << "elbow " << b << " at " << tip.transpose();
      EXPECT_NEAR((g.tip(a, b) - tip).norm(), 0.0, 1e-9);
    }
}

}  // namespace
}  // namespace herbert
