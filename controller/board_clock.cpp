#include "controller/board_clock.hpp"

#include <cmath>
#include <stdexcept>

namespace herbert::controller {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

BoardClock drawBoardClock(TimeNs nominal_period_ns, double max_skew, std::mt19937_64& rng) {
  if (nominal_period_ns <= 0) throw std::invalid_argument("a board's nominal period must be positive");
  if (!(max_skew >= 0.0 && max_skew < 1.0))
    throw std::invalid_argument("a board's clock skew must lie in [0, 1)");
  const double skew = max_skew * (2.0 * uniform01(rng) - 1.0);
  BoardClock clock;
  clock.period_ns = std::llround(static_cast<double>(nominal_period_ns) * (1.0 + skew));
  clock.phase_ns = static_cast<TimeNs>(uniform01(rng) * static_cast<double>(clock.period_ns));
  return clock;
}

TimeNs nextRun(const BoardClock& clock, TimeNs after_ns) {
  if (after_ns <= clock.phase_ns) return clock.phase_ns;
  const TimeNs k = (after_ns - clock.phase_ns + clock.period_ns - 1) / clock.period_ns;
  return clock.phase_ns + k * clock.period_ns;
}

}  // namespace herbert::controller
