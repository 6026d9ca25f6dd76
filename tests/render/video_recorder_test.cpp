// The trial's video recorder: frame count and codec, the robot where the trace puts it, the
// striper's laser sheet drawn, an unchanged trace digest, and GL contexts that coexist.

#include <gtest/gtest.h>

#include <cmath>

#include "sensors/striper.hpp"
#include "sim/robot_description.hpp"
#include "sim/scenario_def.hpp"
#include "sim/simulation.hpp"
#include "sim/video_recorder.hpp"
#include "sim/world_def.hpp"
#include "tests/cli/scratch_dir.hpp"
#include "tests/render/video_decode.hpp"

namespace herbert {
namespace {

using test_support::decodeVideo;
using test_support::ScratchDir;

/// The smoke scenario cut to `duration_s`: the robot drives 0.2 m north in its first 0.8 s.
scenario::ScenarioDef smoke(double duration_s) {
  scenario::ScenarioDef def = scenario::loadScenario("scenarios/smoke.yaml");
  def.duration_s = duration_s;
  return def;
}

class MemoryTrace final : public TraceSink {
 public:
  void begin(const TraceHeader&) override {}
  void frame(const TraceFrame& f) override { frames.push_back(f); }
  std::vector<TraceFrame> frames;
};

/// Passes every call on to the recorder and notes the camera of each frame it renders.
class CameraSpy final : public TrialObserver {
 public:
  explicit CameraSpy(VideoRecorder& recorder) : recorder_(recorder) {}
  void begin(const Simulation& sim) override { recorder_.begin(sim); }
  void afterStep(const Simulation& sim, const LoopView& view) override {
    recorder_.afterStep(sim, view);
    while (static_cast<std::int64_t>(cameras.size()) < recorder_.frames()) cameras.push_back(recorder_.lastCamera());
  }
  std::vector<render::Camera> cameras;  ///< by frame index

 private:
  VideoRecorder& recorder_;
};

/// Centroid (column, row from the image's bottom, as render::Camera counts) of the pixels of
/// the video's body colour (sim/video_recorder.cpp: saturated blue), and how many there are.
std::pair<Eigen::Vector2d, int> bodyBlob(const std::vector<std::uint8_t>& rgb, int width, int height) {
  Eigen::Vector2d sum(0, 0);
  int n = 0;
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const std::uint8_t* p = &rgb[(static_cast<std::size_t>(r) * width + c) * 3];
      if (p[2] > 150 && p[2] > p[0] + 90 && p[2] > p[1] + 50) {
        sum += Eigen::Vector2d(c + 0.5, height - r - 0.5);
        ++n;
      }
    }
  return {n ? Eigen::Vector2d(sum / n) : sum, n};
}

TEST(VideoRecorder, FramesFollowSimulatedTimeAndTheDigestDoesNotChange) {
  ScratchDir dir;
  const scenario::ScenarioDef def = smoke(2.0);
  const TrialResult plain = runTrial(def, def.seed, {});
  VideoRecorder recorder((dir / "overhead.mp4").string(), VideoCamera::Overhead, def.robot_file);
  MemoryTrace trace;
  CameraSpy spy(recorder);
  const TrialResult filmed = runTrial(def, def.seed, {.trace = &trace, .observer = &spy});
  recorder.finish();
  EXPECT_EQ(filmed.trace_digest, plain.trace_digest);
  EXPECT_EQ(filmed.steps, plain.steps);

  // 30 frames per simulated second, the first at the start: 2 s x 30 + 1 = 61 (+/- 1).
  const auto video = decodeVideo((dir / "overhead.mp4").string(), {0, 30});
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.width_px, 640);
  EXPECT_EQ(video.height_px, 480);
  EXPECT_NEAR(video.frames, filmed.sim_time_s * 30, 1.0 + 1e-9);
  EXPECT_EQ(video.frames, recorder.frames());

