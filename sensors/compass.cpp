#include "sensors/compass.hpp"

#include <cmath>
#include <numbers>

#include "sensors/gaussian.hpp"

namespace herbert::sensors {

double wrapHeading(double rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  const double w = std::fmod(rad, two_pi);
  return w < 0.0 ? w + two_pi : w;
}

FluxGateCompass::FluxGateCompass(const CompassDef& def, MagneticField field, Rng& unit_calibration)
    : def_(def), field_(std::move(field)) {
  const double direction = uniform(unit_calibration, 0.0, 2.0 * std::numbers::pi);
  hard_iron_ut_ = def_.hard_iron_ut * Eigen::Vector2d(std::cos(direction), std::sin(direction));
}

Eigen::Vector2d FluxGateCompass::sensedField(const Eigen::Isometry3d& frame) const {
  return sensedField(frame, field_.at(frame.translation()));
}

Eigen::Vector2d FluxGateCompass::sensedField(const Eigen::Isometry3d& frame, const Eigen::Vector3d& field_ut) const {
  const Eigen::Vector3d local = frame.linear().transpose() * field_ut;
  return local.head<2>() + hard_iron_ut_;
}

double FluxGateCompass::settledHeading(const Eigen::Isometry3d& frame) const {
  return settledHeading(frame, field_.at(frame.translation()));
}

double FluxGateCompass::settledHeading(const Eigen::Isometry3d& frame, const Eigen::Vector3d& field_ut) const {
  // North lies at angle a (CCW) from the robot's forward axis: the robot faces a clockwise of north.
  const Eigen::Vector2d b = sensedField(frame, field_ut);
  return wrapHeading(std::atan2(b.y(), b.x()));
}

body::CompassReading FluxGateCompass::sample(const Eigen::Isometry3d& frame, double time_s, Rng* noise,
                                             double offset_rad) {
  Eigen::Vector2d b = sensedField(frame);
  if (noise) b += def_.noise_ut * Eigen::Vector2d(gaussian(*noise), gaussian(*noise));
  if (!started_) {
    filtered_ut_ = b;
    started_ = true;
  } else {
    // Exact first-order step over the interval since the last sample.
    const double keep = std::exp(-(time_s - last_time_s_) / def_.time_constant_s);
    filtered_ut_ = keep * filtered_ut_ + (1.0 - keep) * b;
  }
  last_time_s_ = time_s;
  body::CompassReading r;
  r.time_s = time_s;
  r.status = body::SensorStatus::Good;
  const double heading = wrapHeading(std::atan2(filtered_ut_.y(), filtered_ut_.x()) + offset_rad);
  r.heading_counts = static_cast<int>(std::lround(heading / (2.0 * std::numbers::pi) * def_.counts)) % def_.counts;
  r.heading_from_north_rad = 2.0 * std::numbers::pi * r.heading_counts / def_.counts;
  return r;
}

}  // namespace herbert::sensors
