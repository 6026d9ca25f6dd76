#include "controller/arm_space.hpp"

#include <cmath>

namespace herbert::controller::arm_space {

Predicates predicates(HandPosition hand) {
  const double dx = hand.x_m - kHome.x_m;
  const double dz = hand.z_m - kHome.z_m;
  return {.at_home = std::abs(dx) <= kAtHomeHalf_m && std::abs(dz) <= kAtHomeHalf_m,
          .in_yard = std::abs(dx) <= kInYardHalf_m && std::abs(dz) <= kInYardHalf_m,
          .above_home = dz > 0.0,
          .beyond_home = dx > 0.0,
          .beyond_space = hand.x_m > kSpaceFar_m,
          .above_space = hand.z_m > kAboveSpace_m,
          .in_space = hand.x_m > kInSpace_m,
          .behind_space = hand.x_m < kSpaceInner_m};
}

}  // namespace herbert::controller::arm_space
