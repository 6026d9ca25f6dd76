#include "cli/report_command.hpp"

#include <filesystem>
#include <iostream>

#include "batch/experiment_report.hpp"
#include "batch/results_db.hpp"
#include "cli/exit_status.hpp"
#include "cli/path_spread_report.hpp"
#include "cli/report_html.hpp"
#include "sim/input_error.hpp"

namespace herbert::cli {

CLI::App* addReportCommand(CLI::App& app, ReportOptions& options) {
  CLI::App* report = app.add_subcommand("report", "The experiment table: each batch's success rate and interval beside the report's figure");
  report->add_option("DIR", options.dirs, "Batch directories (herbert batch --out)")->required();
  report->add_flag("--csv", options.csv, "CSV instead of markdown");
  report->add_option("--html", options.html_dir,
                     "Also write OUT/index.html: the table, each batch's figures (from its --keep-traces traces) and "
                     "videos of up to 3 failed trials re-run from their seeds");
  report->footer(
      "Verdict: matches when the figure's rate lies in the simulated Wilson 95% interval, better when the interval lies "
      "above it, worse below. Under the markdown table, for each experiment that states path_spread_m: the largest "
      "Hausdorff distance between two successful trials' base paths (from --keep-traces traces), within or wider. Exit status: 0 printed, 2 a directory holds no batch (or --html: its scenario changed or "
      "OUT is not a page), 1 internal error.");
  return report;
}

int reportCommand(const ReportOptions& options) {
  std::vector<batch::ReportRow> rows;
  std::string spreads;  // under the markdown table: how alike the base paths are, where stated
  try {
    for (const auto& dir : options.dirs) {
      rows.push_back(batch::reportRow(dir));
      spreads += pathSpreadLine(readBatch(dir));
    }
    if (!options.html_dir.empty()) writeHtmlReport(options.dirs, rows, options.html_dir);
  } catch (const batch::ResultsDbError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  std::cout << (options.csv ? batch::csvTable(rows) : batch::markdownTable(rows));
  if (!options.csv && !spreads.empty()) std::cout << '\n' << spreads;
  if (!options.html_dir.empty()) std::cout << "page -> " << (std::filesystem::path(options.html_dir) / "index.html").string() << '\n';
  return kExitRan;
}

}  // namespace herbert::cli
