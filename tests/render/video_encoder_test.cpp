// The H.264 writer: what it writes decodes as H.264 with the frames and pixels it was given.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "render/video_encoder.hpp"
#include "tests/cli/scratch_dir.hpp"
#include "tests/render/video_decode.hpp"

namespace herbert::render {
namespace {

using test_support::decodeVideo;
using test_support::ScratchDir;

/// YUV 4:2:0 at x264's default quality returns a flat colour within a few levels; chosen 12 of
/// 255 to leave room for the ringing next to an edge.
constexpr int kColourTolerance = 12;

/// A BGRX image: dark teal ground with a white 64 x 64 square whose left edge is at `x`.
std::vector<std::uint8_t> picture(const VideoSettings& s, int x) {
  std::vector<std::uint8_t> bgrx(static_cast<std::size_t>(s.width_px) * s.height_px * 4);
  for (int r = 0; r < s.height_px; ++r)
    for (int c = 0; c < s.width_px; ++c) {
      const bool square = c >= x && c < x + 64 && r >= 200 && r < 264;
      std::uint8_t* p = &bgrx[(static_cast<std::size_t>(r) * s.width_px + c) * 4];
      p[0] = square ? 255 : 120;  // blue
      p[1] = square ? 255 : 100;  // green
      p[2] = square ? 255 : 20;   // red
    }
  return bgrx;
}

TEST(VideoEncoder, WritesH264ThatDecodesToTheFramesGiven) {
  ScratchDir dir;
  const VideoSettings settings;
  const std::string path = (dir / "square.mp4").string();
  {
    VideoEncoder encoder(path, settings);
    for (int i = 0; i < 45; ++i) encoder.addFrame(picture(settings, 100 + 8 * i).data(), 4 * settings.width_px);
    EXPECT_FALSE(std::filesystem::exists(path)) << "the file appears only when finished";
    encoder.finish();
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  const auto video = decodeVideo(path, {20});
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.frames, 45);
  EXPECT_EQ(video.width_px, 640);
  EXPECT_EQ(video.height_px, 480);
  EXPECT_NEAR(video.frames_per_s, 30.0, 1e-9);
  // Frame 20: the square's left edge at 260; its centre white, the ground teal.
  const auto& rgb = video.frame(20);
  const auto at = [&](int c, int r, int k) { return static_cast<int>(rgb[(static_cast<std::size_t>(r) * 640 + c) * 3 + k]); };
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(at(292, 232, k), 255, kColourTolerance) << k;
  EXPECT_NEAR(at(50, 50, 0), 20, kColourTolerance);
  EXPECT_NEAR(at(50, 50, 1), 100, kColourTolerance);
  EXPECT_NEAR(at(50, 50, 2), 120, kColourTolerance);
}

TEST(VideoEncoder, AnUnwritablePathThrowsNamingIt) {
  ScratchDir dir;
  // A path under a regular file cannot be created, whoever runs the test (root included).
  const std::string path = (dir / "not_a_directory" / "video.mp4").string();
  std::ofstream(dir / "not_a_directory") << "x";
  try {
    VideoEncoder encoder(path, VideoSettings{});
    FAIL() << "expected VideoError";
  } catch (const VideoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(VideoEncoder, UnfinishedVideoLeavesNothing) {
  ScratchDir dir;
  const std::string path = (dir / "left.mp4").string();
  {
    VideoEncoder encoder(path, VideoSettings{});
    encoder.addFrame(picture(VideoSettings{}, 0).data(), 4 * 640);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

}  // namespace
}  // namespace herbert::render
