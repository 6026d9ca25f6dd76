// ALIGN's and APPROACH's space tables measured on the robot's striper (report 4.3), checked
// against the committed ones and against what the striper actually sees of a can.

#include <gtest/gtest.h>

#include "controller/base_levels.hpp"
#include "controller/behavior_constants.hpp"
#include "controller/sensor_adapter.hpp"
#include "controller/vision/lovp_chain.hpp"
#include "sensors/striper.hpp"
#include "sensors/workspace_calibration.hpp"
#include "sim/arm_kinematics.hpp"
#include "sim_fixtures.hpp"
#include "striper_rig.hpp"

namespace herbert {
namespace {

std::string describe(const controller::StriperCalibration& c) {
  std::string out = "workspace_x " + std::to_string(c.workspace_x) + "; rows:";
  for (const auto& r : c.rows)
    out += " {" + std::to_string(r.far) + ", " + std::to_string(r.near) + ", {" + std::to_string(r.near_post.x) + ", " +
           std::to_string(r.near_post.disparity) + "}, {" + std::to_string(r.far_post.x) + ", " +
           std::to_string(r.far_post.disparity) + "}},";
  return out;
}

// Fails when the striper's frames, its sweep or the arm's workspace change: the message prints
// the new measurement, to be copied into controller/striper_calibration.cpp.
TEST(WorkspaceCalibration, TheCommittedTablesAreTheOnesMeasuredOnHerbertsStriper) {
  test::Rig rig(test::emptyWorld());
  sensors::LightStriper striper(*rig.sim, test::herbertUrdf());
  const controller::StriperCalibration measured = sensors::calibrateWorkspace(*rig.sim, striper);
  const controller::StriperCalibration committed = controller::herbertStriperCalibration();
  EXPECT_EQ(measured.workspace_x, committed.workspace_x) << describe(measured);
  for (int y = 0; y < vision::kDeflections; ++y) {
    for (const auto post : {&controller::WorkspaceRow::near_post, &controller::WorkspaceRow::far_post}) {
      EXPECT_EQ((measured.rows[y].*post).x, (committed.rows[y].*post).x) << "row " << y << ": " << describe(measured);
      EXPECT_EQ((measured.rows[y].*post).disparity, (committed.rows[y].*post).disparity) << "row " << y;
    }
    EXPECT_EQ(measured.rows[y].far, committed.rows[y].far) << "row " << y << ": " << describe(measured);
    EXPECT_EQ(measured.rows[y].near, committed.rows[y].near) << "row " << y << ": " << describe(measured);
  }
}

}  // namespace
}  // namespace herbert

namespace herbert {
namespace {

/// Herbert at the origin facing +x, a bench whose near edge is 5 cm short of the can, and a can
/// on it `beyond_edge_m` out from the body's front edge, `lateral_m` to the left of the axis.
test::SweepResult canAt(double beyond_edge_m, double lateral_m) {
  world::WorldDef w = test::striperWorld();
  test::Rig probe(test::emptyWorld());
  const double x = probe.sim->hardware().geometry().base_radius_m + beyond_edge_m;
  test::addBench(w, "bench", {x - 0.05 + 0.3, lateral_m}, 0.0);  // the top is 0.6 m deep
  test::addCanOf(w, "can", {x, lateral_m, test::kBenchHeight}, test::kAluminium);
  return test::sweepOnce(w);
}

/// A can in the arm's plane.
test::SweepResult canBeyondEdge(double beyond_edge_m) {
  test::Rig probe(test::emptyWorld());
  return canAt(beyond_edge_m, probe.sim->fingertipCentre().y());
}

// The can at the workspace's centre, 21 degrees right of the camera's heading and 0.58 m from it,
// on a dark bench top (which returns no stripe there, 4.2) is found where the arm reaches it.
TEST(WorkspaceCalibration, ACanInTheWorkspaceNeedsNoAligningOrApproaching) {
  const controller::StriperCalibration c = controller::herbertStriperCalibration();
  // The workspace's centre is 20" out from the edge (3.5, figure 3-11).
  const test::SweepResult centre = canBeyondEdge(arm::kWorkspaceCentreBeyondEdge_m);
  ASSERT_TRUE(centre.report.seen);
  const controller::CanSighting can = controller::toSighting(centre.report);
  EXPECT_FALSE(controller::base::alignTable(can, c).has_value());
  EXPECT_FALSE(controller::base::approachTable(can, c).has_value()) << "row " << int(can.y) << " disparity "
                                                                     << int(can.disparity);
}

TEST(WorkspaceCalibration, ACanBeyondTheWorkspaceDrawsTheRobotOn) {
  // 15 cm beyond the far boundary (26.25" out), in the arm's plane. (Not nearer: the LOVPs
  // report the mean disparity of the two side ends, which may end a line apart (kCoterminationRows),
  // and one line down a can's side reads about 7 less, so a can 10 cm beyond reads 92 on line 17,
  // the far boundary's own 92. A can nearer than the near boundary, 13.75" out, at bench height
  // is too near for the striper to see whole: retreating is covered by base_levels_test.)
  const controller::StriperCalibration c = controller::herbertStriperCalibration();
  const double far_m = arm::kWorkspaceCentreBeyondEdge_m + arm::kWorkspaceWidth_m / 2 + 0.15;
  const test::SweepResult beyond = canBeyondEdge(far_m);
  ASSERT_TRUE(beyond.report.seen);
  EXPECT_EQ(controller::base::approachTable(controller::toSighting(beyond.report), c), body::BaseDrive::Increase);
}

}  // namespace
}  // namespace herbert
