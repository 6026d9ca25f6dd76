#include "batch/wilson_interval.hpp"

#include <algorithm>
#include <cmath>

namespace herbert::batch {

RateInterval wilsonInterval(std::int64_t successes, std::int64_t trials, double z) {
  if (trials <= 0) return {};
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // Rounding can carry an end a hair past 0 or 1 at p = 0 or 1.
  return {p, std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace herbert::batch
