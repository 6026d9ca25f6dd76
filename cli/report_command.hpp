#pragma once
// `herbert report DIR... [--csv] [--html OUT]`: the experiment table of batch directories
// (batch/experiment_report.hpp), markdown on stdout, or CSV; with --html also a page in OUT
// with the figures and videos of failed trials (cli/report_html.hpp).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace herbert::cli {

struct ReportOptions {
  std::vector<std::string> dirs;
  bool csv = false;
  std::string html_dir;  ///< empty = no page
};

CLI::App* addReportCommand(CLI::App& app, ReportOptions& options);
int reportCommand(const ReportOptions& options);

}  // namespace herbert::cli
