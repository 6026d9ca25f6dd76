// Issue 9's determinism matrix, on the whole loop (the colony, every sensor, the striper, a
// driving base: tests/data/determinism/office-20s.yaml): a trial's trace is bit-identical
//   - run twice, in two processes;
//   - inside a batch of one worker, of two workers, and of Open MPI ranks;
//   - replayed alone (`herbert run --seed S+k`) from the seed its batch stored;
//   - with a video being filmed and without;
//   - as the trace.csv a batch keeps (--keep-traces) and the one `herbert run` writes.
// The trace digest is XXH3-64 of every recorded frame, bit for bit (sim/trial.hpp), so equal
// digests mean equal traces up to a 2^-64 chance of a collision.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/batch/batch_cli.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

namespace fs = std::filesystem;
using test_support::readFile;
using test_support::runHerbert;
using test_support::runProgram;
using test_support::ScratchDir;
using test_support::tableRows;
using test_support::trialTable;

constexpr const char* kScenario = "tests/data/determinism/office-20s.yaml";
constexpr std::uint64_t kSeed = 40;  ///< office-20s.yaml's seed
constexpr int kTrials = 3;

std::string runDigest(const fs::path& dir) {
  return nlohmann::json::parse(readFile(dir / "result.json"))["trace_digest"].get<std::string>();
}

/// Runs trial `seed` alone into `dir`, with any further arguments; returns its digest.
std::string runAlone(const fs::path& dir, std::uint64_t seed, std::vector<std::string> more = {}) {
  std::vector<std::string> args = {"run", kScenario, "--seed", std::to_string(seed), "--out", dir.string()};
  args.insert(args.end(), more.begin(), more.end());
  const auto run = runHerbert(args);
  EXPECT_EQ(run.status, 0) << run.err;
  return runDigest(dir);
}

TEST(Determinism, BatchesOfOneAndTwoWorkersAndMpiAndReplaysAloneAgree) {
  const ScratchDir dir;
  const auto one = runHerbert({"batch", kScenario, "--trials", std::to_string(kTrials), "--jobs", "1", "--keep-traces",
                               "--out", (dir / "j1").string()});
  ASSERT_EQ(one.status, 0) << one.err;
  const auto two = runHerbert({"batch", kScenario, "--trials", std::to_string(kTrials), "--jobs", "2", "--out",
                               (dir / "j2").string()});
  ASSERT_EQ(two.status, 0) << two.err;
  const auto table = trialTable(dir / "j1" / "results.sqlite");
  ASSERT_EQ(table.size(), static_cast<std::size_t>(kTrials));
  EXPECT_EQ(table, trialTable(dir / "j2" / "results.sqlite"));

  // Replayed alone from its stored seed, each trial gives the digest its batch stored, and the
  // batch's kept trace.csv is the file `herbert run` writes, byte for byte.
  const auto stored = tableRows(dir / "j1" / "results.sqlite", "SELECT seed, trace_digest FROM trials ORDER BY trial_index");
  for (int k = 0; k < kTrials; ++k) {
    const std::uint64_t seed = kSeed + static_cast<std::uint64_t>(k);
    const fs::path alone = dir / ("alone" + std::to_string(k));
    EXPECT_EQ(std::to_string(seed) + "|" + runAlone(alone, seed), stored[k]) << "trial " << k;
    EXPECT_EQ(readFile(alone / "trace.csv"), readFile(dir / "j1" / "trials" / std::to_string(k) / "trace.csv")) << "trial " << k;
  }
  // The seeds differ, so the traces do: a digest that ignored the state would pass the above.
  EXPECT_NE(stored[0].substr(stored[0].find('|')), stored[1].substr(stored[1].find('|')));

  if (runProgram({"sh", "-c", "command -v mpirun"}).status != 0) GTEST_SKIP() << "mpirun is not installed (openmpi-bin)";
  // As tests/batch/shard_mpi_test.cpp runs it: root, localhost, more ranks than cores.
  const auto mpi = runProgram({"mpirun", "--allow-run-as-root", "--oversubscribe", "--host", "localhost:3", "-np", "3",
                               "--mca", "btl", "self,vader", "--mca", "btl_vader_single_copy_mechanism", "none", HERBERT_CLI,
                               "batch", kScenario, "--trials", std::to_string(kTrials), "--out", (dir / "mpi").string()});
  ASSERT_EQ(mpi.status, 0) << mpi.out << mpi.err;
  EXPECT_EQ(trialTable(dir / "mpi" / "results.sqlite"), table);
}

TEST(Determinism, TwoProcessesAndFilmingGiveTheSameTrace) {
  const ScratchDir dir;
  const std::string plain = runAlone(dir / "a", kSeed);
  EXPECT_EQ(runAlone(dir / "b", kSeed), plain);
  // Filmed from the striper's camera, which renders in the same process as the striper itself.
  EXPECT_EQ(runAlone(dir / "filmed", kSeed, {"--video", (dir / "f.mp4").string(), "--camera", "striper"}), plain);
  EXPECT_EQ(readFile(dir / "a" / "trace.csv"), readFile(dir / "filmed" / "trace.csv"));
  EXPECT_EQ(readFile(dir / "a" / "control.csv"), readFile(dir / "filmed" / "control.csv"));
}

}  // namespace
}  // namespace herbert
