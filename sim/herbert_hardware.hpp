#pragma once
// Herbert's actuators behind the body interface: the synchro-drive base, the shoulder, elbow
// and finger servos, the mutant's Cartesian control, and the sprung finger pivot. Commands are
// latched by command() and act from the next step; readings are what the boards could read.

#include <map>
#include <memory>
#include <string>

#include "controller/arm_space.hpp"
#include "sim/arm_kinematics.hpp"
#include "sim/base_drive.hpp"
#include "sim/body_interface.hpp"
#include "sim/mutant.hpp"
#include "sim/robot_body.hpp"
#include "sim/servo.hpp"

class btMultiBodyDynamicsWorld;

namespace herbert {

struct HardwareDef {
  BaseDriveDef base;
  /// Shoulder and elbow: not given in the report; chosen so the hand reaches 33 mm/s everywhere
  /// in the logical workspace and holds the arm plus a 1 lb can at full extension (3.1).
  ServoDef shoulder{0.25, 0.05, 4000.0, 80.0};
  ServoDef elbow{0.25, 0.05, 3000.0, 40.0};
  /// Fingers (3.1): 3"/s (separation, so 1.5"/s per jaw), grip force up to about 10 lb (44 N).
  ServoDef jaw{1.5 * 0.0254, 0.05, 2000.0, 44.0};
  /// Finger pivot (3.2): it lifts off its stop at a backward torque of 3 oz-in (0.021 N m).
  double pivot_trip_torque_nm = 3.0 * 0.278 * 0.0254;
  double pivot_spring_nm_per_rad = 0.5;  ///< chosen: a 1 degree rock costs another 0.009 N m
  /// Where the fingertips start: by default the parking spot of AT-HOME (3.5, figure 3-11), the
  /// controller's own kHome, so the body starts exactly where HOME parks it.
  double park_beyond_edge_m = controller::arm_space::kHome.x_m;
  double park_height_m = controller::arm_space::kHome.z_m;
  double start_jaw_separation_m = 0.108;  ///< fully open
};

/// The joint angles (rad, m) of the whole arm, passive parallelogram joints included, that put
/// the fingertips at `tip` (arm plane) with the jaws `separation_m` apart.
std::map<std::string, double> armConfiguration(const arm::ArmGeometry& geometry, const Eigen::Vector2d& tip,
                                               double separation_m);

class HerbertHardware {
 public:
  /// The body must already stand in its start configuration (armConfiguration).
  HerbertHardware(const HardwareDef& def, const robot::RobotDescription& description, robot::RobotBody& body,
                  btMultiBodyDynamicsWorld& world);

  void command(const body::ActuatorCommands& commands) { commands_ = commands; }
  /// Turns the latched commands into motor targets and joint torques for the coming step.
  void beforeStep(double dt_s);
  /// Integrates what the hardware measures over the step just taken.
  void afterStep(double dt_s);

  body::ArmReadout armReadout() const;
  body::BaseReadout baseReadout() const { return base_.readout(); }
  const arm::ArmGeometry& geometry() const { return geometry_; }
  /// Fingertip centre in the arm plane from the servo positions (what the mutant reports).
  Eigen::Vector2d tipFromJoints() const;

 private:
  HardwareDef def_;
  arm::ArmGeometry geometry_;
  robot::RobotBody& body_;
  BaseDrive base_;
  Servo shoulder_, elbow_, jaw_;
  arm::Mutant mutant_;
  int pivot_link_;
  double pivot_preload_nm_;  ///< spring torque at the stop, lifting the assembly's weight
  double last_dt_s_ = 1.0 / 240;
  body::ActuatorCommands commands_;
};

}  // namespace herbert
