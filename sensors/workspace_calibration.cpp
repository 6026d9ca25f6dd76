#include "sensors/workspace_calibration.hpp"

#include <cmath>
#include <limits>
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

/// Finds on scan line `x` of deflection `row` the disparity whose point lies nearest `forward_m`
/// ahead of the base's axis (base frame x); nothing if no pixel comes within `tolerance_m`.
std::optional<int> disparityAt(const Simulation& sim, const LightStriper& striper, const Eigen::Isometry3d& base_inv,
                               int row, int x, double forward_m, double tolerance_m) {
  std::optional<int> best;
  double best_error = tolerance_m;
  for (int d = 0; d < vision::kNoReturn; ++d) {
    const auto p = striper.triangulate(sim, row, x, d);
    if (!p) continue;
    const double error = std::abs((base_inv * *p).x() - forward_m);
    if (error < best_error) best_error = error, best = d;
  }
  return best;
}

}  // namespace

controller::StriperCalibration calibrateWorkspace(const Simulation& sim, const LightStriper& striper) {
  const arm::ArmGeometry& arm = sim.hardware().geometry();
  const Eigen::Isometry3d base_inv = baseFrame(sim).inverse();
  const double lateral_m = (base_inv * sim.fingertipCentre()).y();  // the arm's plane
  const double edge_m = arm.base_radius_m;
  const double centre_m = edge_m + arm::kWorkspaceCentreBeyondEdge_m;
  const double near_m = centre_m - arm::kWorkspaceWidth_m / 2, far_m = centre_m + arm::kWorkspaceWidth_m / 2;

  controller::StriperCalibration c;
  // The scan line that sees the post's centre on the middle deflection.
  const int mid_row = vision::kDeflections / 2;
  double best = std::numeric_limits<double>::infinity();
  for (int x = 0; x < vision::kScanLines; ++x) {
    const auto d = disparityAt(sim, striper, base_inv, mid_row, x, centre_m, 0.05);
    if (!d) continue;
    const double off = std::abs((base_inv * *striper.triangulate(sim, mid_row, x, *d)).y() - lateral_m);
    if (off < best) best = off, c.workspace_x = x;
  }
  // Each deflection's window from where its sheet meets the near and far posts: a post met
  // above the workspace's top or below the floor bounds nothing a can could stand on, so that
  // side of the window opens; a sheet passing wholly above the workspace sees only farther
  // things (advance), one wholly below it only nearer things (retreat).
  const auto hit = [&](int row, double forward_m) -> std::optional<std::pair<int, double>> {
    const auto d = disparityAt(sim, striper, base_inv, row, c.workspace_x, forward_m, 0.02);
    if (!d) return std::nullopt;
    return std::pair{*d, (base_inv * *striper.triangulate(sim, row, c.workspace_x, *d)).z()};
  };
  const auto in_space = [](double z_m) { return z_m >= 0 && z_m <= arm::kWorkspaceHeight_m; };
  for (int row = 0; row < vision::kDeflections; ++row) {
    auto& window = c.approach[static_cast<std::size_t>(row)];
    window = {.far = 0, .near = 255};
    const auto n = hit(row, near_m), f = hit(row, far_m);
    if (!n) continue;  // the near post out of the camera's view: APPROACH never acts on this row
    const auto byte = [](int d) { return static_cast<std::uint8_t>(d); };
    if (!f) window = {.far = 0, .near = in_space(n->second) ? byte(n->first) : std::uint8_t{255}};
    else if (f->second > arm::kWorkspaceHeight_m) window = {.far = 255, .near = 255};
    else if (n->second < 0) window = {.far = 0, .near = 0};
    else window = {.far = in_space(f->second) ? byte(f->first) : std::uint8_t{0},
                   .near = in_space(n->second) ? byte(n->first) : std::uint8_t{255}};
  }
  return c;
}

}  // namespace herbert::sensors
