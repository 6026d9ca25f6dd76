#include "cli/batch_plots.hpp"

#include "batch/batch_runner.hpp"
#include "cli/plot_figures.hpp"
#include "cli/plot_run_files.hpp"
#include "sim/input_error.hpp"
#include "sim/robot_description.hpp"
#include "sim/world_def.hpp"

namespace herbert::cli {

namespace fs = std::filesystem;

std::vector<BatchFigure> plotBatch(const BatchOnDisk& batch, const fs::path& out) {
  const scenario::ScenarioDef def = batchScenario(batch);
  const world::WorldDef world = world::loadWorld(def.world_file);
  const arm::ArmGeometry arm = arm::ArmGeometry::fromDescription(robot::loadRobot(def.robot_file));
  const fs::path traces = batch::tracesDir(batch.dir);
  if (!fs::is_directory(traces))
    throw InputError(traces.string(), 0, "no traces kept: run the batch with `herbert batch --keep-traces`");

  // Crashed and wall-limited trials leave no trace; they are missing from the figures.
  std::vector<PlottedRun> runs;
  const batch::TrialRecord* explained = nullptr;  // the trial whose control timeline is drawn
  for (const batch::TrialRecord& r : batch.records) {
    const fs::path dir = traces / std::to_string(r.index);
    if (!fs::exists(dir / "trace.csv")) continue;
    runs.push_back({readTrace((dir / "trace.csv").string()), !r.succeeded()});
    if (fs::exists(dir / "control.csv") && (!explained || (explained->succeeded() && !r.succeeded()))) explained = &r;
  }
  if (runs.empty()) throw InputError(traces.string(), 0, "holds no trial's trace.csv");

  const std::string title = batch.identity.scenario + ": " + std::to_string(runs.size()) + " of " +
                            std::to_string(batch.records.size()) + " trials";
  std::vector<BatchFigure> figures = {
      {out / "fingertip_paths.png", "Fingertip paths over the arm's workspace (report figure 3-14)"},
      {out / "base_paths.png", "Base paths over the floor plan (report figures 5-15, 5-16)"},
      {out / "centering_paths.png", "The can in the robot's frame around the grab zone (report figure 4-19)"},
  };
  fs::create_directories(out);
  plotFingertipPaths(arm, runs, title, figures[0].file);
  plotBasePaths(world, runs, title, figures[1].file);
  plotCenteringPaths(arm, runs, title, figures[2].file);
  if (explained) {
    const fs::path control = traces / std::to_string(explained->index) / "control.csv";
    const std::string run_title = batch.identity.scenario + ", trial " + std::to_string(explained->index) + " (seed " +
                                  std::to_string(explained->seed) + "): " + explained->outcome;
    figures.push_back({out / "control_timeline.png", "Who drove each actuator wire in trial " + std::to_string(explained->index) +
                                                         " (report figure 2-2 over the run)"});
    plotTimeline(readControl(control.string()), explained->sim_time_s, run_title, figures.back().file);
  }
  return figures;
}

}  // namespace herbert::cli
