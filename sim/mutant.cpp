#include "sim/mutant.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace herbert::arm {

Mutant::Mutant(const ArmGeometry& geometry, double shoulder_full_scale_radps, double elbow_full_scale_radps)
    : geometry_(geometry),
      shoulder_full_scale_radps_(shoulder_full_scale_radps),
      elbow_full_scale_radps_(elbow_full_scale_radps) {}

std::pair<std::int8_t, std::int8_t> Mutant::servoBytes(body::ArmDirection direction, double shoulder_rad,
                                                       double elbow_rad) const {
  const Eigen::Vector2d v = kHandSpeed_mps * directionVector(direction);
  if (v.isZero()) return {0, 0};
  const Eigen::Matrix2d j = geometry_.jacobian(shoulder_rad, elbow_rad);
  if (std::abs(j.determinant()) < 1e-6) return {0, 0};  // singular: the arm is straight
  const Eigen::Vector2d rates = j.inverse() * v;
  Eigen::Vector2d bytes(127.0 * rates.x() / shoulder_full_scale_radps_, 127.0 * rates.y() / elbow_full_scale_radps_);
  // Saturate both together, so the hand keeps its direction and only slows down.
  const double largest = bytes.cwiseAbs().maxCoeff();
  if (largest > 127.0) bytes *= 127.0 / largest;
  return {static_cast<std::int8_t>(std::lround(bytes.x())), static_cast<std::int8_t>(std::lround(bytes.y()))};
}

}  // namespace herbert::arm
