// The soak's short form, through the built binary: the collection task's set-up, 8 s a trial
// (tests/data/soak/short-collect.yaml), run back to back in one process. Every trial is
// written down, none ends in a physics error or records a non-finite value, and resident
// memory stays flat. The 24-hour soak is `herbert soak scenarios/experiments/collect.yaml
// --sim-hours 24` (README); it is not a test, for it takes hours.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/run_herbert.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

using test_support::readFile;
using test_support::runHerbert;
using test_support::ScratchDir;

constexpr const char* kScenario = "tests/data/soak/short-collect.yaml";
constexpr double kTrialS = 8.0;  ///< short-collect.yaml's duration; no trial succeeds that soon
/// 0.01 simulated hours (36 s) takes ceil(36 / 8) = 5 trials.
constexpr const char* kSimHours = "0.01";
constexpr std::size_t kTrials = 5;
/// Frames a trial records: 20 a simulated second from t = 0 to 8 s inclusive.
constexpr std::int64_t kFramesPerTrial = 161;
/// Growth allowed over the 4 trials after the first. Chosen: a second OSMesa context and its
/// 320 x 240 buffers, or one more office world, left behind per trial would exceed it; the
/// allocator's own slack (measured: 0.0 MiB over 9 trials) does not come near.
constexpr const char* kMaxGrowthMiB = "4";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(Soak, ShortCollectionSoakIsCleanAndFlat) {
  const ScratchDir dir;
  const auto run = runHerbert({"soak", kScenario, "--sim-hours", kSimHours, "--max-growth-mib", kMaxGrowthMiB, "--out", dir.path().string()});
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  const auto verdict = nlohmann::json::parse(readFile(dir / "soak.json"));
  EXPECT_EQ(verdict["trials"].get<std::size_t>(), kTrials);
  EXPECT_NEAR(verdict["sim_hours"].get<double>(), kTrials * kTrialS / 3600.0, 1e-9);
  EXPECT_EQ(verdict["physics_errors"].get<int>(), 0);
  EXPECT_EQ(verdict["nonfinite_values"].get<int>(), 0);
  EXPECT_LE(verdict["growth_mib"].get<double>(), 4.0);
  EXPECT_TRUE(verdict["passed"].get<bool>());
  EXPECT_EQ(verdict["outcomes"]["timeout"].get<std::size_t>(), kTrials);

  const auto rows = lines(readFile(dir / "soak.csv"));
  ASSERT_EQ(rows.size(), kTrials + 1);
  EXPECT_EQ(rows[0], "trial,seed,outcome,sim_time_s,frames,nonfinite_values,resident_mib,reason");
  for (std::size_t k = 0; k < kTrials; ++k) {
    // Trial k runs the scenario's seed 7000 + k, to its end, with every frame checked.
    const std::string prefix = std::to_string(k) + "," + std::to_string(7000 + k) + ",timeout,8," + std::to_string(kFramesPerTrial) + ",0,";
    EXPECT_TRUE(rows[k + 1].starts_with(prefix)) << rows[k + 1];
  }
}

TEST(Soak, BadInputExitsTwoAndWritesNothing) {
  const ScratchDir dir;
  const auto missing = runHerbert({"soak", "tests/data/soak/no-such.yaml", "--out", (dir / "a").string()});
  EXPECT_EQ(missing.status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "a"));
  const auto hours = runHerbert({"soak", kScenario, "--sim-hours", "0", "--out", (dir / "b").string()});
  EXPECT_EQ(hours.status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "b"));
}

}  // namespace
}  // namespace herbert
