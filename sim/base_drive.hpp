#pragma once
// The synchro-drive base (report 3.6, 5.1): translation and rotation are independent resources,
// each commanded increase / decrease / don't change. There is no closed-loop velocity servo:
// the wheels slew toward the commanded speed at a fixed acceleration, the steering has backlash
// and sticks a little at the start of a turn, and the upper body's large rotational inertia is
// in the multibody itself. The drive pushes through force-limited motors, so a wall stops it.

#include <cmath>
#include <memory>

#include <Eigen/Core>
#include <cstdint>

#include "sim/body_interface.hpp"

class btMultiBodyDynamicsWorld;
class btMultiBodyJointMotor;

namespace herbert {

namespace robot {
class RobotBody;
}

/// None of these figures is in the report except the minimum turn (3.6: "about 5 degrees");
/// they are chosen, and the command period is set so that one command at the turn rate gives it.
struct BaseDriveDef {
  double speed_mps = 0.25;            ///< translation at Increase
  double accel_mps2 = 0.6;
  double turn_rate_radps = M_PI / 8;  ///< rotation at Increase (22.5 deg/s)
  double turn_accel_radps2 = 2.0;
  double command_period_s = 0.2;      ///< the base samples its commands this often (its command-language overhead)
  double backlash_rad = 0.017;        ///< steering play taken up before the body turns (1 degree)
  double breakaway_rate_radps = 0.08; ///< stiction: the body starts turning only above this steering rate
  double drive_force_n = 150.0;       ///< traction limit of the three wheels
  double drive_torque_nm = 60.0;      ///< steering torque limit
  double tracking_time_s = 0.05;      ///< the wheels pull the body back onto their track this fast
  double slip_m = 0.02;               ///< beyond this lag behind their track the wheels slip
  double slip_rad = 0.05;
  double stall_fraction = 0.25;       ///< stalled: moving slower than this share of the command...
  double stall_time_s = 0.5;          ///< ...for this long while the drive pushes
};

class BaseDrive {
 public:
  BaseDrive(const BaseDriveDef& def, robot::RobotBody& body, btMultiBodyDynamicsWorld& world);
  ~BaseDrive();
  BaseDrive(const BaseDrive&) = delete;
  BaseDrive& operator=(const BaseDrive&) = delete;

  /// Latches the commands; the drive acts on them at its next command sample.
  void setCommands(body::BaseDrive translate, body::BaseDrive rotate);
  /// Advances the drive's state by dt and sets the wheel motors for the coming step.
  void update(double dt_s);
  /// Integrates the encoders and the stall detector from the step just taken.
  void sense(double dt_s);
  body::BaseReadout readout() const { return readout_; }

 private:
  BaseDriveDef def_;
  robot::RobotBody& body_;
  btMultiBodyDynamicsWorld& world_;
  std::unique_ptr<btMultiBodyJointMotor> motor_x_, motor_y_, motor_yaw_;
  body::BaseDrive latched_translate_ = body::BaseDrive::Hold, latched_rotate_ = body::BaseDrive::Hold;
  body::BaseDrive translate_ = body::BaseDrive::Hold, rotate_ = body::BaseDrive::Hold;
  std::int64_t steps_ = 0;
  std::int64_t samples_ = 0;       ///< command samples taken so far
  Eigen::Vector3d track_{0, 0, 0};  ///< where the wheels have carried the body: x, y, yaw
  double wheel_speed_mps_ = 0.0;   ///< along the heading
  double steer_rate_radps_ = 0.0;  ///< the wheels' steering rate
  double play_rad_ = 0.0;          ///< position within the backlash, -backlash/2 .. +backlash/2
  double body_rate_radps_ = 0.0;   ///< what reaches the body through the gear
  double slow_for_s_ = 0.0;
  body::BaseReadout readout_;
};

}  // namespace herbert
