#pragma once
// A board's packet clock (report 2.3). Each of Herbert's processor boards ran on its own crystal:
// about 10 packets a second, "the clocks of the sender and receiver [may] differ by as much as
// 20% and ... have an arbitrary phase relative to each other". Here each board's period is the
// nominal one skewed by a uniform draw in [-max_skew, +max_skew], and its phase is a uniform draw
// in [0, period); the board runs at phase + k * period on the simulated clock.
//
// The draws come from an injected generator (the trial's "board phases" stream), turned into
// uniforms from its raw 64-bit output, never through std:: distributions, whose algorithms differ
// between standard libraries.

#include <random>

#include "controller/time.hpp"

namespace herbert::controller {

/// A uniform draw in [0, 1) from the top 53 bits of one raw output of `rng`.
double uniform01(std::mt19937_64& rng);

/// One board's clock.
struct BoardClock {
  TimeNs period_ns = kPacketPeriod_ns;  ///< time between its runs
  TimeNs phase_ns = 0;                  ///< its first run, in [0, period_ns)
};

/// Draws a clock: two draws from `rng`, skew first, then phase. 0 <= max_skew < 1.
BoardClock drawBoardClock(TimeNs nominal_period_ns, double max_skew, std::mt19937_64& rng);

/// When a board with `clock` runs: the first of phase + k * period (k >= 0) that is >= `after_ns`.
TimeNs nextRun(const BoardClock& clock, TimeNs after_ns);

}  // namespace herbert::controller
