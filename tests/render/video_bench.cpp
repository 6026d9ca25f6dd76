// video_bench: frames rendered per wall second for each video camera (render, overlays and
// H.264 encoding), and how much slower the smoke trial runs filmed than not. Not a test.
//   video_bench [simulated seconds, default 10]
// The smoke scenario (scenarios/smoke.yaml) cut to that length; videos go to the temporary
// directory and are removed.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "sim/scenario_def.hpp"
#include "sim/video_recorder.hpp"

namespace {

using namespace herbert;
using Clock = std::chrono::steady_clock;

/// Passes every call on to the recorder and adds up the wall time spent in it.
class Timed final : public TrialObserver {
 public:
  explicit Timed(VideoRecorder& recorder) : recorder_(recorder) {}
  void begin(const Simulation& sim) override { recorder_.begin(sim); }
  void afterStep(const Simulation& sim, const LoopView& view) override {
    const auto t0 = Clock::now();
    recorder_.afterStep(sim, view);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  double seconds = 0;

 private:
  VideoRecorder& recorder_;
};

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

int main(int argc, char** argv) {
  scenario::ScenarioDef def = scenario::loadScenario(HERBERT_SOURCE_DIR "/scenarios/smoke.yaml");
  def.duration_s = argc > 1 ? std::atof(argv[1]) : 10.0;
  const auto t0 = Clock::now();
  const TrialResult plain = runTrial(def, def.seed, {});
  const double plain_s = since(t0);
  std::printf("smoke, %.1f simulated s, no video: %.2f s wall\n", plain.sim_time_s, plain_s);
  std::printf("%-9s %7s %10s %12s %9s\n", "camera", "frames", "frames/s", "trial wall s", "slowdown");
  for (const std::string& name : videoCameraNames()) {
    const std::string path = (std::filesystem::temp_directory_path() / ("video_bench_" + name + ".mp4")).string();
    VideoRecorder recorder(path, *videoCameraNamed(name), def.robot_file);
    Timed timed(recorder);
    const auto t1 = Clock::now();
    runTrial(def, def.seed, {.observer = &timed});
    recorder.finish();
    const double filmed_s = since(t1);
    std::printf("%-9s %7lld %10.1f %12.2f %8.1fx\n", name.c_str(), static_cast<long long>(recorder.frames()),
                static_cast<double>(recorder.frames()) / timed.seconds, filmed_s, filmed_s / plain_s);
    std::filesystem::remove(path);
  }
  return 0;
}
