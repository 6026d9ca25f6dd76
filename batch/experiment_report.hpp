#pragma once
// `herbert report DIR...`: one row per batch directory, the simulated success rate with its
// Wilson 95% interval beside the report's figure (or the scenario's measured baseline) and a
// verdict: `matches` when the figure's rate lies in the interval, `better` when the interval
// lies above it, `worse` below.

#include <optional>
#include <string>
#include <vector>

#include "batch/batch_runner.hpp"

namespace herbert::batch {

struct ReportRow {
  std::string scenario;
  BatchSummary simulated;
  std::optional<double> reference_rate;  ///< the report's figure, or the baseline's rate
  std::int64_t reference_trials = 0;
  std::string reference_source;          ///< the figure's source, or "baseline"
  std::string verdict;                   ///< matches, better, worse, or "no figure"
};

/// Reads DIR/results.sqlite; throws ResultsDbError when it is missing or not a batch's.
ReportRow reportRow(const std::string& dir);

std::string markdownTable(const std::vector<ReportRow>& rows);
/// scenario,trials,successes,rate,low,high,reference_rate,reference_trials,reference_source,verdict
std::string csvTable(const std::vector<ReportRow>& rows);
/// A rate or bound as the tables print it: three decimals.
std::string fixed3(double v);

}  // namespace herbert::batch
