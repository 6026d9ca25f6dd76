// `herbert sense` and `herbert sensor-pictures`, run as a separate process from the repository
// root: the JSON keys the issue names, bad input exiting 2, the three pictures written.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli/run_herbert.hpp"

namespace herbert {
namespace {

using test_support::runHerbert;

TEST(Sense, PrintsEveryReadingAsJson) {
  const auto run = runHerbert({"sense", "scenarios/office.yaml", "--at", "1.5"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key : {"ir_bottom", "ir_top", "hand", "arm", "base", "compass", "striper"})
    EXPECT_TRUE(json.contains(key)) << key;
  EXPECT_EQ(json["striper"]["disparity"].size(), 32u);  // 4.1: 32 deflections of 256 scan lines
  EXPECT_EQ(json["striper"]["disparity"][0].size(), 256u);
  EXPECT_EQ(json["ir_bottom"]["sensors"].size(), 16u);
  EXPECT_EQ(json["ir_top"]["sensors"].size(), 14u);
  EXPECT_DOUBLE_EQ(json["compass"]["time_s"].get<double>(), 1.5);
  // The first sweep ends at 31/32 of 1.1 s: before it the striper has nothing to say.
  const auto early = runHerbert({"sense", "scenarios/office.yaml", "--at", "0.5"});
  ASSERT_EQ(early.status, 0) << early.err;
  EXPECT_TRUE(nlohmann::json::parse(early.out)["striper"].is_null());
}

TEST(Sense, BadInputExitsTwoNamingFileAndLine) {
  const std::string bad = "tests/data/broken/scenario_unknown_sensor.yaml";
  const auto run = runHerbert({"sense", bad});
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(run.err.starts_with(bad + ":9: ")) << run.err;
  EXPECT_EQ(runHerbert({"sense", "scenarios/office.yaml", "--at", "1000"}).status, 2);  // beyond its 120 s
  EXPECT_EQ(runHerbert({"sense", "scenarios/office.yaml", "--at", "-1"}).status, 2);
}

TEST(SensorPictures, WritesTheThreeFigures) {
  const std::filesystem::path out = std::filesystem::path(HERBERT_BINARY_DIR) / "sensor-pictures-test";
  std::filesystem::remove_all(out);
  const auto run = runHerbert({"sensor-pictures", "--out", out.string()});
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* file : {"ring_perimeter.png", "crossed_ir.png", "compass_north.png"})
    EXPECT_GT(std::filesystem::file_size(out / file), 1000u) << file;
}

}  // namespace
}  // namespace herbert
