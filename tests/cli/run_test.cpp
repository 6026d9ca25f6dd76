// `herbert run`: same seed, same bits, across processes; a drawn start depends on the seed;
// bad input writes nothing.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/run_herbert.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

namespace fs = std::filesystem;
using test_support::readFile;
using test_support::runHerbert;
using test_support::ScratchDir;

nlohmann::json readJson(const fs::path& path) { return nlohmann::json::parse(readFile(path)); }

/// base_x_m, base_y_m, base_yaw_rad of the first frame, as written.
std::vector<std::string> firstPose(const fs::path& trace) {
  std::istringstream in(readFile(trace));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_TRUE(header.starts_with("time_s,base_x_m,base_y_m,base_yaw_rad,")) << header;
  std::istringstream fields(row);
  std::vector<std::string> pose;
  std::string field;
  for (int i = 0; i < 4 && std::getline(fields, field, ','); ++i)
    if (i > 0) pose.push_back(field);
  EXPECT_EQ(pose.size(), 3u) << row;
  return pose;
}

TEST(Run, SmokeIsBitIdenticalAcrossProcesses) {
  ScratchDir dir;
  std::vector<nlohmann::json> results;
  for (const char* out : {"a", "b"}) {
    const auto run = runHerbert({"run", "scenarios/smoke.yaml", "--seed", "7", "--out", (dir / out).string()});
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;  // a one-line summary
    results.push_back(readJson(dir / out / "result.json"));
  }
  for (const auto& r : results) {
    for (const char* key :
         {"scenario", "seed", "outcome", "reason", "sim_time_s", "wall_time_s", "steps", "trace_digest"})
      EXPECT_TRUE(r.contains(key)) << key;
    EXPECT_EQ(r["scenario"], "smoke");
    EXPECT_EQ(r["seed"], 7);
    EXPECT_EQ(r["trace_digest"].get<std::string>().size(), 16u);
  }
  EXPECT_EQ(results[0]["trace_digest"], results[1]["trace_digest"]);
  EXPECT_EQ(results[0]["steps"], results[1]["steps"]);
  EXPECT_EQ(results[0]["outcome"], results[1]["outcome"]);
  const std::string trace_a = readFile(dir / "a" / "trace.csv");
  EXPECT_FALSE(trace_a.empty());
  EXPECT_TRUE(trace_a == readFile(dir / "b" / "trace.csv")) << "trace.csv differs between two runs";
  EXPECT_FALSE(fs::exists(dir / "a" / "trace.csv.partial"));
}

TEST(Run, TheColonysWhoIsInChargeTraceIsWrittenAndRepeatsAcrossProcesses) {
  // The Grip closed loop (tests/data/colony/grip.yaml): board clocks are drawn from the seed, so
  // the same seed gives the same control.csv byte for byte, and the scripted smoke trial writes
  // the header alone.
  ScratchDir dir;
  for (const char* out : {"a", "b"}) {
    const auto run = runHerbert({"run", "tests/data/colony/grip.yaml", "--out", (dir / out).string()});
    ASSERT_EQ(run.status, 0) << run.err;
  }
  const std::string control = readFile(dir / "a" / "control.csv");
  EXPECT_EQ(control.substr(0, control.find('\n')), "time_s,fingers_open,fingers_close,arm,translate,rotate,active");
  EXPECT_NE(control.find(",GRAB,GRAB,"), std::string::npos) << control;  // GRAB drives both finger wires
  EXPECT_TRUE(control == readFile(dir / "b" / "control.csv")) << "control.csv differs between two runs";
  EXPECT_EQ(readJson(dir / "a" / "result.json")["trace_digest"], readJson(dir / "b" / "result.json")["trace_digest"]);
  const auto smoke = runHerbert({"run", "scenarios/smoke.yaml", "--out", (dir / "smoke").string()});
  ASSERT_EQ(smoke.status, 0) << smoke.err;
  EXPECT_EQ(readFile(dir / "smoke" / "control.csv"), "time_s,active\n");
}

TEST(Run, DrawnStartDependsOnTheSeedOnly) {
  ScratchDir dir;
  const auto startFor = [&](const std::string& seed, const std::string& out) {
    const auto run = runHerbert({"run", "scenarios/random-start.yaml", "--seed", seed, "--out", (dir / out).string()});
    EXPECT_EQ(run.status, 0) << run.err;
    return firstPose(dir / out / "trace.csv");
  };
  const auto one = startFor("1", "one"), two = startFor("2", "two"), one_again = startFor("1", "one_again");
  EXPECT_NE(one, two);
  EXPECT_EQ(one, one_again);
}

TEST(Run, DefaultsToTheScenarioSeed) {
  ScratchDir dir;
  const auto run = runHerbert({"run", "scenarios/random-start.yaml", "--out", (dir / "out").string()});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(readJson(dir / "out" / "result.json")["seed"], 1);  // random-start.yaml gives none: 1
}

TEST(Run, BadScenarioWritesNothing) {
  ScratchDir dir;
  const fs::path out = dir / "out";
  const std::string bad = "tests/data/broken/scenario_bad_enum.yaml";
  const auto run = runHerbert({"run", bad, "--out", out.string()});
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(run.err.starts_with(bad + ":10: ")) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_FALSE(fs::exists(out));
}

TEST(Run, BadRobotOfAGoodScenarioWritesNothing) {
  ScratchDir dir;
  const std::string robot = fs::absolute("tests/data/broken/urdf_negative_mass.urdf").string();
  const std::string world = fs::absolute("worlds/lab.yaml").string();
  const std::string scenario = dir.write("bad_robot.yaml", "name: bad-robot\nworld: " + world + "\nrobot: " + robot +
                                                               "\nstart: {at_m: [0, 0], heading_deg: 0}\nduration_s: 1\n");
  const fs::path out = dir / "out";
  const auto run = runHerbert({"run", scenario, "--out", out.string()});
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(run.err.starts_with(robot + ":7: ")) << run.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Run, MissingScenarioExitsTwo) {
  const auto run = runHerbert({"run", "scenarios/no_such_scenario.yaml"});
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(run.err.starts_with("scenarios/no_such_scenario.yaml: ")) << run.err;
}

}  // namespace
}  // namespace herbert
