#include "cli/run_command.hpp"

#include <charconv>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/exit_status.hpp"
#include "cli/seed_option.hpp"
#include "cli/scenario_input.hpp"
#include "sim/atomic_file.hpp"
#include "sim/control_csv.hpp"
#include "sim/input_error.hpp"
#include "sim/scenario_def.hpp"
#include "sim/trace_csv.hpp"
#include "sim/trial.hpp"
#include "sim/video_recorder.hpp"

namespace herbert::cli {
namespace {

namespace fs = std::filesystem;

void writeResult(const fs::path& path, const TrialResult& result, double wall_time_s) {
  const nlohmann::ordered_json json = {
      {"scenario", result.scenario},
      {"seed", result.seed},
      {"outcome", toString(result.outcome)},
      {"reason", result.reason},
      {"sim_time_s", result.sim_time_s},
      {"wall_time_s", wall_time_s},
      {"steps", result.steps},
      {"trace_digest", result.trace_digest},
  };
  AtomicFile file(path.string());
  file.stream() << json.dump(2) << '\n';
  file.commit();
}

std::string summary(const TrialResult& result, double wall_time_s, const fs::path& out) {
  std::ostringstream line;
  line << std::fixed << std::setprecision(3) << result.scenario << " seed " << result.seed << ": "
       << toString(result.outcome) << " at " << result.sim_time_s << " s (" << result.steps << " steps, " << wall_time_s << " s wall";
  if (wall_time_s > 0.0) line << ", " << std::setprecision(1) << result.sim_time_s / wall_time_s << "x real time";
  line << "): " << result.reason << " -> " << out.string();
  return line.str();
}

struct TimedTrial {
  TrialResult result;
  double wall_time_s = 0.0;
};

/// Runs the trial; its trace.csv and control.csv are in place only if this returns.
TimedTrial runTraced(const scenario::ScenarioDef& def, std::uint64_t seed, const fs::path& out, TrialObserver* observer) {
  CsvTraceSink trace((out / "trace.csv").string());
  CsvControlSink control((out / "control.csv").string());
  TimedTrial trial;
  // The only clock read: the simulation itself runs on its own clock.
  const auto started = std::chrono::steady_clock::now();
  trial.result = runTrial(def, seed, {.trace = &trace, .control = &control, .observer = observer});
  trial.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  trace.close();
  control.close();
  return trial;
}

}  // namespace

CLI::App* addRunCommand(CLI::App& app, RunOptions& options) {
  CLI::App* run = app.add_subcommand("run", "Run one scenario; write DIR/trace.csv, DIR/control.csv and DIR/result.json");
  run->add_option("SCENARIO", options.scenario_file, "Scenario file (scenarios/*.yaml)")->required();
  addSeedOption(*run, options.seed);
  run->add_option("--out", options.out_dir, "Results directory (default: results/<scenario name>)");
  CLI::Option* video =
      run->add_option("--video", options.video_file, "Also film the trial: H.264 MP4, 640x480, 30 frames per simulated second");
  run->add_option("--camera", options.camera, "The video's camera (default overhead)")
      ->check(CLI::IsMember(videoCameraNames()))
      ->needs(video);
  run->footer(
      "Exit status: 0 the trial ran (whatever its outcome), 2 bad input or usage, 1 internal error "
      "or results not written.");
  return run;
}

int runScenario(const RunOptions& options) {
  const auto loaded = loadScenarioOrSayWhy(options.scenario_file);
  if (!loaded) return kExitBadInput;
  const scenario::ScenarioDef& def = *loaded;
  // The video file is opened before the trial, so a path that cannot be written is bad input.
  std::unique_ptr<VideoRecorder> video;
  try {
    if (!options.video_file.empty()) {
      fs::create_directories(fs::absolute(options.video_file).parent_path());
      video = std::make_unique<VideoRecorder>(options.video_file, *videoCameraNamed(options.camera), def.robot_file);
    }
  } catch (const fs::filesystem_error& e) {
    std::cerr << options.video_file << ": cannot be written: " << e.code().message() << '\n';
    return kExitBadInput;
  } catch (const render::VideoError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }

  const std::uint64_t seed = options.seed.value_or(def.seed);
  const fs::path out = options.out_dir.empty() ? fs::path("results") / def.name : fs::path(options.out_dir);
  const bool created_out = fs::create_directories(out);
  TimedTrial trial;
  try {
    trial = runTraced(def, seed, out, video.get());
  } catch (const InputError& e) {
    // Input only the trial itself could find wrong (say, a mesh that fails when built). The
    // trace's temporary is gone by now, so the directory is empty if this run made it.
    std::cerr << e.what() << '\n';
    std::error_code ignored;  // a directory someone else filled stays
    if (created_out) fs::remove(out, ignored);
    return kExitBadInput;
  }
  if (video) video->finish();
  // result.json goes last: where it exists, the trace beside it is complete.
  writeResult(out / "result.json", trial.result, trial.wall_time_s);
  std::cout << summary(trial.result, trial.wall_time_s, out) << '\n';
  return kExitRan;
}

}  // namespace herbert::cli
