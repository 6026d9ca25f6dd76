#include "sim/servo.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include <algorithm>
#include <cmath>

namespace herbert {

namespace {
/// A small effort always available, so a free joint follows a tiny error promptly.
constexpr double kEffortFloorFraction = 0.02;
}  // namespace

Servo::Servo(const ServoDef& def, btMultiBody& body, int link, btMultiBodyDynamicsWorld& world)
    : def_(def), body_(body), link_(link), world_(world),
      motor_(std::make_unique<btMultiBodyJointMotor>(&body, link, 0.0, 0.0)),
      setpoint_(std::clamp(body.getJointPos(link), def.lower, def.upper)) {
  motor_->setErp(1.0);
  world_.addMultiBodyConstraint(motor_.get());
}

Servo::~Servo() { world_.removeMultiBodyConstraint(motor_.get()); }

double Servo::position() const { return body_.getJointPos(link_); }

void Servo::update(double dt_s) {
  const double rate = def_.full_scale_rate * command_ / 127.0;
  setpoint_ = std::clamp(setpoint_ + rate * dt_s, def_.lower, def_.upper);
  const double err = error();
  // Bullet's motor drives the joint velocity toward kd * target + kp * error / dt (kd = 1):
  // kp = dt / tau makes the free response first order with time constant tau. The impulse
  // limit makes the effort proportional to the error, as in an analog P loop, up to the motor's limit.
  motor_->setVelocityTarget(rate, 1.0);
  motor_->setPositionTarget(setpoint_, dt_s / def_.time_constant_s);
  const double effort = std::min(def_.max_effort, def_.stiffness * std::abs(err) + kEffortFloorFraction * def_.max_effort);
  motor_->setMaxAppliedImpulse(effort * dt_s);
}

double Servo::effort(double dt_s) const { return motor_->getAppliedImpulse(0) / dt_s; }

}  // namespace herbert
