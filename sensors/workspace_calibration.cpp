#include "sensors/workspace_calibration.hpp"

#include <cmath>
#include <optional>
#include <utility>

#include "sim/arm_kinematics.hpp"

namespace herbert::sensors {

namespace {

/// The world frame of the robot's base, from its planar pose.
Eigen::Isometry3d baseFrame(const Simulation& sim) {
  const auto pose = sim.body().basePose();
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translate(Eigen::Vector3d(pose.x_m, pose.y_m, 0)).rotate(Eigen::AngleAxisd(pose.yaw_rad, Eigen::Vector3d::UnitZ()));
  return base;
}

}  // namespace

controller::StriperCalibration calibrateWorkspace(const Simulation& sim, const LightStriper& striper) {
  const arm::ArmGeometry& arm = sim.hardware().geometry();
  const Eigen::Isometry3d base = baseFrame(sim), base_inv = base.inverse();
  const double lateral_m = (base_inv * sim.fingertipCentre()).y();  // the arm's plane
  const double edge_m = arm.base_radius_m;
  const double centre_m = edge_m + arm::kWorkspaceCentreBeyondEdge_m;
  const double near_m = centre_m - arm::kWorkspaceWidth_m / 2, far_m = centre_m + arm::kWorkspaceWidth_m / 2;

  // Where deflection `row`'s sheet meets the post `forward_m` ahead in the arm's plane: its
  // height, and where the camera sees it (x -1 when out of its view); nothing for a sheet
  // parallel to the post.
  struct Hit {
    controller::PostSighting post;
    double z_m = 0;
  };
  const auto post_at = [&](int row, double forward_m) -> std::optional<Hit> {
    const Eigen::Vector3d foot = base * Eigen::Vector3d(forward_m, lateral_m, 0);
    const auto p = striper.sheetOnVertical(sim, row, foot.head<2>());
    if (!p) return std::nullopt;
    Hit hit{{}, (base_inv * *p).z()};
    if (const auto pixel = striper.pixelOf(sim, *p)) hit.post = {pixel->first, pixel->second};
    return hit;
  };
  controller::StriperCalibration c;
  const auto centre = post_at(vision::kDeflections / 2, centre_m);
  c.workspace_x = centre && centre->post.x >= 0 ? centre->post.x : vision::kScanLines / 2;
  // Each deflection's window from where its sheet meets the near and far posts: a sheet passing
  // above the workspace at its far boundary sees only farther things (advance), one below the
  // floor at its near boundary only nearer things (retreat); otherwise a boundary met above the
  // workspace's top or below the floor, or out of the camera's view, bounds nothing a can could
  // stand on, and that side of the window opens.
  const auto in_space = [](const Hit& h) {
    return h.post.x >= 0 && h.z_m >= 0 && h.z_m <= arm::kWorkspaceHeight_m;
  };
  for (int row = 0; row < vision::kDeflections; ++row) {
    auto& window = c.rows[static_cast<std::size_t>(row)];
    window.far = 0, window.near = 255;
    const auto n = post_at(row, near_m), f = post_at(row, far_m);
    if (!n || !f) continue;  // a sheet parallel to the posts: APPROACH never acts on this row
    window.near_post = n->post, window.far_post = f->post;
    const auto byte = [](int d) { return static_cast<std::uint8_t>(d); };
    if (f->z_m > arm::kWorkspaceHeight_m) window.far = 255;
    else if (n->z_m < 0) window.near = 0;
    else {
      if (in_space(*f)) window.far = byte(f->post.disparity);
      if (in_space(*n)) window.near = byte(n->post.disparity);
    }
  }
  return c;
}

}  // namespace herbert::sensors
