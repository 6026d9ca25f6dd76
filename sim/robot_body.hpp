#pragma once
// Herbert's URDF turned into one btMultiBody. Three virtual joints (x, y slides and a yaw
// hinge) carry the URDF root, so the synchro-drive base moves in the plane while contacts push
// back on it; below it every moving URDF joint becomes a Bullet link (fixed joints merge into
// their parent), loop closures become point-to-point constraints, mimic joints gear
// constraints, and joint limits limit constraints. Nothing here sets a pose after the start.

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/robot_description.hpp"

class btMultiBody;
class btMultiBodyDynamicsWorld;

namespace herbert::robot {

/// The base's pose in the plane: position of the URDF root origin and heading (from +x, CCW).
struct PlanarPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

/// Indices of the three virtual planar joints among the multibody's links.
enum PlanarLink : int { kPlanarX = 0, kPlanarY = 1, kPlanarYaw = 2 };

/// How far apart one of Herbert's contact points may lie and still get a row in the solver, for
/// a physics step of `step_s`. Bullet keeps every point within its 2 cm breaking threshold and by
/// default solves them all, and each multibody row costs a pass over the arm's joints; a gap
/// closes only at the approach speed times the step, so points farther than two steps at the
/// fastest approach (kMaxApproach_mps) cannot touch before the next step makes them again.
double contactReach_m(double step_s);
/// The fastest any link of Herbert nears anything (chosen: 1 m/s, above the base's 0.25 m/s, its
/// 22.5 deg/s turn at the arm's 1 m reach and the arm's 0.3 rad/s joints together).
inline constexpr double kMaxApproach_mps = 1.0;

class RobotBody {
 public:
  /// `initial_joints` gives start positions (rad or m) by URDF joint name; others start at 0.
  /// Mimic joints follow their leader. Contact points farther apart than `contact_reach_m` get
  /// no solver row (contactReach_m). Throws InputError if a loop does not close at the start.
  RobotBody(const RobotDescription& description, btMultiBodyDynamicsWorld& world, const PlanarPose& start,
            const std::map<std::string, double>& initial_joints, double contact_reach_m);
  ~RobotBody();
  RobotBody(const RobotBody&) = delete;
  RobotBody& operator=(const RobotBody&) = delete;

  btMultiBody& multibody() { return *body_; }
  const btMultiBody& multibody() const { return *body_; }

  /// The Bullet link whose inbound joint is this URDF joint; throws std::out_of_range.
  int jointLink(const std::string& joint) const { return joint_links_.at(joint); }
  double jointPosition(const std::string& joint) const;
  double jointVelocity(const std::string& joint) const;
  /// Moving URDF joints in multibody link order, depth first (the trace's joint columns).
  const std::vector<std::string>& movableJoints() const { return movable_joints_; }

  /// World pose of any URDF link frame, sensor frames included.
  Eigen::Isometry3d linkFrame(const std::string& urdf_link) const;
  PlanarPose basePose() const;
  /// Base velocity in the world: (vx m/s, vy m/s, yaw rate rad/s).
  Eigen::Vector3d baseVelocity() const;

  /// Largest gap (m) among the loop closures: how well the parallelograms are closed.
  double maxLoopGap() const;
  /// Applies the URDF joint damping as joint torques; call once before each step.
  void beforeStep();
  /// Largest error (rad or m) of any mimic joint against its leader.
  double maxMimicError() const;
  /// Name of each multibody link: "planar_x", "planar_y", then each group's URDF frame link.
  const std::vector<std::string>& linkNames() const { return link_names_; }
  /// Total mass of the robot's URDF links (kg).
  double totalMass() const { return total_mass_kg_; }

 private:
  struct Group;
  Eigen::Isometry3d comFrame(int link) const;

  btMultiBodyDynamicsWorld& world_;
  std::unique_ptr<btMultiBody> body_;
  std::vector<std::unique_ptr<Group>> groups_;        ///< by Bullet link index
  std::map<std::string, int> joint_links_;
  std::map<std::string, std::pair<int, Eigen::Isometry3d>> frames_;  ///< URDF link -> (Bullet link, COM->frame)
  std::vector<std::string> movable_joints_;
  std::vector<std::string> link_names_;
  std::vector<double> damping_;                        ///< N m s/rad or N s/m, by Bullet link
  struct Closure {
    int link_a, link_b;
    Eigen::Vector3d pivot_a, pivot_b;  ///< in the COM frames
  };
  std::vector<Closure> closures_;
  /// A mimic joint, held to multiplier * leader + offset by a gear constraint.
  struct Mimic {
    int link, leader;
    double multiplier, offset;
  };
  std::vector<Mimic> mimics_;
  double total_mass_kg_ = 0.0;
  struct Owned;
  std::unique_ptr<Owned> owned_;
};

}  // namespace herbert::robot
