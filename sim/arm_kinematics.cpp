#include "sim/arm_kinematics.hpp"

#include <urdf_model/model.h>

#include <cmath>

#include "sim/input_error.hpp"

namespace herbert::arm {

namespace {

/// DIAGONAL's slant (3.4): "the hand starts in the inner, top corner and ends at the outer, bottom
/// corner" of the workspace the hand descends in: ENGARDE leaves it at the farther inner boundary
/// (IN-SPACE), near the top (ABOVE-SPACE), 2" inside the logical workspace's corner each way. The
/// whole workspace's diagonal ran into the far edge with a carried can's bottom 6 cm above the
/// floor (it hangs 8 cm below the tips), so the can was never put down.
const double kDiagonalFromVertical_rad =
    std::atan((controller::arm_space::kSpaceFar_m - controller::arm_space::kInSpace_m) /
              controller::arm_space::kAboveSpace_m);
/// SURFACE's "forward and slightly down" (3.4): the report gives no angle; chosen.
constexpr double kSurfaceBelowHorizontal_rad = 15.0 * M_PI / 180.0;

Eigen::Vector3d origin(const urdf::JointConstSharedPtr& joint) {
  const auto& p = joint->parent_to_joint_origin_transform.position;
  return {p.x, p.y, p.z};
}

Eigen::Vector3d jointOrigin(const urdf::ModelInterface& model, const std::string& file, const char* name) {
  const auto joint = model.getJoint(name);
  if (!joint) throw InputError(file, 0, std::string("the arm needs a joint named '") + name + "'");
  return origin(joint);
}

/// Where a frame link sits in its parent link (the URDF requires every sensor frame).
Eigen::Vector3d frameOrigin(const urdf::ModelInterface& model, const char* frame) {
  return origin(model.getLink(frame)->parent_joint);
}

}  // namespace

ArmGeometry ArmGeometry::fromDescription(const robot::RobotDescription& description) {
  const auto& model = *description.model;
  ArmGeometry g;
  const Eigen::Vector3d shoulder = jointOrigin(model, description.file, kShoulderJoint);
  g.shoulder_m = {shoulder.x(), shoulder.z()};
  g.upper_arm_m = jointOrigin(model, description.file, kBracketJoint).x();
  g.forearm_m = jointOrigin(model, description.file, kWristJoint).x();
  // Wrist -> pivot -> jaw root -> jaw tip (a tip switch frame), all level when the pivot rests.
  const Eigen::Vector3d pivot = jointOrigin(model, description.file, kFingerPivotJoint);
  const Eigen::Vector3d jaw = jointOrigin(model, description.file, kJawJoint);
  const Eigen::Vector3d tip_front = frameOrigin(model, "tip_switch_left_front");
  const Eigen::Vector3d tip_back = frameOrigin(model, "tip_switch_left_back");
  const Eigen::Vector3d tip = pivot + jaw + (tip_front + tip_back) / 2;
  g.tip_from_wrist_m = {tip.x(), tip.z()};
  g.base_radius_m = robot::baseCylinder(description).radius_m;
  return g;
}

Eigen::Vector2d ArmGeometry::tip(double a, double b) const {
  return shoulder_m + upper_arm_m * Eigen::Vector2d(std::cos(a), std::sin(a)) +
         forearm_m * Eigen::Vector2d(std::cos(b), std::sin(b)) + tip_from_wrist_m;
}

Eigen::Matrix2d ArmGeometry::jacobian(double a, double b) const {
  Eigen::Matrix2d j;
  j << -upper_arm_m * std::sin(a), -forearm_m * std::sin(b), upper_arm_m * std::cos(a), forearm_m * std::cos(b);
  return j;
}

bool ArmGeometry::inverse(const Eigen::Vector2d& tip_m, double& a, double& b) const {
  const Eigen::Vector2d w = tip_m - tip_from_wrist_m - shoulder_m;
  const double r = w.norm();
  if (r > upper_arm_m + forearm_m || r < std::abs(upper_arm_m - forearm_m) || r == 0.0) return false;
  const double dir = std::atan2(w.y(), w.x());
  // Law of cosines: angle at the shoulder between the wrist line and the upper arm.
  const double at_shoulder = std::acos(std::clamp(
      (upper_arm_m * upper_arm_m + r * r - forearm_m * forearm_m) / (2 * upper_arm_m * r), -1.0, 1.0));
  a = dir + at_shoulder;
  const Eigen::Vector2d elbow = upper_arm_m * Eigen::Vector2d(std::cos(a), std::sin(a));
  b = std::atan2(w.y() - elbow.y(), w.x() - elbow.x());
  return true;
}

Eigen::Vector2d ArmGeometry::workspaceCentre() const {
  return {base_radius_m + kWorkspaceCentreBeyondEdge_m, kWorkspaceHeight_m / 2};
}

Eigen::Vector2d directionVector(body::ArmDirection direction) {
  using D = body::ArmDirection;
  const double s = std::sqrt(0.5);
  switch (direction) {
    case D::Stop: return {0, 0};
    case D::Up: return {0, 1};
    case D::Down: return {0, -1};
    case D::Out: return {1, 0};
    case D::In: return {-1, 0};
    case D::OutUp: return {s, s};
    case D::OutDown: return {s, -s};
    case D::InUp: return {-s, s};
    case D::InDown: return {-s, -s};
    case D::OutSlightlyDown: return {std::cos(kSurfaceBelowHorizontal_rad), -std::sin(kSurfaceBelowHorizontal_rad)};
    case D::DownSlightlyOut: return {std::sin(kDiagonalFromVertical_rad), -std::cos(kDiagonalFromVertical_rad)};
  }
  return {0, 0};
}

}  // namespace herbert::arm
