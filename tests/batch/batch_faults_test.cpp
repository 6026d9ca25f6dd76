// A batch goes on past trials that crash, throw or hang (made so by the worker's test-only hook
// HERBERT_TEST_TRIAL_FAULT, batch/trial_worker.hpp) or whose worker is killed, recording each
// with its reason; and a batch killed with SIGKILL keeps every finished trial, and --resume
// completes the same table.

#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <gtest/gtest.h>
#include <thread>

#include "tests/batch/batch_cli.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

using test_support::kCoinScenario;
using test_support::runHerbert;
using test_support::ScratchDir;
using test_support::tableRows;
using test_support::trialTable;

/// Sets an environment variable for the life of the object (each test is its own process).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) { setenv(name, value, 1); }
  ~ScopedEnv() { unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
};

std::string outcomeAndReason(const std::filesystem::path& db, int k) {
  return tableRows(db, "SELECT outcome || ': ' || reason FROM trials WHERE trial_index = " + std::to_string(k)).at(0);
}

TEST(BatchFaults, ACrashingOrThrowingTrialIsRecordedAndTheBatchGoesOn) {
  const ScratchDir dir;
  ASSERT_EQ(runHerbert({"batch", kCoinScenario, "--out", (dir / "clean").string()}).status, 0);
  for (const auto& [fault, reason] : std::vector<std::pair<std::string, std::string>>{
           {"2:abort", "crashed: worker killed by signal 6 (SIGABRT)"},
           {"2:throw", "crashed: trial threw: test fault thrown in trial 2"}}) {
    const ScopedEnv env("HERBERT_TEST_TRIAL_FAULT", fault.c_str());
    const auto out = dir / fault.substr(2);
    const auto run = runHerbert({"batch", kCoinScenario, "--jobs", "2", "--out", out.string()});
    ASSERT_EQ(run.status, 0) << run.err;
    const auto db = out / "results.sqlite";
    EXPECT_EQ(outcomeAndReason(db, 2), reason);
    // Every other trial is as in the clean batch: the crash cost only trial 2.
    auto faulty = trialTable(db), clean = trialTable(dir / "clean" / "results.sqlite");
    ASSERT_EQ(faulty.size(), 6u);
    faulty.erase(faulty.begin() + 2);
    clean.erase(clean.begin() + 2);
    EXPECT_EQ(faulty, clean) << fault;
  }
}

TEST(BatchFaults, AHungTrialIsKilledAtTheWallLimit) {
  const ScratchDir dir;
  const ScopedEnv env("HERBERT_TEST_TRIAL_FAULT", "1:hang");
  // 5 s: far beyond a coin trial (a world load and 120 steps), short enough for CI.
  const auto run = runHerbert({"batch", kCoinScenario, "--trials", "3", "--wall-limit-s", "5", "--out", dir.path().string()});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto db = dir / "results.sqlite";
  EXPECT_EQ(outcomeAndReason(db, 1), "wall_limit: passed the wall-clock limit of 5 s");
  EXPECT_EQ(trialTable(db).size(), 3u);
  EXPECT_NE(outcomeAndReason(db, 2).substr(0, 7), "wall_li");  // the next worker ran trial 2
  const double wall_s = std::stod(tableRows(db, "SELECT wall_time_s FROM wall_times WHERE trial_index = 1").at(0));
  EXPECT_GE(wall_s, 5.0);
}

/// Polls the live database (WAL lets a reader in) until it holds `rows` trials or 120 s pass.
std::size_t waitForRows(const std::filesystem::path& db, std::size_t rows) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::size_t found = 0;
  while (found < rows && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!std::filesystem::exists(db)) continue;
    try {
      found = trialTable(db).size();
    } catch (const std::runtime_error&) {
      found = 0;  // the tables are not created yet
    }
  }
  return found;
}

/// The children of `pid` (Linux: /proc/PID/task/PID/children).
std::vector<pid_t> childrenOf(pid_t pid) {
  std::ifstream list("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<pid_t> children;
  for (pid_t child; list >> child;) children.push_back(child);
  return children;
}

TEST(BatchFaults, AWorkerKilledMidTrialIsRecordedAndTheBatchGoesOn) {
  const ScratchDir dir;
  // Trial 3 hangs (wall limit far away), so once trials 0..2 are in, the one worker is in it.
  const ScopedEnv env("HERBERT_TEST_TRIAL_FAULT", "3:hang");
  const pid_t pid = test_support::startHerbert({"batch", kCoinScenario, "--out", dir.path().string(), "--wall-limit-s", "600"});
  const auto db = dir / "results.sqlite";
  ASSERT_EQ(waitForRows(db, 3), 3u);
  const auto workers = childrenOf(pid);
  ASSERT_EQ(workers.size(), 1u);
  kill(workers[0], SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(outcomeAndReason(db, 3), "crashed: worker killed by signal 9 (SIGKILL)");
  EXPECT_EQ(trialTable(db).size(), 6u);  // a fresh worker ran trials 4 and 5
}

TEST(BatchFaults, AKilledBatchKeepsItsFinishedTrialsAndResumeCompletesIt) {
  const ScratchDir dir;
  const std::vector<std::string> batch = {"batch", kCoinScenario, "--trials", "30"};
  auto args = batch;
  args.insert(args.end(), {"--out", (dir / "whole").string()});
  ASSERT_EQ(runHerbert(args).status, 0);
  const auto whole = trialTable(dir / "whole" / "results.sqlite");
  ASSERT_EQ(whole.size(), 30u);

  args = batch;
  args.insert(args.end(), {"--out", (dir / "killed").string()});
  const pid_t pid = test_support::startHerbert(args);
  const auto db = dir / "killed" / "results.sqlite";
  waitForRows(db, 3);  // then kill it, workers and all (they die with it)
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch ended before it could be killed";
  const auto kept = trialTable(db);
  ASSERT_GE(kept.size(), 3u);
  ASSERT_LT(kept.size(), 30u);
  // Every row kept is a finished trial, exactly as in the whole batch.
  for (const auto& row : kept) EXPECT_NE(std::find(whole.begin(), whole.end(), row), whole.end()) << row;

  auto resume = args;
  resume.push_back("--resume");
  const auto run = runHerbert(resume);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(trialTable(db), whole);
}

}  // namespace
}  // namespace herbert
