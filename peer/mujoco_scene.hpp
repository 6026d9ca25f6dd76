#pragma once
// Herbert and his world in MuJoCo (Debian's libmujoco 2.2.2), for `herbert bench-peer`.
//
// MuJoCo's own URDF compiler reads Herbert's URDF (its visual meshes discarded, fixed links fused
// into their parents, as it does by default for URDF); the compiled robot is saved as MJCF and
// completed before the scene is compiled once more:
//   - base_link, which the compiler fuses into the world, becomes a body on two slides and a yaw
//     hinge, like the three virtual joints of sim/robot_body.hpp, with the URDF's base inertia;
//   - the loop closures become `connect` equalities, the mimic jaw a `joint` equality;
//   - position actuators hold the base and the driven joints (shoulder, elbow, jaws) where the
//     trial started them: the bench's "commands at their defaults";
//   - the world's static parts become world geoms (boxes, cylinders, meshes), the floor a plane,
//     each can a free body, filtered into the same collision groups as sim/collision_groups.hpp;
//   - one site and rangefinder per ring IR, looking along the IR's axis.
// Compile once, then step (the model is immutable, the data mutable), as MuJoCo is meant to run.

#include <memory>
#include <string>
#include <vector>

#include "peer/mujoco_scene_def.hpp"

struct mjModel_;
struct mjData_;

namespace herbert::peer {

/// Position-servo gains holding the scene still (chosen: stiff enough to hold a 45 kg base and the
/// parked arm within a millimetre, soft enough for explicit Euler at 240 Hz; not from the report).
inline constexpr double kBaseHold_n_per_m = 2.0e4;
inline constexpr double kBaseDamping_n_s_per_m = 2.0e3;     ///< about critical for 45 kg
inline constexpr double kYawHold_n_m_per_rad = 2.0e3;
inline constexpr double kYawDamping_n_m_s_per_rad = 1.5e2;
inline constexpr double kArmHold_n_m_per_rad = 400.0;       ///< shoulder and elbow, torque capped at the URDF effort
inline constexpr double kJawHold_n_per_m = 400.0;           ///< force capped at the URDF effort

/// The linked library's version, e.g. "2.2.2".
std::string mujocoVersion();

/// The MJCF text of the whole scene. Throws InputError if MuJoCo cannot compile the URDF.
std::string mujocoSceneXml(const PeerSceneDef& def);

/// What the compiled model holds and how MuJoCo will solve it.
struct MujocoModelSummary {
  int bodies = 0;        ///< world body included
  int joints = 0;
  int dofs = 0;
  int geoms = 0;
  int rangefinders = 0;
  int actuators = 0;
  int equalities = 0;
  std::string solver;      ///< "Newton", "CG" or "PGS"
  std::string integrator;  ///< "Euler" (semi-implicit), "RK4" or "implicit"
  std::string cone;        ///< friction cone: "pyramidal" or "elliptic"
  int iterations = 0;      ///< the solver's most per step
  double tolerance = 0.0;  ///< it stops earlier once the cost improves less than this
  double timestep_s = 0.0;
};

class MujocoScene {
 public:
  /// Compiles the scene and puts it in its start state. Throws InputError (file: MuJoCo's message).
  explicit MujocoScene(const PeerSceneDef& def);
  ~MujocoScene();
  MujocoScene(const MujocoScene&) = delete;
  MujocoScene& operator=(const MujocoScene&) = delete;

  /// One mj_step: physics and, unless switched off, every sensor (the rangefinders).
  void step();
  /// Switches the sensors' evaluation on (as built) or off (mjDSBL_SENSOR).
  void enableSensors(bool on);

  const mjModel_& model() const { return *model_; }
  const mjData_& data() const { return *data_; }

  MujocoModelSummary summary() const;
  int rangefinders() const { return static_cast<int>(rangefinder_names_.size()); }
  int contacts() const;      ///< active contacts after the last step
  /// The rangefinder's distance to the first geom along its axis (its own body's geoms passed
  /// through), m; -1 if the ray meets nothing.
  double range_m(int rangefinder) const;
  const std::string& rangefinderName(int rangefinder) const { return rangefinder_names_[rangefinder]; }
  /// Base position in the plane and heading, as robot::RobotBody::basePose.
  robot::PlanarPose basePose() const;
  double time_s() const;
  /// Names of the first MuJoCo warnings raised (bad accelerations, contact overflow), empty if none.
  std::string warnings() const;

 private:
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  std::vector<std::string> rangefinder_names_;
  std::vector<int> rangefinder_adr_;  ///< each one's place in sensordata
  int base_x_ = -1, base_y_ = -1, base_yaw_ = -1;  ///< qpos addresses
};

}  // namespace herbert::peer
