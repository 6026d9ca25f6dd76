// A trial with each kind of fault, run by the built `herbert run` as a user runs it: it exits 0
// and writes result.json with one of the normal outcomes (tests/data/faults/, one file a kind).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "tests/cli/run_herbert.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

namespace fs = std::filesystem;
using test_support::runHerbert;
using test_support::ScratchDir;

struct FaultRun {
  const char* file;         ///< under tests/data/faults
  const char* must_end_as;  ///< the outcome it must have, or "" for any normal one
};

const FaultRun kRuns[] = {
    {"ir-faults.yaml", ""},
    {"hand-faults.yaml", ""},
    {"compass-offset.yaml", ""},
    {"wire-drop.yaml", ""},
    {"wire-corrupt.yaml", ""},
    {"board-death.yaml", ""},
    {"can-knock.yaml", "failure"},  // can_fallen holds once the can lies on its side
};

void PrintTo(const FaultRun& r, std::ostream* out) { *out << r.file; }

class TrialWithFault : public ::testing::TestWithParam<FaultRun> {};

TEST_P(TrialWithFault, EndsCleanlyWithARecordedOutcome) {
  const FaultRun& r = GetParam();
  ScratchDir dir;
  const auto run = runHerbert({"run", std::string("tests/data/faults/") + r.file, "--out", (dir / "out").string()});
  ASSERT_EQ(run.status, 0) << run.err;
  const fs::path result_file = dir / "out" / "result.json";
  ASSERT_TRUE(fs::exists(result_file));
  std::ifstream in(result_file);
  const nlohmann::json result = nlohmann::json::parse(in);
  const std::string outcome = result.at("outcome");
  const std::set<std::string> normal{"success", "failure", "timeout", "physics_error"};
  EXPECT_TRUE(normal.count(outcome)) << outcome;
  if (*r.must_end_as) {
    EXPECT_EQ(outcome, r.must_end_as) << result.at("reason");
  }
  EXPECT_FALSE(result.at("reason").get<std::string>().empty());
  EXPECT_GT(result.at("sim_time_s").get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(dir / "out" / "trace.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "control.csv"));
}

INSTANTIATE_TEST_SUITE_P(Kinds, TrialWithFault, ::testing::ValuesIn(kRuns),
                         [](const ::testing::TestParamInfo<FaultRun>& param_info) {
                           std::string name = fs::path(param_info.param.file).stem().string();
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// The example scenario of scenarios/ uses several faults at once and is valid.
TEST(FaultExample, Checks) {
  const auto run = runHerbert({"check", "scenarios/faults-example.yaml"});
  EXPECT_EQ(run.status, 0) << run.err;
}

}  // namespace
}  // namespace herbert
