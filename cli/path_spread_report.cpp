#include "cli/path_spread_report.hpp"

#include "batch/batch_runner.hpp"
#include "batch/experiment_report.hpp"
#include "batch/path_spread.hpp"
#include "cli/plot_run_files.hpp"

namespace herbert::cli {

namespace fs = std::filesystem;

std::string pathSpreadLine(const BatchOnDisk& batch) {
  const auto& limit_m = batch.identity.experiment.path_spread_m;
  if (!limit_m) return "";
  std::vector<batch::FloorPath> paths;
  for (const batch::TrialRecord& r : batch.records) {
    const fs::path trace = batch::tracesDir(batch.dir) / std::to_string(r.index) / "trace.csv";
    if (!r.succeeded() || !fs::exists(trace)) continue;
    const RunTrace t = readTrace(trace.string());
    batch::FloorPath path;
    for (std::size_t i = 0; i < t.time_s.size(); ++i) path.emplace_back(t.base_x_m[i], t.base_y_m[i]);
    paths.push_back(batch::resampledByArcLength(path, batch::kPathSampleStep_m));
  }
  const std::string head = batch.identity.scenario + ": ";
  const std::string stated = " (stated " + batch::fixed3(*limit_m) + " m)";
  if (paths.size() < 2)
    return head + "path spread not measured: " + std::to_string(paths.size()) +
           " successful trial(s) kept a trace, two are needed (herbert batch --keep-traces)" + stated + "\n";
  const double spread_m = batch::pathSpread_m(paths);
  return head + "the base paths of " + std::to_string(paths.size()) + " successful trials lie within " +
         batch::fixed3(spread_m) + " m of each other" + stated + ": " + (spread_m <= *limit_m ? "within" : "wider") + "\n";
}

}  // namespace herbert::cli
