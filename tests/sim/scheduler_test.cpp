// The multi-rate scheduler: tasks run at their own period and phase on the simulated clock.
#include <gtest/gtest.h>

#include "sim/scheduler.hpp"

namespace herbert {
namespace {

TEST(Scheduler, RunsEachTaskAtItsPeriodAndPhase) {
  Scheduler clock(1.0 / 240);
  const int hand = clock.add("hand", 1.0 / 9.8);         // 3.2: hand sensors at 9.8 Hz
  const int arm = clock.add("arm", 1.0 / 14.3, 0.01);    // 3.1: mutant outputs at 14.3 Hz
  int hand_runs = 0, arm_runs = 0;
  std::int64_t first_arm = -1;
  for (std::int64_t step = 0; step < 240 * 10; ++step) {  // 10 simulated seconds
    hand_runs += clock.due(hand, step);
    if (clock.due(arm, step)) {
      if (first_arm < 0) first_arm = step;
      ++arm_runs;
    }
  }
  EXPECT_EQ(hand_runs, 98);   // 9.8 Hz x 10 s
  EXPECT_EQ(arm_runs, 143);   // 14.3 Hz x 10 s
  EXPECT_EQ(first_arm, 2);    // phase 10 ms is the step nearest 2 x 4.17 ms
}

TEST(Scheduler, ATaskFasterThanTheStepRunsEveryStep) {
  Scheduler clock(0.01);
  const int fast = clock.add("fast", 0.001);
  int runs = 0;
  for (std::int64_t step = 0; step < 100; ++step) runs += clock.due(fast, step);
  EXPECT_EQ(runs, 100);
}

TEST(Scheduler, RejectsANonPositivePeriod) {
  Scheduler clock(0.01);
  EXPECT_THROW(clock.add("bad", 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace herbert
