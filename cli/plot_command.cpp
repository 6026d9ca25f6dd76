#include "cli/plot_command.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/exit_status.hpp"
#include "cli/plot_figures.hpp"
#include "cli/plot_run_files.hpp"
#include "sim/input_error.hpp"
#include "sim/robot_description.hpp"
#include "sim/scenario_def.hpp"

namespace herbert::cli {
namespace {

namespace fs = std::filesystem;

/// result.json's title line (scenario, seed, outcome) and the trial's simulated length.
std::pair<std::string, double> readResult(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), 0, "cannot be read");
  try {
    const nlohmann::json r = nlohmann::json::parse(in);
    std::ostringstream title;
    title.precision(1);
    const double sim_time_s = r.at("sim_time_s").get<double>();
    title << std::fixed << r.at("scenario").get<std::string>() << ", seed " << r.at("seed").get<std::uint64_t>() << ": "
          << r.at("outcome").get<std::string>() << " at " << sim_time_s << " s";
    return {title.str(), sim_time_s};
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), 0, std::string("not a result file: ") + e.what());
  }
}

}  // namespace

CLI::App* addPlotCommand(CLI::App& app, PlotOptions& options) {
  CLI::App* plot = app.add_subcommand("plot", "Draw one run's base path, fingertip path and control timeline as PNGs");
  plot->add_option("SCENARIO", options.scenario_file, "The scenario the run was made from (for its world and robot)")
      ->required();
  plot->add_option("RUN_DIR", options.run_dir, "The run's results directory (trace.csv, control.csv, result.json)")
      ->required();
  plot->add_option("--out", options.out_dir, "Where the PNGs go (default: RUN_DIR)");
  plot->footer("Exit status: 0 drawn, 2 bad input or usage, 1 internal error or a figure not written.");
  return plot;
}

int plotRun(const PlotOptions& options) {
  const fs::path run(options.run_dir);
  scenario::ScenarioDef def;
  world::WorldDef world;
  arm::ArmGeometry arm;
  RunTrace trace;
  ControlTimeline control;
  std::pair<std::string, double> result;
  try {
    def = scenario::loadScenario(options.scenario_file);
    world = world::loadWorld(def.world_file);
    arm = arm::ArmGeometry::fromDescription(robot::loadRobot(def.robot_file));
    result = readResult(run / "result.json");
    trace = readTrace((run / "trace.csv").string());
    control = readControl((run / "control.csv").string());
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  const fs::path out = options.out_dir.empty() ? run : fs::path(options.out_dir);
  fs::create_directories(out);
  const std::vector<PlottedRun> runs = {{std::move(trace), false}};
  plotBasePaths(world, runs, result.first, out / "base_path.png");
  plotFingertipPaths(arm, runs, result.first, out / "fingertip_path.png");
  plotTimeline(control, result.second, result.first, out / "control_timeline.png");
  std::cout << "plotted " << result.first << " -> " << (out / "base_path.png").string() << ", "
            << (out / "fingertip_path.png").string() << ", " << (out / "control_timeline.png").string() << '\n';
  return kExitRan;
}

}  // namespace herbert::cli
