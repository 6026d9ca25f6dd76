#include "batch/experiment_report.hpp"

#include <cstdio>
#include <filesystem>

#include "batch/results_db.hpp"

namespace herbert::batch {

std::string fixed3(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

namespace {

/// A CSV field, quoted when it holds a comma, a quote or a newline (RFC 4180).
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

ReportRow reportRow(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "results.sqlite").string();
  if (!std::filesystem::exists(path)) throw ResultsDbError(path + ": no such file (is " + dir + " a batch's --out?)");
  const ResultsDb db(path, ResultsDb::Mode::ReadOnly);
  const auto identity = db.identity();
  if (!identity) throw ResultsDbError(path + ": holds no batch");
  ReportRow row;
  row.scenario = identity->scenario;
  if (!identity->boards_off.empty()) {
    row.scenario += " (off:";
    for (const auto& board : identity->boards_off) row.scenario += " " + board;
    row.scenario += ")";
  }
  row.simulated = summarize(db.records());
  const auto& experiment = identity->experiment;
  if (experiment.report) {
    row.reference_rate = experiment.report->rate;
    row.reference_trials = experiment.report->trials;
    row.reference_source = experiment.report->source;
  } else if (experiment.baseline) {
    row.reference_rate = static_cast<double>(experiment.baseline->successes) / static_cast<double>(experiment.baseline->trials);
    row.reference_trials = experiment.baseline->trials;
    row.reference_source = "baseline";
  }
  const RateInterval& interval = row.simulated.interval;
  if (!row.reference_rate) row.verdict = "no figure";
  else if (*row.reference_rate < interval.low) row.verdict = "better";
  else if (*row.reference_rate > interval.high) row.verdict = "worse";
  else row.verdict = "matches";
  return row;
}

std::string markdownTable(const std::vector<ReportRow>& rows) {
  std::string table =
      "| scenario | trials | successes | rate | 95% interval | figure | source | verdict |\n"
      "|---|---:|---:|---:|---|---:|---|---|\n";
  for (const auto& r : rows) {
    const auto& s = r.simulated;
    const std::string figure = r.reference_rate ? fixed3(*r.reference_rate) + " of " + std::to_string(r.reference_trials) : "-";
    table += "| " + r.scenario + " | " + std::to_string(s.trials) + " | " + std::to_string(s.successes) + " | " +
             fixed3(s.interval.rate) + " | [" + fixed3(s.interval.low) + ", " + fixed3(s.interval.high) + "] | " + figure +
             " | " + (r.reference_source.empty() ? "-" : r.reference_source) + " | " + r.verdict + " |\n";
  }
  return table;
}

std::string csvTable(const std::vector<ReportRow>& rows) {
  std::string table = "scenario,trials,successes,rate,low,high,reference_rate,reference_trials,reference_source,verdict\n";
  for (const auto& r : rows) {
    const auto& s = r.simulated;
    table += csvField(r.scenario) + "," + std::to_string(s.trials) + "," + std::to_string(s.successes) + "," +
             fixed3(s.interval.rate) + "," + fixed3(s.interval.low) + "," + fixed3(s.interval.high) + "," +
             (r.reference_rate ? fixed3(*r.reference_rate) : "") + "," +
             (r.reference_rate ? std::to_string(r.reference_trials) : "") + "," + csvField(r.reference_source) + "," +
             r.verdict + "\n";
  }
  return table;
}

}  // namespace herbert::batch
