// `herbert run --video` and `herbert plot`, run as a user would: a filmed trial has the same
// digest as an unfilmed one; an unwritable video path is refused before anything is written;
// the plots of a run are drawn, and show what the run's files hold.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/png_pixels.hpp"
#include "tests/cli/run_herbert.hpp"
#include "tests/cli/scratch_dir.hpp"

namespace herbert {
namespace {

namespace fs = std::filesystem;
using test_support::readFile;
using test_support::runHerbert;
using test_support::ScratchDir;

/// scenarios/smoke.yaml cut to 2 simulated seconds, its files named absolutely and its script
/// dropped, so Herbert's colony drives (and the light-striper renders beside the video).
std::string shortSmoke(const ScratchDir& dir) {
  std::istringstream in(readFile(HERBERT_SOURCE_DIR "/scenarios/smoke.yaml"));
  std::string text;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("script:")) break;
    if (line.starts_with("duration_s:")) {
      line = "duration_s: 2";
    } else if (line.starts_with("world:")) {
      line = "world: " HERBERT_SOURCE_DIR "/worlds/lab.yaml";
    } else if (line.starts_with("robot:")) {
      line = "robot: " HERBERT_SOURCE_DIR "/models/herbert.urdf";
    }
    text += line + "\n";
  }
  return dir.write("colony.yaml", text);
}

std::string digest(const fs::path& run_dir) {
  return nlohmann::json::parse(readFile(run_dir / "result.json"))["trace_digest"].get<std::string>();
}

TEST(Video, FilmingLeavesTheDigestAloneAndPlotsDrawTheRun) {
  ScratchDir dir;
  const std::string scenario = shortSmoke(dir);
  const auto plain = runHerbert({"run", scenario, "--out", (dir / "plain").string()});
  ASSERT_EQ(plain.status, 0) << plain.err;
  const std::string video = (dir / "run.mp4").string();
  const auto filmed =
      runHerbert({"run", scenario, "--out", (dir / "filmed").string(), "--video", video, "--camera", "chase"});
  ASSERT_EQ(filmed.status, 0) << filmed.err;
  EXPECT_EQ(digest(dir / "plain"), digest(dir / "filmed"));
  EXPECT_GT(fs::file_size(video), 1000u);

  const auto plot = runHerbert({"plot", scenario, (dir / "plain").string(), "--out", (dir / "plots").string()});
  ASSERT_EQ(plot.status, 0) << plot.err;
  for (const char* png : {"base_path.png", "fingertip_path.png", "control_timeline.png"})
    EXPECT_TRUE(fs::exists(dir / "plots" / png)) << png;
}

TEST(Video, AnUnwritablePathExits2BeforeAnythingIsWritten) {
  ScratchDir dir;
  std::ofstream(dir / "a_file") << "x";
  const std::string video = (dir / "a_file" / "run.mp4").string();  // under a file: never writable
  const auto run = runHerbert({"run", shortSmoke(dir), "--out", (dir / "out").string(), "--video", video});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find(video), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Video, AnUnknownCameraIsAUsageError) {
  ScratchDir dir;
  const auto run = runHerbert({"run", shortSmoke(dir), "--out", (dir / "out").string(), "--video",
                               (dir / "v.mp4").string(), "--camera", "sideways"});
  EXPECT_EQ(run.status, 2);
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_FALSE(fs::exists(dir / "v.mp4"));
}

/// Pixels of a PNG for which `keep(r, g, b)` holds.
bool near(int r, int g, int b, int er, int eg, int eb) {
  constexpr int kTolerance = 1;  // cairo's 8-bit rounding of the palette's levels
  return std::abs(r - er) <= kTolerance && std::abs(g - eg) <= kTolerance && std::abs(b - eb) <= kTolerance;
}

