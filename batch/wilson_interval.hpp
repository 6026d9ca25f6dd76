#pragma once
// The Wilson score interval of a success rate (Wilson 1927): unlike the normal approximation it
// stays inside [0, 1] and is honest at 0 of n and n of n, which small robot batches often give.

#include <cstdint>

namespace herbert::batch {

/// z for a two-sided 95% interval: the 0.975 quantile of the standard normal.
inline constexpr double kZ95 = 1.959963984540054;

struct RateInterval {
  double rate = 0.0;  ///< successes / trials; 0 when there are no trials
  double low = 0.0;   ///< the interval's ends, within [0, 1]
  double high = 1.0;
};

/// centre = (p + z^2/2n) / (1 + z^2/n), half width = z/(1 + z^2/n) * sqrt(p(1-p)/n + z^2/4n^2),
/// p = successes/trials. No trials: rate 0 and the whole of [0, 1].
RateInterval wilsonInterval(std::int64_t successes, std::int64_t trials, double z = kZ95);

}  // namespace herbert::batch
