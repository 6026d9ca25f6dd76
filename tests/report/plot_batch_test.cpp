// `herbert batch --keep-traces` and `herbert plot-batch`, through the built binary: a batch's
// figures show its trials, and bad input exits 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "tests/cli/scratch_dir.hpp"
#include "tests/report/report_support.hpp"

namespace herbert {
namespace {

namespace fs = std::filesystem;
using test_support::countPixels;
using test_support::runHerbert;
using test_support::ScratchDir;

/// A trial's path: blue for a success, red for a failure (plot_figures.cpp's pathColour, 60%
/// over whatever lies below). Nothing else on the figures is this saturated a blue or red: the
/// cans are orange (green far above blue), the workspace green, walls and body grey.
bool pathPixel(int r, int g, int b) {
  const bool blue = b > r + 60 && b > g + 60;
  const bool red = r > g + 60 && r > b + 60 && std::abs(g - b) < 30;
  return blue || red;
}

TEST(PlotBatch, KeptTracesAndFiguresShowEveryTrial) {
  ScratchDir dir;
  const auto batch = test_support::reachBatch(dir.path());
  ASSERT_EQ(batch.status, 0) << batch.err;
  for (int k = 0; k < test_support::kReachTrials; ++k) {
    EXPECT_TRUE(fs::exists(dir / ("trials/" + std::to_string(k) + "/trace.csv"))) << k;
    EXPECT_TRUE(fs::exists(dir / ("trials/" + std::to_string(k) + "/control.csv"))) << k;
  }
  const auto plot = runHerbert({"plot-batch", dir.path().string(), "--out", (dir / "figures").string()});
  ASSERT_EQ(plot.status, 0) << plot.err;
  // Each trial drives 0.25 m/s for about 1 s (0.2 m at least, after the drive's slew): on the
  // 160 px/m floor plan a 2 px line of 64 px or more, 4 trials from 4 starting points, each
  // start circled: at least 200 path pixels.
  EXPECT_GT(countPixels(dir / "figures/base_paths.png", pathPixel), 200);
  // The hand goes out and up at 1.3"/s for 2 s, 6.6 cm: 36 px at 550 px/m, 2 px wide, the same
  // in every trial (one script), with its end dot: at least 50.
  EXPECT_GT(countPixels(dir / "figures/fingertip_paths.png", pathPixel), 50);
  // The can, 1.2-1.7 m ahead, comes 0.2 m nearer and swings as the base turns: at 400 px/m
  // at least 80 px of 2 px line per trial, 4 trials: at least 400.
  EXPECT_GT(countPixels(dir / "figures/centering_paths.png", pathPixel), 400);
  // A script drives no wire: the timeline is drawn, saying so (its bars are the next test's).
  EXPECT_TRUE(fs::exists(dir / "figures/control_timeline.png"));
}

TEST(PlotBatch, TheTimelineOfAColonyTrialShowsWhoDrove) {
  ScratchDir dir;
  const auto batch = runHerbert({"batch", "tests/data/report/wander.yaml", "--trials", "1", "--keep-traces", "--out", dir.path().string()});
  ASSERT_EQ(batch.status, 0) << batch.err;
  const auto plot = runHerbert({"plot-batch", dir.path().string()});
  ASSERT_EQ(plot.status, 0) << plot.err;
  // Five drive wires, each a row 890 px wide (the 1.5 s) and 24 px high: 106,800 px of bars if
  // a module drove every wire all the time; the boards' first packets come within 0.1 s. Drawn
  // bars are any colour but the white ground and the rows' grey (238: none in charge); the text
  // and legend are under 15,000 px. At least half the bar area is owned: over 53,000 px.
  EXPECT_GT(countPixels(dir / "control_timeline.png",
                        [](int r, int g, int b) {
                          const bool white = r == 255 && g == 255 && b == 255;
                          const bool unowned = std::abs(r - 238) <= 1 && std::abs(g - 238) <= 1 && std::abs(b - 238) <= 1;
                          return !white && !unowned;
                        }),
            53000);
}

TEST(PlotBatch, BadInputExits2) {
  ScratchDir dir;
  EXPECT_EQ(runHerbert({"plot-batch"}).status, 2);  // no DIR: a usage error
  // No batch at all.
  const auto none = runHerbert({"plot-batch", dir.path().string()});
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("results.sqlite: no such file"), std::string::npos) << none.err;

  // A batch that kept no traces.
  const auto batch = runHerbert({"batch", "tests/data/batch/coin.yaml", "--trials", "1", "--out", (dir / "coin").string()});
  ASSERT_EQ(batch.status, 0) << batch.err;
  const auto bare = runHerbert({"plot-batch", (dir / "coin").string()});
  EXPECT_EQ(bare.status, 2);
  EXPECT_NE(bare.err.find("no traces kept: run the batch with `herbert batch --keep-traces`"), std::string::npos) << bare.err;

  // A scenario edited since its batch ran: its seeds no longer replay the rows.
  std::string text = test_support::readFile("tests/data/batch/coin.yaml");
  for (std::size_t at; (at = text.find("../../../")) != std::string::npos;) text.replace(at, 9, std::string(HERBERT_SOURCE_DIR) + "/");
  const std::string copy = dir.write("coin.yaml", text);
  ASSERT_EQ(runHerbert({"batch", copy, "--trials", "1", "--keep-traces", "--out", (dir / "edited").string()}).status, 0);
  dir.write("coin.yaml", text + "# edited\n");
  const auto edited = runHerbert({"plot-batch", (dir / "edited").string()});
  EXPECT_EQ(edited.status, 2);
  EXPECT_NE(edited.err.find("changed since the batch"), std::string::npos) << edited.err;
  EXPECT_FALSE(fs::exists(dir / "edited/base_paths.png"));
}

}  // namespace
}  // namespace herbert
