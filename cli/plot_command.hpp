#pragma once
// `herbert plot SCENARIO RUN_DIR [--out DIR]`: the figures of one run, as PNG files in DIR
// (default RUN_DIR): base_path.png (the base over the world's floor plan), fingertip_path.png
// (the fingertips in the arm's plane over its workspace, figure 3-14) and control_timeline.png
// (which module drove each actuator wire, figure 2-2 over the run). It reads RUN_DIR's
// trace.csv, control.csv and result.json, as `herbert run SCENARIO` wrote them.

#include <CLI/CLI.hpp>
#include <string>

namespace herbert::cli {

struct PlotOptions {
  std::string scenario_file;
  std::string run_dir;
  std::string out_dir;  ///< empty = run_dir
};

/// Adds the `plot` subcommand to `app`, filling `options` when it parses.
CLI::App* addPlotCommand(CLI::App& app, PlotOptions& options);

/// Reads the run and draws its figures; returns the exit status (2 for a missing or malformed
/// input file, named with the reason).
int plotRun(const PlotOptions& options);

}  // namespace herbert::cli
