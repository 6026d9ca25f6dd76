// `herbert report` states each batch's numbers beside its figure or baseline with the right
// verdict, in markdown and CSV; `herbert ablate` runs the colony intact and without each board.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <fstream>

#include "batch/wilson_interval.hpp"
#include "tests/batch/batch_cli.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

using test_support::kCoinScenario;
using test_support::runHerbert;
using test_support::ScratchDir;
using test_support::tableRows;

std::int64_t successes(const std::filesystem::path& db) {
  return std::stoll(tableRows(db, "SELECT count(*) FROM trials WHERE outcome = 'success'").at(0));
}

std::string fixed3(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

/// matches / better / worse, as the report defines them.
std::string verdict(double figure, const batch::RateInterval& i) {
  return figure < i.low ? "better" : figure > i.high ? "worse" : "matches";
}

TEST(Report, StatesEachBatchBesideItsFigureOrBaseline) {
  const ScratchDir dir;
  ASSERT_EQ(runHerbert({"batch", kCoinScenario, "--out", (dir / "coin").string()}).status, 0);
  ASSERT_EQ(runHerbert({"batch", "tests/data/batch/coin-baseline.yaml", "--trials", "4", "--out", (dir / "base").string()}).status, 0);
  const std::int64_t s_coin = successes(dir / "coin" / "results.sqlite");
  const std::int64_t s_base = successes(dir / "base" / "results.sqlite");
  const auto coin = batch::wilsonInterval(s_coin, 6), base = batch::wilsonInterval(s_base, 4);

  const auto md = runHerbert({"report", (dir / "coin").string(), (dir / "base").string()});
  ASSERT_EQ(md.status, 0) << md.err;
  // coin.yaml: report {rate 0.6, trials 10}; coin-baseline.yaml: baseline 1 of 100.
  const std::string expected =
      "| scenario | trials | successes | rate | 95% interval | figure | source | verdict |\n"
      "|---|---:|---:|---:|---|---:|---|---|\n"
      "| coin | 6 | " + std::to_string(s_coin) + " | " + fixed3(coin.rate) + " | [" + fixed3(coin.low) + ", " + fixed3(coin.high) +
      "] | 0.600 of 10 | tests/data/batch/coin.yaml: the area's share of the region | " + verdict(0.6, coin) + " |\n"
      "| coin-baseline | 4 | " + std::to_string(s_base) + " | " + fixed3(base.rate) + " | [" + fixed3(base.low) + ", " +
      fixed3(base.high) + "] | 0.010 of 100 | baseline | " + verdict(0.01, base) + " |\n";
  EXPECT_EQ(md.out, expected);

  const auto csv = runHerbert({"report", (dir / "coin").string(), "--csv"});
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(csv.out, "scenario,trials,successes,rate,low,high,reference_rate,reference_trials,reference_source,verdict\n"
                     "coin,6," + std::to_string(s_coin) + "," + fixed3(coin.rate) + "," + fixed3(coin.low) + "," + fixed3(coin.high) +
                     ",0.600,10,tests/data/batch/coin.yaml: the area's share of the region," + verdict(0.6, coin) + "\n");
}

// coin-paths.yaml's robot stands still, so the spread is the largest distance between two
// successful trials' starts (read back from the first row of each kept trace), to the
// servos' jitter: 1 mm, chosen.
TEST(Report, StatesTheBasePathSpreadUnderTheTable) {
  const ScratchDir dir;
  ASSERT_EQ(runHerbert({"batch", "tests/data/batch/coin-paths.yaml", "--keep-traces", "--out", dir.path().string()}).status, 0);
  std::vector<Eigen::Vector2d> starts;
  for (const auto& row : tableRows(dir / "results.sqlite", "SELECT trial_index FROM trials WHERE outcome = 'success'")) {
    std::ifstream trace(dir / "trials" / row / "trace.csv");
    std::string header, first;
    std::getline(trace, header);
    std::getline(trace, first);
    double t = 0, x = 0, y = 0;
    ASSERT_EQ(std::sscanf(first.c_str(), "%lf,%lf,%lf", &t, &x, &y), 3) << first;  // time_s, base_x_m, base_y_m
    starts.emplace_back(x, y);
  }
  ASSERT_GE(starts.size(), 2u);  // seeds 100..111 draw 4 starts in the area
  double spread_m = 0;
  for (const auto& a : starts)
    for (const auto& b : starts) spread_m = std::max(spread_m, (a - b).norm());

  const auto md = runHerbert({"report", dir.path().string()});
  ASSERT_EQ(md.status, 0) << md.err;
  const std::string prefix = "\ncoin-paths: the base paths of " + std::to_string(starts.size()) + " successful trials lie within ";
  const auto at = md.out.find(prefix);
  ASSERT_NE(at, std::string::npos) << md.out;
  const double reported_m = std::stod(md.out.substr(at + prefix.size()));
  EXPECT_NEAR(reported_m, spread_m, 0.001);
  EXPECT_TRUE(md.out.ends_with(std::string(" m of each other (stated 0.500 m): ") + (reported_m <= 0.5 ? "within" : "wider") + "\n")) << md.out;
  // CSV is the table alone.
  const auto csv = runHerbert({"report", dir.path().string(), "--csv"});
  EXPECT_EQ(csv.out.find("base paths"), std::string::npos) << csv.out;
}

TEST(Report, ADirectoryWithoutABatchExitsTwo) {
  const ScratchDir dir;
  const auto run = runHerbert({"report", dir.path().string()});
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(run.err.starts_with((dir / "results.sqlite").string() + ": no such file")) << run.err;
  EXPECT_EQ(run.out, "");
}

TEST(Ablate, RunsTheColonyIntactAndWithoutEachBoard) {
  const ScratchDir dir;
  const auto run = runHerbert({"ablate", "tests/data/batch/still-colony.yaml", "--trials", "1", "--jobs", "2", "--out", dir.path().string()});
  ASSERT_EQ(run.status, 0) << run.err;
  // still-colony.yaml has no success criterion: every trial that runs its 0.2 s succeeds, so
  // every variant keeps all of the intact colony's competence (relative 1.000).
  EXPECT_NE(run.out.find("| (none: intact) | 1 | 1 | 1.000 | [0.207, 1.000] | 1.000 |\n"), std::string::npos) << run.out;
  for (const char* board : {"grip", "strategic"}) {
    EXPECT_NE(run.out.find(std::string("| ") + board + " | 1 | 1 | 1.000 | [0.207, 1.000] | 1.000 |\n"), std::string::npos) << board << "\n" << run.out;
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("off-") + board) / "results.sqlite")) << board;
  }
  // A table row per board of Herbert's 13, and the intact one.
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 2 + 2 + 14) << run.out;
}

TEST(Ablate, AScriptedScenarioExitsTwo) {
  const auto run = runHerbert({"ablate", kCoinScenario});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("driven by its script"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace herbert
