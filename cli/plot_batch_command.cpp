#include "cli/plot_batch_command.hpp"

#include <iostream>

#include "cli/batch_plots.hpp"
#include "cli/exit_status.hpp"
#include "sim/input_error.hpp"

namespace herbert::cli {

CLI::App* addPlotBatchCommand(CLI::App& app, PlotBatchOptions& options) {
  CLI::App* plot = app.add_subcommand("plot-batch", "Draw one batch's trials overlaid: fingertip, base and centering paths, and a control timeline");
  plot->add_option("DIR", options.batch_dir, "The batch's directory (herbert batch --keep-traces --out DIR)")->required();
  plot->add_option("--out", options.out_dir, "Where the PNGs go (default: DIR)");
  plot->footer(
      "Reads DIR/results.sqlite, the scenario it names (unchanged since the batch) and DIR/trials/<k>/trace.csv and "
      "control.csv. Exit status: 0 drawn, 2 bad input or usage (no batch, no kept traces, a changed scenario), 1 "
      "internal error or a figure not written.");
  return plot;
}

int plotBatchCommand(const PlotBatchOptions& options) {
  std::vector<BatchFigure> figures;
  try {
    const BatchOnDisk batch = readBatch(options.batch_dir);
    figures = plotBatch(batch, options.out_dir.empty() ? batch.dir : std::filesystem::path(options.out_dir));
  } catch (const batch::ResultsDbError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  for (const BatchFigure& f : figures) std::cout << f.file.string() << '\n';
  return kExitRan;
}

}  // namespace herbert::cli
