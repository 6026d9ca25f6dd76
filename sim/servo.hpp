#pragma once
// An analog position servo whose setpoint integrates an 8-bit velocity command (report 3.1,
// figure 3-3): shoulder, elbow and fingers. No tachometer: the loop acts on position error
// only, with a force proportional to the error up to the motor's limit.

#include <cstdint>
#include <memory>

class btMultiBody;
class btMultiBodyDynamicsWorld;
class btMultiBodyJointMotor;

namespace herbert {

/// Units are the joint's: rad and N m for a hinge, m and N for a slide.
struct ServoDef {
  double full_scale_rate = 0.25;   ///< setpoint rate at command +127 (per second)
  double time_constant_s = 0.05;   ///< position error decays with this time constant when free
  double stiffness = 4000.0;       ///< effort per unit of position error (analog loop gain)
  double max_effort = 80.0;        ///< the motor's limit
  double lower = -1e9, upper = 1e9;  ///< the integrator's rails (the joint's limits)
};

class Servo {
 public:
  Servo(const ServoDef& def, btMultiBody& body, int link, btMultiBodyDynamicsWorld& world);
  ~Servo();
  Servo(const Servo&) = delete;
  Servo& operator=(const Servo&) = delete;

  /// The 8-bit velocity command, -127..127 (-128 reads as -127).
  void setCommand(std::int8_t command) { command_ = command < -127 ? -127 : command; }
  std::int8_t command() const { return command_; }
  /// Integrates the setpoint over dt and sets the motor's targets for the coming step.
  void update(double dt_s);

  double setpoint() const { return setpoint_; }
  double position() const;
  double error() const { return setpoint_ - position(); }  ///< the servo error the report's modules watch
  /// Effort the motor applied in the last step (N m or N), signed along the joint axis.
  double effort(double dt_s) const;

 private:
  ServoDef def_;
  btMultiBody& body_;
  int link_;
  btMultiBodyDynamicsWorld& world_;
  std::unique_ptr<btMultiBodyJointMotor> motor_;
  std::int8_t command_ = 0;
  double setpoint_;
};

}  // namespace herbert
