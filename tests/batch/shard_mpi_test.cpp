// Beyond one machine: two shards merged give the unsharded batch's table, merge refuses mixed
// batches and repeated trials, and `mpirun -np 3` (rank 0 and two trial ranks, on localhost)
// writes the same table as a local batch.

#include <gtest/gtest.h>

#include "tests/batch/batch_cli.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

using test_support::kCoinScenario;
using test_support::runHerbert;
using test_support::runProgram;
using test_support::ScratchDir;
using test_support::tableRows;
using test_support::trialTable;

TEST(Shard, TwoShardsMergedEqualTheWholeBatch) {
  const ScratchDir dir;
  ASSERT_EQ(runHerbert({"batch", kCoinScenario, "--out", (dir / "whole").string()}).status, 0);
  for (const char* shard : {"0/2", "1/2"}) {
    const auto out = dir / (std::string("shard") + shard[0]);
    const auto run = runHerbert({"batch", kCoinScenario, "--shard", shard, "--out", out.string()});
    ASSERT_EQ(run.status, 0) << run.err;
  }
  // Shard i holds the trials k with k mod 2 == i: 0, 2, 4 and 1, 3, 5.
  EXPECT_EQ(tableRows(dir / "shard0" / "results.sqlite", "SELECT group_concat(trial_index) FROM trials"), std::vector<std::string>{"0,2,4"});
  EXPECT_EQ(tableRows(dir / "shard1" / "results.sqlite", "SELECT group_concat(trial_index) FROM trials"), std::vector<std::string>{"1,3,5"});

  const std::string merged = (dir / "merged.sqlite").string();
  const auto merge = runHerbert({"merge", merged, (dir / "shard0" / "results.sqlite").string(), (dir / "shard1" / "results.sqlite").string()});
  ASSERT_EQ(merge.status, 0) << merge.err;
  EXPECT_EQ(merge.out, merged + ": 6 trials from 2 databases\n");
  EXPECT_EQ(trialTable(merged), trialTable(dir / "whole" / "results.sqlite"));
  EXPECT_EQ(tableRows(merged, "SELECT count(*) FROM wall_times"), std::vector<std::string>{"6"});
}

TEST(Merge, RefusesRepeatedTrialsAndOtherBatches) {
  const ScratchDir dir;
  ASSERT_EQ(runHerbert({"batch", kCoinScenario, "--trials", "1", "--out", (dir / "a").string()}).status, 0);
  ASSERT_EQ(runHerbert({"batch", "tests/data/batch/coin-baseline.yaml", "--trials", "1", "--out", (dir / "b").string()}).status, 0);
  const std::string a = (dir / "a" / "results.sqlite").string(), b = (dir / "b" / "results.sqlite").string();

  const auto twice = runHerbert({"merge", (dir / "twice.sqlite").string(), a, a});
  EXPECT_EQ(twice.status, 2);
  EXPECT_EQ(twice.err, a + ": trial 0 is also in " + a + "\n");
  const auto mixed = runHerbert({"merge", (dir / "mixed.sqlite").string(), a, b});
  EXPECT_EQ(mixed.status, 2);
  EXPECT_TRUE(mixed.err.starts_with(b + ": holds scenario 'coin-baseline', not 'coin'")) << mixed.err;
  const auto not_db = runHerbert({"merge", (dir / "x.sqlite").string(), kCoinScenario});
  EXPECT_EQ(not_db.status, 2) << not_db.err;
  for (const char* out : {"twice.sqlite", "mixed.sqlite", "x.sqlite"}) EXPECT_FALSE(std::filesystem::exists(dir / out)) << out;
}

TEST(Mpi, ThreeRanksOnLocalhostGiveTheLocalTable) {
  if (runProgram({"sh", "-c", "command -v mpirun"}).status != 0) GTEST_SKIP() << "mpirun is not installed (openmpi-bin)";
  const ScratchDir dir;
  ASSERT_EQ(runHerbert({"batch", kCoinScenario, "--out", (dir / "local").string()}).status, 0);
  // CI runs as root; localhost only, more ranks than cores, shared memory between the ranks.
  const auto run = runProgram({"mpirun", "--allow-run-as-root", "--oversubscribe", "--host", "localhost:3", "-np", "3",
                               "--mca", "btl", "self,vader", "--mca", "btl_vader_single_copy_mechanism", "none",
                               HERBERT_CLI, "batch", kCoinScenario, "--out", (dir / "mpi").string()});
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  EXPECT_EQ(trialTable(dir / "mpi" / "results.sqlite"), trialTable(dir / "local" / "results.sqlite"));
  // Only rank 0 prints the summary.
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
  EXPECT_TRUE(run.out.starts_with("coin: ")) << run.out;
}

}  // namespace
}  // namespace herbert
