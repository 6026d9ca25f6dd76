#pragma once
// A standard normal draw from one of the trial's named streams (sim/random.hpp), computed here
// rather than by std::normal_distribution so that every standard library gives the same numbers.

#include <cmath>
#include <numbers>

#include "sim/random.hpp"

namespace herbert::sensors {

/// Box-Muller: one N(0, 1) draw from two uniform draws.
inline double gaussian(Rng& rng) {
  const double u1 = 1.0 - uniform(rng, 0.0, 1.0);  // (0, 1]: the log stays finite
  const double u2 = uniform(rng, 0.0, 1.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace herbert::sensors
