// The arm experiment of report 3.7 as a regression: 30 trials spread evenly over the three
// environments of figures 3-14 to 3-16 (can on the table, on a book, behind a book), run by
// `herbert batch` as a user would. The report: 90% success. The test fails when the report's
// rate lies above the simulated rate's Wilson 95% interval. The trials are seeded, so the
// outcome is fixed for a given build; were the 30 outcomes fresh draws of a robot whose true
// rate is 0.9, the interval would miss it from below about 2.5% of the time.

#include <gtest/gtest.h>

#include <string>

#include "batch/wilson_interval.hpp"
#include "tests/batch/batch_cli.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

using test_support::runHerbert;
using test_support::ScratchDir;
using test_support::tableRows;

/// Report 3.7: "On 30 consecutive trials, evenly distributed between the three environments
/// ... the hand achieved a 90% overall success rate."
constexpr double kReportRate = 0.9;
constexpr int kTrialsPerEnvironment = 10;

TEST(Regression, TheArmGraspsInNineOfTenTrialsOverItsThreeEnvironments) {
  const ScratchDir dir;
  std::int64_t successes = 0, trials = 0;
  for (const std::string environment : {"table", "pedestal", "barrier"}) {
    const auto out = dir / environment;
    const auto run = runHerbert({"batch", "scenarios/experiments/arm-" + environment + ".yaml", "--trials",
                                 std::to_string(kTrialsPerEnvironment), "--jobs", "2", "--out", out.string()});
    ASSERT_EQ(run.status, 0) << run.err;
    const auto db = out / "results.sqlite";
    const std::int64_t s = std::stoll(tableRows(db, "SELECT count(*) FROM trials WHERE outcome = 'success'").at(0));
    RecordProperty("successes_" + environment, std::to_string(s));
    successes += s;
    trials += kTrialsPerEnvironment;
    // No trial may crash or diverge: a failure is the robot's, never the simulator's.
    EXPECT_EQ(tableRows(db, "SELECT count(*) FROM trials WHERE outcome IN ('crashed', 'wall_limit', 'physics_error')")
                  .at(0),
              "0")
        << environment;
  }
  const auto interval = batch::wilsonInterval(successes, trials);
  RecordProperty("successes", std::to_string(successes) + " of " + std::to_string(trials));
  EXPECT_GE(interval.high, kReportRate) << successes << " of " << trials << ": interval [" << interval.low << ", "
                                        << interval.high << "]";
}

}  // namespace
}  // namespace herbert
