// `herbert bench`: what it reports and how it refuses bad input. Never how fast anything is
// (design.md: speed is measured, not asserted).

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli/run_herbert.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

namespace fs = std::filesystem;
using test_support::runHerbert;
using test_support::readFile;
using test_support::ScratchDir;

constexpr const char* kGrip = "tests/data/colony/grip.yaml";

TEST(Bench, ReportsEveryStageAsJson) {
  const auto run = runHerbert({"bench", kGrip, "--seconds", "0.5", "--json", "-"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);  // stdout holds only the JSON; the table is on stderr
  EXPECT_NE(run.err.find("full loop / physics alone"), std::string::npos) << run.err;
  EXPECT_EQ(json["scenario"], "colony-grip");
  const double step_s = 1.0 / json["physics_rate_hz"].get<double>();
  const auto& stages = json["stages"];
  ASSERT_EQ(stages.size(), 4u) << stages;
  for (const char* name : {"physics", "sensors", "controller", "full"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(stages.contains(name)) << stages;
    const auto& s = stages[name];
    EXPECT_GT(s["real_time_factor"].get<double>(), 0.0);
    EXPECT_GT(s["wall_ms_per_simulated_s"].get<double>(), 0.0);
    EXPECT_NEAR(s["simulated_s"].get<double>(), 0.5, step_s);
    EXPECT_EQ(s["wall_s_of_each_run"].size(), 3u);  // --repeats defaults to 3
  }
  // Every stage replays the full trial's commands: each base ends where the full loop's did.
  EXPECT_TRUE(json["same_path"].get<bool>());
  for (const char* name : {"physics", "sensors", "controller"})
    EXPECT_EQ(stages[name]["base_moved_m"].get<double>(), stages["full"]["base_moved_m"].get<double>()) << name;
  // The same path is the same physics, bit for bit: every stage's solver does the same work.
  const int cap = json["solver_iterations"].get<int>();
  EXPECT_EQ(cap, 50);  // PhysicsWorldDef's default
  const double sweeps = stages["full"]["solver_sweeps_per_step"].get<double>();
  EXPECT_GE(sweeps, 1.0);
  EXPECT_LE(sweeps, cap);
  const double capped = stages["full"]["solver_capped_share"].get<double>();
  EXPECT_GE(capped, 0.0);
  EXPECT_LE(capped, 1.0);
  for (const char* name : {"physics", "sensors", "controller"}) {
    EXPECT_EQ(stages[name]["solver_sweeps_per_step"].get<double>(), sweeps) << name;
    EXPECT_EQ(stages[name]["solver_capped_share"].get<double>(), capped) << name;
  }
  EXPECT_NE(run.err.find("sweeps a step of at most 50"), std::string::npos) << run.err;
  for (const char* added : {"sensors", "controller", "striper"})
    EXPECT_TRUE(json["increments_wall_ms_per_simulated_s"].contains(added)) << added;
  EXPECT_GT(json["peak_memory_mib"].get<double>(), 0.0);
  EXPECT_GT(json["startup_s"].get<double>(), 0.0);
  EXPECT_GT(json["startup_later_s"].get<double>(), 0.0);
  // A ratio of two wall times: positive, and bounded by nothing else a loaded machine keeps.
  EXPECT_GT(json["full_to_physics_ratio"].get<double>(), 0.0);
}

TEST(Bench, WritesJsonToAFile) {
  ScratchDir dir;
  const fs::path file = dir / "bench.json";
  const auto run = runHerbert({"bench", kGrip, "--seconds", "0.1", "--repeats", "1", "--json", file.string()});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("physics alone"), std::string::npos) << run.out;
  const auto json = nlohmann::json::parse(readFile(file));
  EXPECT_EQ(json["stages"].size(), 4u);
}

TEST(Bench, BadOptionsExitTwo) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"bench", kGrip, "--seconds", "0"},
           {"bench", kGrip, "--seconds", "-1"},
           {"bench", kGrip, "--seconds", "soon"},
           {"bench", kGrip, "--seed", "-1"},
           {"bench", kGrip, "--bogus"},
           {"bench", kGrip, "--repeats", "0"},
           {"bench", kGrip, "--json"},
           {"bench", kGrip, "--seconds", "0.1", "--json", "/no/such/directory/bench.json"},
       }) {
    const auto run = runHerbert(args);
    EXPECT_EQ(run.status, 2) << args.back() << ": " << run.err;
    EXPECT_FALSE(run.err.empty()) << args.back();
    EXPECT_EQ(run.out, "") << args.back();
  }
}

TEST(Bench, BadScenarioExitsTwoWithItsLine) {
  const std::string bad = "tests/data/broken/scenario_bad_enum.yaml";
  const auto run = runHerbert({"bench", bad, "--seconds", "0.1"});
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(run.err.starts_with(bad + ":10: ")) << run.err;
  EXPECT_EQ(run.out, "");
  const auto missing = runHerbert({"bench", "scenarios/no_such_scenario.yaml"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_TRUE(missing.err.starts_with("scenarios/no_such_scenario.yaml: ")) << missing.err;
}

// Two 2 s trials (tests/data/bench/lab-south-wall.yaml) at --jobs 1 and at --jobs 2.
TEST(BenchThroughput, ReportsTrialsPerMinuteAtOneAndTwoJobs) {
  const auto run = runHerbert({"bench", "tests/data/bench/lab-south-wall.yaml", "--throughput", "--trials", "2", "--json", "-"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_NE(run.err.find("jobs 2 / jobs 1"), std::string::npos) << run.err;
  EXPECT_EQ(json["scenario"], "bench-lab");
  EXPECT_EQ(json["trials"].get<int>(), 2);
  EXPECT_EQ(json["repeats"].get<int>(), 1);
  for (const char* jobs : {"1", "2"}) {
    SCOPED_TRACE(jobs);
    const auto& j = json["jobs"][jobs];
    const double wall_s = j["wall_s"].get<double>();
    ASSERT_GT(wall_s, 0.0);
    EXPECT_NEAR(j["trials_per_minute"].get<double>(), 60.0 * 2 / wall_s, 1e-9 * 60.0 * 2 / wall_s);
    EXPECT_EQ(j["wall_s_of_each_run"].size(), 1u);
    // The share of jobs x wall time the workers spent in trials: the trials run inside the batch.
    EXPECT_GT(j["workers_busy"].get<double>(), 0.0);
    EXPECT_LE(j["workers_busy"].get<double>(), 1.0);
    // The batch's own summary line: two trials of bench-lab.
    EXPECT_NE(j["batch_summary"].get<std::string>().find("bench-lab"), std::string::npos) << j["batch_summary"];
  }
  const double ratio = json["jobs_2_over_jobs_1"].get<double>();
  EXPECT_NEAR(ratio, json["jobs"]["2"]["trials_per_minute"].get<double>() / json["jobs"]["1"]["trials_per_minute"].get<double>(),
              1e-9 * ratio);
}

TEST(BenchThroughput, OptionsOfTheOtherModeExitTwo) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"bench", kGrip, "--trials", "2"},
           {"bench", kGrip, "--throughput", "--seconds", "1"},
           {"bench", kGrip, "--throughput", "--seed", "3"},
           {"bench", kGrip, "--throughput", "--trials", "0"},
       }) {
    const auto run = runHerbert(args);
    EXPECT_EQ(run.status, 2) << args.back() << ": " << run.err;
    EXPECT_EQ(run.out, "") << args.back();
  }
}

}  // namespace
}  // namespace herbert
