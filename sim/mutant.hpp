#pragma once
// The arm's "mutant" board (report 3.1): it turns one of the 10 relative directions of
// figure 3-10 into shoulder and elbow velocity bytes by inverse kinematics on the measured
// joint angles, so the hand moves about 1.3"/s in that direction. The bytes saturate near the
// workspace's edges, which is why the report's hand speed "varies somewhat across the workspace".

#include <cstdint>
#include <utility>

#include "sim/arm_kinematics.hpp"

namespace herbert::arm {

inline constexpr double kHandSpeed_mps = 1.3 * 0.0254;  ///< 3.1: "approximately 1.3 inches per second"

class Mutant {
 public:
  /// Full-scale rates (rad/s at byte 127) of the shoulder and elbow servos.
  Mutant(const ArmGeometry& geometry, double shoulder_full_scale_radps, double elbow_full_scale_radps);

  /// Shoulder and elbow bytes that move the fingertips along `direction`.
  std::pair<std::int8_t, std::int8_t> servoBytes(body::ArmDirection direction, double shoulder_rad,
                                                 double elbow_rad) const;

 private:
  ArmGeometry geometry_;
  double shoulder_full_scale_radps_;
  double elbow_full_scale_radps_;
};

}  // namespace herbert::arm