  // Frames 0 and 30 (t = 0 and 1 s) against the trace's rows at those times (20 Hz: rows 0 and
  // 20): the body's blob is centred on the base's top (1.22 m up, 4 ft: report 1) seen by the
  // frame's camera. 150 px/m at that height; the arm over the top and the side of the body
  // seen off-axis shift the blob by about 1 px: chosen tolerance 4 px (27 mm). Between the two
  // the robot drives 0.2 m, about 30 px.
  ASSERT_GE(trace.frames.size(), 21u);
  ASSERT_GE(spy.cameras.size(), 31u);
  std::vector<Eigen::Vector2d> blobs;
  for (const auto& [frame, row] : {std::pair{0, 0}, std::pair{30, 20}}) {
    const TraceFrame& f = trace.frames[static_cast<std::size_t>(row)];
    EXPECT_NEAR(f.time_s, frame / 30.0, 1e-9);
    const auto expected = spy.cameras[static_cast<std::size_t>(frame)].project({f.base_x_m, f.base_y_m, 1.22});
    ASSERT_TRUE(expected.has_value());
    const auto [centroid, pixels] = bodyBlob(video.frame(frame), 640, 480);
    // The base's top, 0.457 m across at 150 px/m, is 3,700 px less what the arm covers (about
    // 3,200 seen): chosen at least 2,000.
    EXPECT_GT(pixels, 2000) << "frame " << frame;
    EXPECT_NEAR(centroid.x(), expected->x(), 4.0) << "frame " << frame;
    EXPECT_NEAR(centroid.y(), expected->y(), 4.0) << "frame " << frame;
    blobs.push_back(centroid);
  }
  EXPECT_GT((blobs[1] - blobs[0]).norm(), 20.0);
}

TEST(VideoRecorder, EveryCameraFilmsAndTheStriperShowsItsSheet) {
  ScratchDir dir;
  const scenario::ScenarioDef def = smoke(0.5);
  for (const std::string& name : videoCameraNames()) {
    SCOPED_TRACE(name);
    const std::string path = (dir / (name + ".mp4")).string();
    VideoRecorder recorder(path, *videoCameraNamed(name), def.robot_file);
    runTrial(def, def.seed, {.observer = &recorder});
    recorder.finish();
    const auto video = decodeVideo(path, {10});
    EXPECT_EQ(video.frames, 16);  // 0.5 s x 30 + 1
    // Not one flat colour: a rendered scene has more than a few distinct pixel values.
    const auto& rgb = video.frame(10);
    int red = 0, differing = 0;
    for (std::size_t p = 0; p + 2 < rgb.size(); p += 3) {
      red += rgb[p] > 180 && rgb[p + 1] < 90 && rgb[p + 2] < 90;
      differing += std::abs(rgb[p] - rgb[0]) + std::abs(rgb[p + 1] - rgb[1]) > 30;
    }
    EXPECT_GT(differing, 640 * 480 / 10);
    // At this instant the sheet lies on the far wall, across the whole 362 px wide image and 2-3
    // px thick (about 900 px): at least 200 red. No other camera sees red (no world material is).
    if (name == "striper") EXPECT_GT(red, 200);
    else EXPECT_LT(red, 50);
  }
}

TEST(VideoRecorder, ItsGlContextLeavesTheStripersAlone) {
  ScratchDir dir;
  const scenario::ScenarioDef def = smoke(1.0);
  const world::WorldDef world = world::loadWorld(def.world_file);
  const robot::RobotDescription robot = robot::loadRobot(def.robot_file);
  Rng placements = stream(def.seed, "placements");
  const robot::PlanarPose start = drawStart(def.start, placements);
  Simulation sim(world, robot, start, def.physics_rate_hz, placements);
  sensors::LightStriper striper(sim, robot);
  const render::Frame before = striper.cameraView(sim);
  VideoRecorder recorder((dir / "v.mp4").string(), VideoCamera::Striper, def.robot_file);
  recorder.begin(sim);
  const body::SensorReadings readings;
  const std::vector<InCharge> none;
  const std::vector<std::string> no_modules;
  const std::optional<vision::CanReport> no_can;
  recorder.afterStep(sim, {readings, none, no_modules, no_can});
  const render::Frame after = striper.cameraView(sim);
  recorder.afterStep(sim, {readings, none, no_modules, no_can});
  EXPECT_EQ(recorder.frames(), 1);  // the same instant twice: one frame
  EXPECT_TRUE(before.colour_rgb == after.colour_rgb);
  // And the recorder's next frame, 1/30 s on with the robot standing still, is the first one
  // again but for the time overlay: under 1 level of 255 apart on average.
  while (sim.time_s() < 1.0 / 30 - 0.5 * sim.step_s()) sim.step(body::ActuatorCommands{});
  recorder.afterStep(sim, {readings, none, no_modules, no_can});
  ASSERT_EQ(recorder.frames(), 2);
  recorder.finish();
  const auto video = decodeVideo((dir / "v.mp4").string(), {0, 1});
  double difference = 0;
  for (std::size_t i = 0; i < video.frame(0).size(); ++i) difference += std::abs(video.frame(0)[i] - video.frame(1)[i]);
  EXPECT_LT(difference / static_cast<double>(video.frame(0).size()), 1.0);
}

}  // namespace
}  // namespace herbert
