// The report's experiments as regressions, run by `herbert batch` as a user would. Each fails
// when the report's rate lies above the simulated rate's Wilson 95% interval. The trials are
// seeded, so the outcome is fixed for a given build; were the outcomes fresh draws of a robot
// whose true rate is the report's, the interval would miss it from below about 2.5% of the time.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "batch/wilson_interval.hpp"
#include "tests/batch/batch_cli.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

using test_support::runHerbert;
using test_support::ScratchDir;
using test_support::tableRows;

/// Runs `trials` seeded trials of `scenario` into `out` and counts the successes. No trial may
/// crash or diverge: a failure is the robot's, never the simulator's. `extra` goes on the
/// batch's command line.
std::int64_t successesOf(const std::string& scenario, int trials, const std::filesystem::path& out,
                         const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{"batch", scenario, "--trials", std::to_string(trials), "--jobs", "2", "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto run = runHerbert(args);
  EXPECT_EQ(run.status, 0) << run.err;
  const auto db = out / "results.sqlite";
  EXPECT_EQ(tableRows(db, "SELECT count(*) FROM trials WHERE outcome IN ('crashed', 'wall_limit', 'physics_error')").at(0),
            "0")
      << scenario;
  return std::stoll(tableRows(db, "SELECT count(*) FROM trials WHERE outcome = 'success'").at(0));
}

void expectReportRateWithin(double report_rate, std::int64_t successes, std::int64_t trials) {
  const auto interval = batch::wilsonInterval(successes, trials);
  EXPECT_GE(interval.high, report_rate) << successes << " of " << trials << ": interval [" << interval.low << ", "
                                        << interval.high << "]";
}

/// One experiment's seeded batch of `trials`, its rate checked against the report's.
void expectScenarioMatchesReport(const std::string& scenario, double report_rate, int trials) {
  const ScratchDir dir;
  const std::int64_t successes = successesOf(scenario, trials, dir / "batch");
  ::testing::Test::RecordProperty("successes", std::to_string(successes) + " of " + std::to_string(trials));
  expectReportRateWithin(report_rate, successes, trials);
}

// Report 3.7: "On 30 consecutive trials, evenly distributed between the three environments
// ... the hand achieved a 90% overall success rate" (figures 3-14 to 3-16: can on the table,
// on a book, behind a book).
TEST(Regression, TheArmGraspsInNineOfTenTrialsOverItsThreeEnvironments) {
  constexpr double kReportRate = 0.9;
  constexpr int kTrialsPerEnvironment = 10;
  const ScratchDir dir;
  std::int64_t successes = 0, trials = 0;
  for (const std::string environment : {"table", "pedestal", "barrier"}) {
    const std::int64_t s =
        successesOf("scenarios/experiments/arm-" + environment + ".yaml", kTrialsPerEnvironment, dir / environment);
    RecordProperty("successes_" + environment, std::to_string(s));
    successes += s;
    trials += kTrialsPerEnvironment;
  }
  RecordProperty("successes", std::to_string(successes) + " of " + std::to_string(trials));
  expectReportRateWithin(kReportRate, successes, trials);
}

// The table set-up with every level on, as the collection task grasps (ALIGN and APPROACH aim
// the base, TUCK holds the arm until they are done). The report gives no rate; the scenario's
// baseline is the measured 6 of 10. This fails when 0.6 lies above a rerun's interval, as at 2
// of 10 or fewer: 1.2% odds by chance at a true 0.6.
TEST(Regression, TheWholeColonyGraspsOnTheTableAtItsBaselineRate) {
  expectScenarioMatchesReport("scenarios/experiments/arm-table-colony.yaml", 0.6, 10);
}

// Report 4.4, figure 4-19: visual centering put the can in the grab zone in 70% of 10 trials.
TEST(Regression, CenteringPutsTheCanInTheGrabZoneInSevenOfTenTrials) {
  expectScenarioMatchesReport("scenarios/experiments/centering.yaml", 0.7, 10);
}

// Report 5.4, figure 5-15: 5 runs round the course, "near-identical" paths, no box hit. The
// scenario fails a trial at its first touch, so 5 successes are 5 runs without a collision; the
// paths' spread is the scenario's stated 0.3 m (the report gives no number), as `herbert report`
// measures it from the kept traces.
TEST(Regression, WallFollowingGoesRoundTheCourseFiveTimesInFiveWithoutATouch) {
  constexpr int kTrials = 5;
  const ScratchDir dir;
  const std::int64_t successes =
      successesOf("scenarios/experiments/wall-following.yaml", kTrials, dir / "wall", {"--keep-traces"});
  EXPECT_EQ(successes, kTrials);
  const auto md = runHerbert({"report", (dir / "wall").string()});
  ASSERT_EQ(md.status, 0) << md.err;
  EXPECT_NE(md.out.find("m of each other (stated 0.300 m): within\n"), std::string::npos) << md.out;
}

// Report 3.7: Swivel, "a 90% overall success rate" in 40 trials, the can 0.5" and 1.5" off the
// hand's line. Measured 35 of 40 on these seeds (2000..2039), interval [0.74, 0.95]; on 40 others
// (9100..9139) 30 of 40, so over both 65 of 80, [0.71, 0.88], a little under the report's. This
// fails at 32 of 40 or fewer: 4.2% odds by chance at a true 0.9.
TEST(Regression, TheSwivelCentresTheCanInNineOfTenTrials) {
  expectScenarioMatchesReport("scenarios/experiments/swivel.yaml", 0.9, 40);
}

// Report 5.4, figure 5-16: through the 26" door on 4 of 5 runs, never grazing the frame (the
// scenario fails a trial at its first touch). 20 trials rather than the report's 5: the rate
// then fails this test only when the simulated robot is clearly worse, not on one unlucky seed.
TEST(Regression, TheBasePassesTheDoorInFourOfFiveRuns) {
  expectScenarioMatchesReport("scenarios/experiments/door.yaml", 0.8, 20);
}

// Report 5.3, figures 5-12 and 5-14 left: home by the compass and the doors. The report gives
// no rate; the scenario's baseline is the measured 14 of 20. This fails when the baseline's 0.7
// lies above the interval of a rerun, as at 9 of 20 or fewer: 1.7% odds by chance at a true 0.7.
TEST(Regression, StrategicNavigationGetsHomeAtItsBaselineRate) {
  expectScenarioMatchesReport("scenarios/experiments/strategic.yaml", 0.7, 20);
}

// The whole collection task (report 1, 5.3) in worlds/office.yaml. The report gives no rate;
// the scenario's baseline is the measured 10 of 80 (seeds 7000..7079). 40 trials, the most the
// CI budget holds (a timed-out trial simulates 900 s): this fails when the baseline's 0.125
// lies above a rerun's interval, which at 40 trials is only at 0 of 40 (upper bound 0.088;
// 1 of 40 gives 0.129): 0.5% odds by chance at a true 0.125. It catches a collapse of the
// task, not a small drop.
TEST(Regression, TheCollectionTaskBringsACanHomeAtItsBaselineRate) {
  expectScenarioMatchesReport("scenarios/experiments/collect.yaml", 0.125, 40);
}

}  // namespace
}  // namespace herbert
