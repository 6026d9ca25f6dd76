// `herbert report DIR --html OUT`, through the built binary: the page holds the table, the
// batch's figures and videos of its failed trials, and headless Chromium loads them all; bad
// input exits 2 and leaves nothing behind.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "tests/cli/scratch_dir.hpp"
#include "tests/report/report_support.hpp"

namespace herbert {
namespace {

namespace fs = std::filesystem;
using test_support::runHerbert;
using test_support::ScratchDir;

/// Added to a copy of the page beside it (so its relative links hold): once every video has its
/// metadata or an error, the media's state goes into <pre id="media-check"> as JSON, which
/// Chromium's --dump-dom prints.
constexpr const char* kCheckScript = R"(<script>
window.addEventListener('load', () => {
  const videos = [...document.querySelectorAll('video')];
  const settled = videos.map(v => v.readyState >= 1 || v.error ? Promise.resolve() : new Promise(done => {
    v.addEventListener('loadedmetadata', done);
    v.addEventListener('error', done);
  }));
  Promise.all(settled).then(() => {
    const pre = document.createElement('pre');
    pre.id = 'media-check';
    pre.textContent = JSON.stringify({
      rows: document.querySelectorAll('#experiments tbody tr').length,
      images: [...document.images].map(i => ({src: i.getAttribute('src'), width: i.naturalWidth})),
      videos: videos.map(v => ({src: v.getAttribute('src'), ready: v.readyState, duration: v.duration,
                                width: v.videoWidth, error: v.error ? v.error.code : 0}))});
    document.body.appendChild(pre);
  });
});
</script>
)";

/// Chromium's view of `page`'s media, as kCheckScript records it.
nlohmann::json mediaSeenByChromium(const fs::path& page, const ScratchDir& scratch) {
  std::string html = test_support::readFile(page);
  const std::size_t body_end = html.rfind("</body>");
  EXPECT_NE(body_end, std::string::npos);
  html.insert(body_end, kCheckScript);
  const fs::path check = page.parent_path() / "media-check.html";
  std::ofstream(check, std::ios::binary) << html;
  // CI runs as root, which Chromium's sandbox refuses; the virtual time budget lets the page's
  // loads and timers finish before the DOM is dumped.
  const auto run = test_support::runShell(
      "chromium --headless --no-sandbox --disable-gpu --mute-audio --user-data-dir=" +
      test_support::shellQuoted((scratch / "chromium-profile").string()) + " --virtual-time-budget=20000 --dump-dom " +
      test_support::shellQuoted("file://" + check.string()));
  EXPECT_EQ(run.status, 0) << run.err;
  const std::size_t open = run.out.find("<pre id=\"media-check\">"), close = run.out.find("</pre>", open);
  if (open == std::string::npos || close == std::string::npos) {
    ADD_FAILURE() << "no media check in Chromium's DOM:\n" << run.out.substr(0, 2000) << run.err.substr(0, 2000);
    return {};
  }
  const std::size_t start = open + std::string("<pre id=\"media-check\">").size();
  std::string json = run.out.substr(start, close - start);
  for (std::size_t at; (at = json.find("&quot;")) != std::string::npos;) json.replace(at, 6, "\"");
  return nlohmann::json::parse(json);
}

TEST(ReportHtml, ThePageLoadsInHeadlessChromium) {
  ScratchDir dir;
  const auto batch = test_support::reachBatch(dir / "batch");
  ASSERT_EQ(batch.status, 0) << batch.err;
  const auto started = std::chrono::steady_clock::now();
  const auto report = runHerbert({"report", (dir / "batch").string(), "--html", (dir / "page").string()});
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ASSERT_EQ(report.status, 0) << report.err;
  std::cout << "report --html of " << test_support::kReachTrials << " trials: " << build_s << " s wall\n";

  // The failures are the trials whose row says so; up to 3 are filmed (report_html.hpp).
  const auto csv = runHerbert({"report", (dir / "batch").string(), "--csv"});
  ASSERT_EQ(csv.status, 0) << csv.err;
  const std::string row = csv.out.substr(csv.out.find('\n') + 1);
  const int successes = std::stoi(row.substr(row.find(',', row.find(',') + 1) + 1));
  const int filmed = std::min(test_support::kReachTrials - successes, 3);
  ASSERT_GT(filmed, 0) << "the batch should hold failures to film:\n" << csv.out;

  // Only the batch and the page are left: no temporary beside the page.
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"batch", "page"}));
  const fs::path page = dir / "page/index.html";
  ASSERT_TRUE(fs::exists(page));
  const nlohmann::json seen = mediaSeenByChromium(page, dir);
  ASSERT_FALSE(seen.is_null());
  EXPECT_EQ(seen["rows"], 1);  // one batch, one row of the experiment table
  // The batch's four figures: fingertip, base and centering paths, the control timeline.
  ASSERT_EQ(seen["images"].size(), 4u) << seen.dump();
  for (const auto& image : seen["images"]) EXPECT_GT(image["width"].get<int>(), 0) << image.dump();
  ASSERT_EQ(seen["videos"].size(), static_cast<std::size_t>(filmed)) << seen.dump();
  for (const auto& video : seen["videos"]) {
    EXPECT_EQ(video["error"], 0) << video.dump();
    EXPECT_GE(video["ready"].get<int>(), 1) << video.dump();  // HAVE_METADATA: Chromium decoded its header
    EXPECT_EQ(video["width"], 640) << video.dump();
    // A failure here runs the whole 2 s (stop_on_success: false): 60 frames at 30 per second.
    EXPECT_NEAR(video["duration"].get<double>(), 2.0, 1.0 / 30 + 1e-6) << video.dump();
  }

  // A second page replaces the first whole: the check page added to the first is gone.
  ASSERT_EQ(runHerbert({"report", (dir / "batch").string(), "--html", (dir / "page").string()}).status, 0);
  EXPECT_TRUE(fs::exists(page));
  EXPECT_FALSE(fs::exists(dir / "page/media-check.html"));
  std::set<std::string> after;
  for (const auto& e : fs::directory_iterator(dir.path())) after.insert(e.path().filename().string());
  EXPECT_EQ(after, (std::set<std::string>{"batch", "chromium-profile", "page"}));
}

TEST(ReportHtml, BadInputExits2AndWritesNothing) {
  ScratchDir dir;
  // A directory that holds no batch: the table cannot be made.
  const auto none = runHerbert({"report", dir.path().string(), "--html", (dir / "page").string()});
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("results.sqlite: no such file"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(dir / "page"));

  // An OUT that is something other than a page is left alone.
  ASSERT_EQ(runHerbert({"batch", "tests/data/batch/coin.yaml", "--trials", "1", "--out", (dir / "coin").string()}).status, 0);
  const std::string notes = dir.write("notes.txt", "mine\n");
  const auto clash = runHerbert({"report", (dir / "coin").string(), "--html", notes});
  EXPECT_EQ(clash.status, 2);
  EXPECT_NE(clash.err.find("is not a report page"), std::string::npos) << clash.err;
  EXPECT_EQ(test_support::readFile(notes), "mine\n");
  for (const auto& e : fs::directory_iterator(dir.path())) EXPECT_FALSE(e.path().filename().string().starts_with(".")) << e.path();
}

}  // namespace
}  // namespace herbert
