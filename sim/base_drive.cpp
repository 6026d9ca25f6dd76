#include "sim/base_drive.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include <algorithm>
#include <cmath>

#include "sim/robot_body.hpp"

namespace herbert {

namespace {

double slew(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

double sign(body::BaseDrive d) { return static_cast<double>(static_cast<int>(d)); }

}  // namespace

BaseDrive::BaseDrive(const BaseDriveDef& def, robot::RobotBody& body, btMultiBodyDynamicsWorld& world)
    : def_(def), body_(body), world_(world) {
  auto make = [&](int link) {
    auto m = std::make_unique<btMultiBodyJointMotor>(&body_.multibody(), link, 0.0, 0.0);
    world_.addMultiBodyConstraint(m.get());
    return m;
  };
  motor_x_ = make(robot::kPlanarX);
  motor_y_ = make(robot::kPlanarY);
  motor_yaw_ = make(robot::kPlanarYaw);
}

BaseDrive::~BaseDrive() {
  for (auto* m : {motor_x_.get(), motor_y_.get(), motor_yaw_.get()}) world_.removeMultiBodyConstraint(m);
}

void BaseDrive::setCommands(body::BaseDrive translate, body::BaseDrive rotate) {
  latched_translate_ = translate;
  latched_rotate_ = rotate;
}

void BaseDrive::update(double dt_s) {
  // Sample the latched commands on the base's own period, counted in whole steps so the
  // instants do not drift.
  if (static_cast<double>(steps_) * dt_s + 0.5 * dt_s >= static_cast<double>(samples_) * def_.command_period_s) {
    translate_ = latched_translate_;
    rotate_ = latched_rotate_;
    ++samples_;
  }
  ++steps_;
  wheel_speed_mps_ = slew(wheel_speed_mps_, sign(translate_) * def_.speed_mps, def_.accel_mps2 * dt_s);
  steer_rate_radps_ = slew(steer_rate_radps_, sign(rotate_) * def_.turn_rate_radps, def_.turn_accel_radps2 * dt_s);

  // Backlash: the steering turns through its play before it drives the body.
  const double half_play = def_.backlash_rad / 2;
  const double play = play_rad_ + steer_rate_radps_ * dt_s;
  play_rad_ = std::clamp(play, -half_play, half_play);
  const bool engaged = play != play_rad_ || std::abs(play_rad_) == half_play;
  double rate = engaged && (steer_rate_radps_ * play_rad_ > 0.0) ? steer_rate_radps_ : 0.0;
  // Stiction: a body at rest breaks away only once the steering rate is large enough.
  if (std::abs(body_rate_radps_) < 1e-9 && std::abs(rate) < def_.breakaway_rate_radps) rate = 0.0;
  body_rate_radps_ = rate;

  // The wheels roll along a track: the body is pulled onto it, and where something holds the
  // body back the wheels slip, so the track never runs further than the slip distance ahead.
  const auto pose = body_.basePose();
  const Eigen::Vector3d at(pose.x_m, pose.y_m, pose.yaw_rad);
  const Eigen::Vector3d velocity(wheel_speed_mps_ * std::cos(pose.yaw_rad), wheel_speed_mps_ * std::sin(pose.yaw_rad),
                                 body_rate_radps_);
  if (steps_ == 1) track_ = at;
  track_ += velocity * dt_s;
  Eigen::Vector2d lag = track_.head<2>() - at.head<2>();
  if (lag.norm() > def_.slip_m) lag *= def_.slip_m / lag.norm();
  track_.head<2>() = at.head<2>() + lag;
  track_.z() = at.z() + std::clamp(track_.z() - at.z(), -def_.slip_rad, def_.slip_rad);

  const double kp = dt_s / def_.tracking_time_s;
  btMultiBodyJointMotor* motors[3] = {motor_x_.get(), motor_y_.get(), motor_yaw_.get()};
  for (int i = 0; i < 3; ++i) {
    motors[i]->setVelocityTarget(velocity[i], 1.0);
    motors[i]->setPositionTarget(track_[i], kp);
    motors[i]->setMaxAppliedImpulse((i < 2 ? def_.drive_force_n : def_.drive_torque_nm) * dt_s);
  }
}

void BaseDrive::sense(double dt_s) {
  const Eigen::Vector3d v = body_.baseVelocity();
  const double yaw = body_.basePose().yaw_rad;
  const double forward_mps = v.x() * std::cos(yaw) + v.y() * std::sin(yaw);
  readout_.odometer_m += forward_mps * dt_s;
  readout_.heading_enc_rad += steer_rate_radps_ * dt_s;
  // Stall (5.1): the drive is exerting itself, yet the body is not following it.
  const bool pushing = std::abs(wheel_speed_mps_) > 0.5 * def_.speed_mps;
  const bool slow = std::abs(forward_mps) < def_.stall_fraction * std::abs(wheel_speed_mps_);
  slow_for_s_ = pushing && slow ? slow_for_s_ + dt_s : 0.0;
  readout_.stalled = slow_for_s_ >= def_.stall_time_s;
}

}  // namespace herbert
