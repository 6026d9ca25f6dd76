#pragma once
// `herbert plot-batch DIR [--out OUT]`: one batch's figures (cli/batch_plots.hpp) as PNG files in
// OUT (default DIR), from the traces `herbert batch --keep-traces` kept.

#include <CLI/CLI.hpp>
#include <string>

namespace herbert::cli {

struct PlotBatchOptions {
  std::string batch_dir;
  std::string out_dir;  ///< empty = batch_dir
};

CLI::App* addPlotBatchCommand(CLI::App& app, PlotBatchOptions& options);
/// Returns the exit status: 2 when DIR holds no batch, its scenario changed or no traces were kept.
int plotBatchCommand(const PlotBatchOptions& options);

}  // namespace herbert::cli
