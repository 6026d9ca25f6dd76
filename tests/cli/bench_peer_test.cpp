// `herbert bench-peer`: what it reports and how it refuses bad input. Never how fast either
// engine is (design.md: speed is measured, not asserted).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/cli/run_herbert.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

using test_support::readFile;
using test_support::runHerbert;
using test_support::ScratchDir;

constexpr const char* kLab = "tests/data/bench/lab-south-wall.yaml";
constexpr int kRingIrs = 16 + 14;  // report 5.1

TEST(BenchPeer, ReportsBothEnginesAndTheirRatioAsJson) {
  const auto run = runHerbert({"bench-peer", kLab, "--seconds", "0.25", "--repeats", "2", "--json", "-"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);  // stdout holds only the JSON; the table is on stderr
  EXPECT_NE(run.err.find("Bullet / MuJoCo speed, with the rays"), std::string::npos) << run.err;
  EXPECT_EQ(json["scenario"], "bench-lab");
  const double rate_hz = json["physics_rate_hz"].get<double>();
  for (const char* engine : {"bullet", "mujoco"}) {
    SCOPED_TRACE(engine);
    const auto& e = json[engine];
    EXPECT_EQ(e["steps"].get<int>(), static_cast<int>(std::lround(0.25 * rate_hz)));
    EXPECT_NEAR(e["simulated_s"].get<double>(), 0.25, 1e-9);
    EXPECT_GT(e["us_per_step"].get<double>(), 0.0);
    EXPECT_GT(e["cpu_us_per_step"].get<double>(), 0.0);
    EXPECT_GT(e["real_time_factor"].get<double>(), 0.0);
    EXPECT_EQ(e["rays_per_step"].get<int>(), kRingIrs);
    EXPECT_EQ(e["wall_s_of_each_run"].size(), 2u);
    EXPECT_LT(e["base_moved_m"].get<double>(), 0.001);  // both hold the base where it started
    const auto& alone = e["physics_alone"];
    EXPECT_EQ(alone["rays_per_step"].get<int>(), 0);
    EXPECT_EQ(alone["steps"], e["steps"]);
    EXPECT_GT(alone["us_per_step"].get<double>(), 0.0);
    EXPECT_EQ(alone["wall_s_of_each_run"].size(), 2u);
  }
  EXPECT_EQ(json["mujoco"]["model"]["rangefinders"].get<int>(), kRingIrs);
  EXPECT_EQ(json["mujoco"]["warnings"], "");
  // us/step of MuJoCo over Bullet's: whatever it is, it is their quotient.
  const double ratio = json["bullet_over_mujoco_speed"].get<double>();
  EXPECT_NEAR(ratio, json["mujoco"]["us_per_step"].get<double>() / json["bullet"]["us_per_step"].get<double>(),
              1e-9 * ratio);
  // At the start both engines see the south wall 0.2214 m off ir_top_10, to within a millimetre.
  const auto& rays = json["start_rays"];
  EXPECT_EQ(rays["rays"].get<int>(), kRingIrs);
  EXPECT_GE(rays["both_hit"].get<int>(), 1);
  // Only MuJoCo sees the parked hand in front of the top ring's two front sensors (report 5.1;
  // the simulator's rays pass through the robot, tests/cli/mujoco_scene_test.cpp).
  EXPECT_EQ(rays["one_hit"].get<int>(), 2);
  EXPECT_LT(rays["max_difference_m"].get<double>(), 0.001);
}

TEST(BenchPeer, WritesJsonToAFile) {
  ScratchDir dir;
  const auto file = dir / "peer.json";
  const auto run = runHerbert({"bench-peer", kLab, "--seconds", "0.05", "--repeats", "1", "--json", file.string()});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("MuJoCo"), std::string::npos) << run.out;
  const auto json = nlohmann::json::parse(readFile(file));
  EXPECT_TRUE(json.contains("bullet_over_mujoco_speed"));
}

TEST(BenchPeer, BadInputExitsTwo) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"bench-peer", kLab, "--seconds", "0"},
           {"bench-peer", kLab, "--repeats", "0"},
           {"bench-peer", kLab, "--seed", "-1"},
           {"bench-peer", kLab, "--bogus"},
           {"bench-peer", kLab, "--seconds", "0.05", "--json", "/no/such/directory/peer.json"},
           {"bench-peer", "tests/data/broken/scenario_bad_enum.yaml"},
           {"bench-peer", "scenarios/no_such_scenario.yaml"},
       }) {
    const auto run = runHerbert(args);
    EXPECT_EQ(run.status, 2) << args.back() << ": " << run.err;
    EXPECT_FALSE(run.err.empty()) << args.back();
    EXPECT_EQ(run.out, "") << args.back();
  }
}

}  // namespace
}  // namespace herbert
