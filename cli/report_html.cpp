#include "cli/report_html.hpp"

#include <stdlib.h>

#include <cstdio>
#include <fstream>

#include "cli/batch_plots.hpp"
#include "cli/batch_scenario.hpp"
#include "cli/path_spread_report.hpp"
#include "sim/input_error.hpp"
#include "sim/trial.hpp"
#include "sim/video_recorder.hpp"

namespace herbert::cli {
namespace {

namespace fs = std::filesystem;

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fixed3(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

/// The experiment table, the columns of `herbert report`'s markdown.
std::string tableHtml(const std::vector<batch::ReportRow>& rows) {
  std::string html =
      "<table id=\"experiments\">\n<thead><tr><th>scenario</th><th>trials</th><th>successes</th><th>rate</th>"
      "<th>95% interval</th><th>figure</th><th>source</th><th>verdict</th></tr></thead>\n<tbody>\n";
  for (const auto& r : rows) {
    const auto& s = r.simulated;
    const std::string figure = r.reference_rate ? fixed3(*r.reference_rate) + " of " + std::to_string(r.reference_trials) : "-";
    html += "<tr><td>" + escaped(r.scenario) + "</td><td class=\"n\">" + std::to_string(s.trials) + "</td><td class=\"n\">" +
            std::to_string(s.successes) + "</td><td class=\"n\">" + fixed3(s.interval.rate) + "</td><td>[" +
            fixed3(s.interval.low) + ", " + fixed3(s.interval.high) + "]</td><td class=\"n\">" + figure + "</td><td>" +
            escaped(r.reference_source.empty() ? "-" : r.reference_source) + "</td><td>" + escaped(r.verdict) + "</td></tr>\n";
  }
  return html + "</tbody>\n</table>\n";
}

/// Trials that ran to an outcome other than success; crashed and wall-limited ones would only
/// crash or hang again.
bool filmable(const batch::TrialRecord& r) {
  return !r.succeeded() && r.outcome != batch::kOutcomeCrashed && r.outcome != batch::kOutcomeWallLimit;
}

/// Re-runs the trial from its seed, filmed from above, into `file`; returns its figure's HTML.
std::string filmTrial(const scenario::ScenarioDef& def, const batch::TrialRecord& r, const fs::path& file,
                      const std::string& src) {
  VideoRecorder video(file.string(), VideoCamera::Overhead, def.robot_file);
  const TrialResult replay = runTrial(def, r.seed, {.observer = &video});
  video.finish();
  // Same build, same seed: the same trial. A database from another build may differ.
  const std::string same = replay.trace_digest == r.trace_digest
                               ? "the replay's trace digest matches the batch's"
                               : "the replay's trace digest " + replay.trace_digest + " differs from the batch's " +
                                     r.trace_digest + " (another build?)";
  return "<figure class=\"video\"><video controls preload=\"metadata\" width=\"640\" height=\"480\" src=\"" + src +
         "\"></video><figcaption>trial " + std::to_string(r.index) + ", seed " + std::to_string(r.seed) + ": " +
         escaped(r.outcome) + " at " + fixed3(r.sim_time_s) + " s, " + escaped(r.reason) + "; " + escaped(same) +
         ". Replay: <code>herbert run " + escaped(def.file) + " --seed " + std::to_string(r.seed) +
         "</code></figcaption></figure>\n";
}

/// One batch's section: its figures and its failed trials' videos, files in `dir`/`name`/.
std::string batchSection(const BatchOnDisk& batch, const std::string& heading, const fs::path& dir, const std::string& name) {
  const scenario::ScenarioDef def = batchScenario(batch);
  std::string html = "<section class=\"batch\" id=\"" + name + "\">\n<h2>" + escaped(heading) + "</h2>\n<p>" +
                     escaped(batch.dir.string()) + ": " + std::to_string(batch.records.size()) + " trials of <code>" +
                     escaped(def.file) + "</code>, seeds from " + std::to_string(batch.identity.seed) + "</p>\n";
  if (const std::string spread = pathSpreadLine(batch); !spread.empty())
    html += "<p class=\"spread\">" + escaped(spread.substr(0, spread.size() - 1)) + "</p>\n";
  if (fs::is_directory(batch::tracesDir(batch.dir))) {
    for (const BatchFigure& f : plotBatch(batch, dir / name))
      html += "<figure class=\"plot\"><img src=\"" + name + "/" + f.file.filename().string() + "\" alt=\"" + escaped(f.caption) +
              "\"><figcaption>" + escaped(f.caption) + "</figcaption></figure>\n";
  } else {
    html += "<p class=\"note\">No figures: the batch kept no traces (<code>herbert batch --keep-traces</code>).</p>\n";
  }
  std::string videos;
  std::size_t filmed = 0;
  for (const batch::TrialRecord& r : batch.records) {
    if (filmed == kVideosPerBatch || !filmable(r)) continue;
    const std::string file = "trial-" + std::to_string(r.index) + ".mp4";
    fs::create_directories(dir / name);
    videos += filmTrial(def, r, dir / name / file, name + "/" + file);
    ++filmed;
  }
  html += "<h3>Failed trials</h3>\n" + (videos.empty() ? "<p class=\"note\">None failed.</p>\n" : videos);
  return html + "</section>\n";
}

/// A fresh directory beside `out`, removed with its contents unless kept.
class Staging {
 public:
  explicit Staging(const fs::path& out) {
    std::string pattern = (out.parent_path() / ("." + out.filename().string() + ".tmp-XXXXXX")).string();
    if (!mkdtemp(pattern.data())) throw InputError(out.string(), 0, "cannot be written: its directory is not writable");
    path_ = pattern;
  }
  ~Staging() {
    std::error_code ignored;  // nothing to do about a temporary that will not go
    if (!kept_) fs::remove_all(path_, ignored);
  }
  Staging(const Staging&) = delete;
  Staging& operator=(const Staging&) = delete;
  const fs::path& path() const { return path_; }
  void keep() { kept_ = true; }

 private:
  fs::path path_;
  bool kept_ = false;
};

}  // namespace

void writeHtmlReport(const std::vector<std::string>& dirs, const std::vector<batch::ReportRow>& rows, const fs::path& out_arg) {
  fs::path out = fs::absolute(out_arg).lexically_normal();
  if (!out.has_filename()) out = out.parent_path();  // "OUT/"
  // A page may replace an earlier page, never anything else.
  if (fs::exists(out) && !(fs::is_directory(out) && (fs::is_empty(out) || fs::exists(out / "index.html"))))
    throw InputError(out.string(), 0, "exists and is not a report page; choose another --html directory");
  fs::create_directories(out.parent_path());

  Staging staging(out);
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Herbert: experiments</title>\n"
      "<style>body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em}"
      "table{border-collapse:collapse}th,td{border:1px solid #bbb;padding:3px 8px}td.n{text-align:right}"
      "figure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}figcaption{color:#444;font-size:90%}"
      ".note{color:#666}</style>\n</head>\n<body>\n<h1>Herbert: experiments</h1>\n"
      "<p>Each batch's success rate and Wilson 95% interval beside the report's figure (AI-TR 1151); trial k runs "
      "seed S + k.</p>\n" +
      tableHtml(rows);
  for (std::size_t i = 0; i < dirs.size(); ++i)
    html += batchSection(readBatch(dirs[i]), rows[i].scenario, staging.path(), "batch-" + std::to_string(i));
  html += "</body>\n</html>\n";
  {
    std::ofstream page(staging.path() / "index.html", std::ios::binary);
    page << html;
    page.close();
    if (!page) throw std::runtime_error((staging.path() / "index.html").string() + ": cannot be written");
  }
  // mkdtemp made it private; a page is for anyone to open.
  fs::permissions(staging.path(), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                      fs::perms::others_read | fs::perms::others_exec);
  if (fs::exists(out)) {
    // Swap the earlier page out and the new one in, then drop the earlier one.
    Staging earlier(out);
    fs::rename(out, earlier.path());
    std::error_code failed;
    fs::rename(staging.path(), out, failed);
    if (failed) {
      fs::rename(earlier.path(), out);
      throw fs::filesystem_error("cannot put the page in place", staging.path(), out, failed);
    }
  } else {
    fs::rename(staging.path(), out);
  }
  staging.keep();
}

}  // namespace herbert::cli
