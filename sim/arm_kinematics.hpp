#pragma once
// The arm's planar kinematics (report 3.1): the twin parallelograms keep the elbow bracket and
// the hand level, so the shoulder servo sets the upper arm's elevation and the elbow servo the
// forearm's elevation, both measured from the horizontal. Lengths are read off the URDF.
// Arm-plane coordinates: x horizontal out from the robot's axis, z up from the floor.

#include <Eigen/Core>

#include "controller/arm_space.hpp"
#include "sim/body_interface.hpp"
#include "sim/robot_description.hpp"

namespace herbert::arm {

/// URDF joint names the hardware drives.
inline constexpr const char* kShoulderJoint = "shoulder";
inline constexpr const char* kElbowJoint = "elbow";
inline constexpr const char* kJawJoint = "jaw_left";        ///< the other jaw mimics it
inline constexpr const char* kFingerPivotJoint = "wrist_pivot";
inline constexpr const char* kUpperRodJoint = "rod_upper_pivot";
inline constexpr const char* kBracketJoint = "elbow_bracket_pivot";
inline constexpr const char* kForeRodJoint = "rod_fore_pivot";
inline constexpr const char* kWristJoint = "wrist";

/// The logical workspace (3.1), stated once in controller/arm_space.hpp.
using controller::arm_space::kWorkspaceCentreBeyondEdge_m;
using controller::arm_space::kWorkspaceHeight_m;
using controller::arm_space::kWorkspaceWidth_m;

struct ArmGeometry {
  Eigen::Vector2d shoulder_m{0, 0};  ///< shoulder pivot in the arm plane
  double upper_arm_m = 0.0;
  double forearm_m = 0.0;
  Eigen::Vector2d tip_from_wrist_m{0, 0};  ///< fingertip centre relative to the wrist pivot
  double base_radius_m = 0.0;        ///< the body's front edge, from its axis

  /// Reads the lengths from the URDF's joint origins. Throws InputError if the robot lacks them.
  static ArmGeometry fromDescription(const robot::RobotDescription& description);

  /// Fingertip centre for shoulder and elbow elevations (rad).
  Eigen::Vector2d tip(double shoulder_rad, double elbow_rad) const;
  /// d(tip)/d(shoulder, elbow).
  Eigen::Matrix2d jacobian(double shoulder_rad, double elbow_rad) const;
  /// Elbow-up inverse kinematics (the only branch that reaches home, 3.5 EDGE);
  /// false if the point is out of reach.
  bool inverse(const Eigen::Vector2d& tip_m, double& shoulder_rad, double& elbow_rad) const;
  /// Centre of the logical workspace in the arm plane.
  Eigen::Vector2d workspaceCentre() const;
};

/// Unit vector of one of figure 3-10's directions in the arm plane; zero for Stop.
Eigen::Vector2d directionVector(body::ArmDirection direction);

}  // namespace herbert::arm
