// Board clocks (report 2.3): about 10 packets a second, periods skewed up to 20%, arbitrary
// phases, all drawn from an injected generator.

#include "controller/board_clock.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "controller/colony.hpp"
#include "controller/hand.hpp"

namespace herbert::controller {
namespace {

TEST(BoardClock, UniformDrawUsesTheGeneratorsRawOutput) {
  std::mt19937_64 rng(42), copy(42);
  const double u = uniform01(rng);
  EXPECT_EQ(u, static_cast<double>(copy() >> 11) * 0x1.0p-53);  // top 53 bits / 2^53, no std distribution
  EXPECT_GE(u, 0.0);
  EXPECT_LT(u, 1.0);
}

TEST(BoardClock, PeriodSkewStaysWithin20PercentAndPhaseWithinAPeriod) {
  // 10000 boards. Every period lies in 100 ms * [0.8, 1.2] and every phase in [0, period). The
  // draws also cover the range: the chance that none of 10000 uniform skews falls below -15%
  // (or above +15%) is 0.875^10000, about 1e-580.
  std::mt19937_64 rng(7);
  TimeNs shortest = kPacketPeriod_ns, longest = kPacketPeriod_ns;
  for (int i = 0; i < 10000; ++i) {
    const BoardClock clock = drawBoardClock(kPacketPeriod_ns, kMaxClockSkew, rng);
    ASSERT_GE(clock.period_ns, milliseconds(80));
    ASSERT_LE(clock.period_ns, milliseconds(120));
    ASSERT_GE(clock.phase_ns, 0);
    ASSERT_LT(clock.phase_ns, clock.period_ns);
    shortest = std::min(shortest, clock.period_ns);
    longest = std::max(longest, clock.period_ns);
  }
  EXPECT_LT(shortest, milliseconds(85));
  EXPECT_GT(longest, milliseconds(115));
}

TEST(BoardClock, NoSkewGivesTheNominalPeriod) {
  std::mt19937_64 rng(1);
  EXPECT_EQ(drawBoardClock(milliseconds(100), 0.0, rng).period_ns, milliseconds(100));
  EXPECT_THROW(drawBoardClock(0, 0.0, rng), std::invalid_argument);
  EXPECT_THROW(drawBoardClock(milliseconds(100), 1.0, rng), std::invalid_argument);
}

TEST(BoardClock, RunsAtPhasePlusWholePeriods) {
  const BoardClock clock{.period_ns = milliseconds(100), .phase_ns = milliseconds(30)};
  EXPECT_EQ(nextRun(clock, 0), milliseconds(30));                      // the first run is the phase
  EXPECT_EQ(nextRun(clock, milliseconds(30)), milliseconds(30));       // a run at exactly that time
  EXPECT_EQ(nextRun(clock, milliseconds(30) + 1), milliseconds(130));  // then whole periods later
  EXPECT_EQ(nextRun(clock, milliseconds(1000)), milliseconds(1030));
}

std::vector<BoardClock> handClocks(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Colony colony(hand::handWiring(), rng);
  return {colony.clock(colony.board("grip")), colony.clock(colony.board("cradle"))};
}

TEST(BoardClock, PhasesAreTheSameForTheSameSeedAndDifferPerSeed) {
  const auto a = handClocks(1), b = handClocks(1), c = handClocks(2);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].phase_ns, b[i].phase_ns);  // same seed: bit-identical clocks
    EXPECT_EQ(a[i].period_ns, b[i].period_ns);
    EXPECT_NE(a[i].phase_ns, c[i].phase_ns);  // another seed: other phases (a tie has odds ~1e-8)
  }
  EXPECT_NE(a[0].phase_ns, a[1].phase_ns);  // two boards of one colony are out of phase
}

}  // namespace
}  // namespace herbert::controller
