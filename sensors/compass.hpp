#pragma once
// The Zemco flux-gate compass (report 5.1, figure 5-4), mounted about 24" (0.61 m) up: it reads
// the direction of the horizontal field where it stands, in the robot's frame, settles in about
// 0.1 s (a first-order lag on the sensed field), and puts out a quantized heading.
//
// Its unit carries a little permanent magnetism of its own (the base's motors and batteries:
// "hard iron", a fixed field in the robot's frame, drawn once per unit). Because that field turns
// with the robot, the deviation depends on the heading: the perceived cardinal directions are
// not quite orthogonal, most visibly where iron weakens the horizontal field (figure 5-4).

#include <Eigen/Geometry>

#include "sensors/magnetic_field.hpp"
#include "sim/body_interface.hpp"
#include "sim/random.hpp"

namespace herbert::sensors {

struct CompassDef {
  double rate_hz = 25.0;  ///< chosen: the report's modified Zemco updates faster than it settles (0.04 s < 0.1 s)
  /// First-order time constant: 3 tau = 0.1 s, settled to 5% in the report's tenth of a second.
  double time_constant_s = 0.1 / 3.0;
  int counts = 256;              ///< output word (chosen: 8 bits, 1.4 degrees a count)
  double hard_iron_ut = 2.5;     ///< unit's own field (chosen: 13% of the Earth's 19 uT horizontal)
  double noise_ut = 0.05;        ///< per-sample noise on each sensed component (chosen)
};

class FluxGateCompass {
 public:
  /// Draws the unit's hard-iron direction from `unit_calibration`.
  FluxGateCompass(const CompassDef& def, MagneticField field, Rng& unit_calibration);

  /// The horizontal field the flux gate sees, settled, in its own frame (x forward, y left), uT.
  Eigen::Vector2d sensedField(const Eigen::Isometry3d& compass_frame) const;
  Eigen::Vector2d sensedField(const Eigen::Isometry3d& compass_frame, const Eigen::Vector3d& field_ut) const;
  /// The settled, unquantized heading clockwise from perceived north, 0..2 pi.
  double settledHeading(const Eigen::Isometry3d& compass_frame) const;
  /// The same in a given world field (uT), for surveys that turn the robot on one spot.
  double settledHeading(const Eigen::Isometry3d& compass_frame, const Eigen::Vector3d& field_ut) const;
  /// Advances the lag to `time_s` and reads, `offset_rad` clockwise of the truth (an injected
  /// fault: a twisted mount). `noise` may be null.
  body::CompassReading sample(const Eigen::Isometry3d& compass_frame, double time_s, Rng* noise,
                              double offset_rad = 0.0);

  const MagneticField& field() const { return field_; }
  const Eigen::Vector2d& hardIron() const { return hard_iron_ut_; }

 private:
  CompassDef def_;
  MagneticField field_;
  Eigen::Vector2d hard_iron_ut_;
  Eigen::Vector2d filtered_ut_{0, 0};
  double last_time_s_ = 0.0;
  bool started_ = false;
};

/// Heading (rad) wrapped to 0..2 pi.
double wrapHeading(double rad);

}  // namespace herbert::sensors
