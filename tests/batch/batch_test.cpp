// `herbert batch` through the built binary: the trial table is the same whatever the number of
// workers, trial k runs seed S + k, the summary states the table's rate and Wilson interval,
// --min-success exits 3 below it, and bad input or a database of another batch exits 2.

#include <gtest/gtest.h>

#include <cstdio>

#include "batch/wilson_interval.hpp"
#include "tests/batch/batch_cli.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

using test_support::kCoinScenario;
using test_support::runHerbert;
using test_support::ScratchDir;
using test_support::tableRows;
using test_support::trialTable;

/// coin.yaml's seed; its experiment runs 6 trials.
constexpr std::uint64_t kCoinSeed = 100;
constexpr std::size_t kCoinTrials = 6;

std::int64_t successes(const std::filesystem::path& db) {
  return std::stoll(tableRows(db, "SELECT count(*) FROM trials WHERE outcome = 'success'").at(0));
}

TEST(Batch, OneOrTwoWorkersGiveTheSameTrialTable) {
  const ScratchDir dir;
  const auto one = runHerbert({"batch", kCoinScenario, "--jobs", "1", "--out", (dir / "j1").string()});
  ASSERT_EQ(one.status, 0) << one.err;
  const auto two = runHerbert({"batch", kCoinScenario, "--jobs", "2", "--out", (dir / "j2").string()});
  ASSERT_EQ(two.status, 0) << two.err;
  const auto table = trialTable(dir / "j1" / "results.sqlite");
  EXPECT_EQ(table, trialTable(dir / "j2" / "results.sqlite"));
  // The experiment's 6 trials, trial k with seed 100 + k; each ran (a digest) and either
  // succeeded at once or timed out at 0.5 s.
  ASSERT_EQ(table.size(), kCoinTrials);
  const auto seeds = tableRows(dir / "j1" / "results.sqlite", "SELECT trial_index, seed, outcome FROM trials ORDER BY trial_index");
  for (std::size_t k = 0; k < kCoinTrials; ++k) {
    const std::string prefix = std::to_string(k) + "|" + std::to_string(kCoinSeed + k) + "|";
    EXPECT_TRUE(seeds[k].starts_with(prefix)) << seeds[k];
    EXPECT_TRUE(seeds[k].ends_with("|success") || seeds[k].ends_with("|timeout")) << seeds[k];
  }
  // The seeds draw different starts: the west 60% of the region succeeds, the rest does not.
  const std::int64_t s = successes(dir / "j1" / "results.sqlite");
  EXPECT_GT(s, 0);
  EXPECT_LT(s, static_cast<std::int64_t>(kCoinTrials));
  // Wall times are kept apart, one per trial.
  EXPECT_EQ(tableRows(dir / "j2" / "results.sqlite", "SELECT count(*) FROM wall_times").at(0), "6");
}

TEST(Batch, SummaryStatesTheRateAndWilsonIntervalOfTheTable) {
  const ScratchDir dir;
  const auto run = runHerbert({"batch", kCoinScenario, "--trials", "4", "--out", dir.path().string()});
  ASSERT_EQ(run.status, 0) << run.err;
  const std::int64_t s = successes(dir / "results.sqlite");
  const auto interval = batch::wilsonInterval(s, 4);
  char expected[256];
  std::snprintf(expected, sizeof expected, "coin: %lld/4 successes, rate %.3f, Wilson 95%% interval [%.3f, %.3f] -> %s\n",
                static_cast<long long>(s), interval.rate, interval.low, interval.high, (dir / "results.sqlite").c_str());
  EXPECT_EQ(run.out, expected);
  EXPECT_EQ(trialTable(dir / "results.sqlite").size(), 4u);
}

TEST(Batch, MinSuccessExitsThreeBelowTheRate) {
  const ScratchDir dir;
  const auto run = runHerbert({"batch", kCoinScenario, "--out", dir.path().string()});
  ASSERT_EQ(run.status, 0) << run.err;
  const double rate = static_cast<double>(successes(dir / "results.sqlite")) / kCoinTrials;
  ASSERT_LT(rate, 1.0);  // coin.yaml's 6 seeds do not all succeed (checked above)
  // --resume with every trial done runs nothing and judges the table again.
  char at_rate[32], above_rate[32];
  std::snprintf(at_rate, sizeof at_rate, "%.6f", rate - 1e-6);
  std::snprintf(above_rate, sizeof above_rate, "%.6f", rate + 0.01);
  const auto passes = runHerbert({"batch", kCoinScenario, "--out", dir.path().string(), "--resume", "--min-success", at_rate});
  EXPECT_EQ(passes.status, 0) << passes.err;
  const auto fails = runHerbert({"batch", kCoinScenario, "--out", dir.path().string(), "--resume", "--min-success", above_rate});
  EXPECT_EQ(fails.status, 3) << fails.err;
  EXPECT_NE(fails.err.find("below the minimum"), std::string::npos) << fails.err;
  EXPECT_EQ(trialTable(dir / "results.sqlite").size(), kCoinTrials);  // nothing ran twice
}

TEST(Batch, BadScenarioExitsTwoWithFileAndLineAndWritesNothing) {
  const ScratchDir dir;
  const std::string bad = "tests/data/broken/scenario_unknown_level.yaml";
  const auto run = runHerbert({"batch", bad, "--out", (dir / "out").string()});
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(run.err.starts_with(bad + ":9: ")) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Batch, ADatabaseOfAnotherBatchOrWithoutResumeExitsTwo) {
  const ScratchDir dir;
  const std::string out = dir.path().string();
  ASSERT_EQ(runHerbert({"batch", kCoinScenario, "--trials", "1", "--out", out}).status, 0);
  const auto other = runHerbert({"batch", "tests/data/batch/coin-baseline.yaml", "--trials", "1", "--out", out, "--resume"});
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("holds scenario 'coin', not 'coin-baseline'"), std::string::npos) << other.err;
  const auto again = runHerbert({"batch", kCoinScenario, "--trials", "1", "--out", out});
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("pass --resume"), std::string::npos) << again.err;
  const auto shard = runHerbert({"batch", kCoinScenario, "--trials", "1", "--out", out, "--resume", "--shard", "1/2"});
  EXPECT_EQ(shard.status, 2);
  EXPECT_NE(shard.err.find("holds shard 0/1, not 1/2"), std::string::npos) << shard.err;
  EXPECT_EQ(trialTable(dir / "results.sqlite").size(), 1u);
}

TEST(Batch, UsageErrorsExitTwo) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"batch", kCoinScenario, "--shard", "2/2"},
           {"batch", kCoinScenario, "--jobs", "0"},
           {"batch", kCoinScenario, "--min-success", "1.5"},
           {"batch", kCoinScenario, "--trials", "0"}}) {
    const auto run = runHerbert(args);
    EXPECT_EQ(run.status, 2) << args[2] << " " << args[3] << ": " << run.err;
  }
}

}  // namespace
}  // namespace herbert