TEST(Plot, FiguresShowTheRunsFiles) {
  // A made-up run in the lab (scenarios/smoke.yaml's world): the base drives 2 m east along
  // y = -1 over 4 s while the fingertips go round a 0.3 m x 0.5 m square in the arm's plane;
  // TREK drives translate for 0-2 s and STUCK for 3-4 s, EXTEND the arm for 2-4 s.
  ScratchDir dir;
  std::string trace = "time_s,base_x_m,base_y_m,base_yaw_rad,hand_x_m,hand_y_m,hand_z_m,hand_pitch_rad\n";
  for (int i = 0; i <= 80; ++i) {
    const double t = i * 0.05, x = -1 + t / 2, side = std::fmod(t, 4.0) / 4 * 1.6;  // 1.6 m round the square
    const double out = side < 0.3 ? 0.5 + side : side < 0.8 ? 0.8 : side < 1.1 ? 0.8 - (side - 0.8) : 0.5;
    const double z = side < 0.3 ? 0.3 : side < 0.8 ? 0.3 + (side - 0.3) : side < 1.1 ? 0.8 : 0.8 - (side - 1.1);
    std::ostringstream row;
    row << t << ',' << x << ",-1,0," << x + out << ",-1," << z << ",0\n";
    trace += row.str();
  }
  dir.write("trace.csv", trace);
  dir.write("control.csv", "time_s,translate,arm,active\n0,TREK,,TREK\n2,,EXTEND,EXTEND\n3,STUCK,EXTEND,STUCK EXTEND\n");
  dir.write("result.json", R"({"scenario": "made_up", "seed": 1, "outcome": "timeout", "sim_time_s": 4.0})");
  const auto plot = runHerbert({"plot", "scenarios/smoke.yaml", dir.path().string()});
  ASSERT_EQ(plot.status, 0) << plot.err;

  const auto white = [](int r, int g, int b) { return r == 255 && g == 255 && b == 255; };
  const auto blue = [](int r, int g, int b) { return b > r + 100 && b > g + 100; };
  const auto not_white = [&](int r, int g, int b) { return !white(r, g, b); };
  // Floor plan, 900 px across the 5.6 m it shows (160 px/m): the walls alone, 4 x 5.1 m x
  // 0.1 m, are 52,000 px, so at least 40,000 drawn; the 2 m path is 320 px long, at least 300 blue.
  EXPECT_GT(test_support::countPixels(dir / "base_path.png", not_white), 40000);
  EXPECT_GT(test_support::countPixels(dir / "base_path.png", blue), 300);
  // Arm plane at 550 px/m: the body's side, 0.23 m x 1.22 m, is 84,000 px grey (at least
  // 60,000 drawn); the square's 1.6 m are 880 px long, at least 600 blue.
  EXPECT_GT(test_support::countPixels(dir / "fingertip_path.png", not_white), 60000);
  EXPECT_GT(test_support::countPixels(dir / "fingertip_path.png", blue), 600);
  // Timeline: 890 px for 4 s, bars 24 px high, a colour per module in order of first
  // appearance (plot_figures.cpp's palette): TREK and EXTEND 2 s each (10,680 px, less their
  // labels: at least 9,000), STUCK 1 s (5,340 px: at least 4,500).
  const fs::path timeline = dir / "control_timeline.png";
  EXPECT_GT(test_support::countPixels(timeline, [](int r, int g, int b) { return near(r, g, b, 31, 119, 180); }), 9000);
  EXPECT_GT(test_support::countPixels(timeline, [](int r, int g, int b) { return near(r, g, b, 255, 127, 14); }), 9000);
  EXPECT_GT(test_support::countPixels(timeline, [](int r, int g, int b) { return near(r, g, b, 44, 160, 44); }), 4500);
}

TEST(Plot, AMissingTraceExits2NamingIt) {
  ScratchDir dir;
  dir.write("result.json", R"({"scenario": "made_up", "seed": 1, "outcome": "timeout", "sim_time_s": 4.0})");
  dir.write("control.csv", "time_s,active\n");
  const auto plot = runHerbert({"plot", "scenarios/smoke.yaml", dir.path().string()});
  EXPECT_EQ(plot.status, 2);
  EXPECT_NE(plot.err.find("trace.csv"), std::string::npos) << plot.err;
}

}  // namespace
}  // namespace herbert
