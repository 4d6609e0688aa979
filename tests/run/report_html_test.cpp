#include "app/run/report_html.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "app/run/evaluation_index.hpp"
#include "app/run/report_assets.hpp"
#include "app/run/report_data.hpp"
#include "tests/run/run_support.hpp"

namespace cellguard::run {
namespace {

namespace fs = std::filesystem;
using perception::SafetyState;

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// `n` frames at 30 Hz: HALT for the first 30, RUN after, a cluster approaching from 1 m.
std::vector<FrameRecord> records(size_t n) {
  std::vector<FrameRecord> r(n);
  for (size_t k = 0; k < n; ++k) {
    r[k].index = k;
    r[k].timestamp = static_cast<double>(k) / 30.0;
    r[k].evaluated = k >= 30;
    r[k].state = k < 30 ? SafetyState::kHalt : SafetyState::kRun;
    r[k].min_distance = k % 2 ? INFINITY : 1.0 - 0.0001 * static_cast<double>(k % 1000);
    r[k].times.total = 1234.5678;  // µs
  }
  return r;
}

/// The page without its <script> elements: what a reader sees as text (and markup).
std::string withoutScripts(std::string html) {
  for (size_t k = html.find("<script>"); k != std::string::npos; k = html.find("<script>", k)) {
    const size_t end = html.find("</script>", k);
    if (end == std::string::npos) break;
    html.erase(k, end + 9 - k);
  }
  return html;
}

TEST(ReportHtmlTest, AssetsAreEmbedded) {
  EXPECT_GT(reportAsset("uPlot.iife.min.js").size(), 40000u);
  EXPECT_NE(reportAsset("uPlot.min.css").find(".uplot"), std::string::npos);
  EXPECT_NE(reportAsset("charts.js").find("cellguardCharts"), std::string::npos);
  EXPECT_NE(reportAsset("report.js").find("CELLGUARD_REPORT"), std::string::npos);
  EXPECT_FALSE(reportAsset("report.css").empty());
  EXPECT_TRUE(reportAsset("missing.js").empty());
}

TEST(ReportHtmlTest, PageIsSelfContainedWithVerdictFiguresEventsAndVideo) {
  const fs::path dir = test::freshDir("report_html");
  RunSummary s;
  s.name = "unit <run>";
  s.frames = 300;
  s.duration_s = 10.0;
  s.halts = 1;
  s.halt_time_s = 1.0 / 3.0;
  s.timing_ms = {1.23456789, 2.5, 3.75};
  s.truth = TruthMetrics{};
  s.truth->intrusions = 1;
  s.truth->missed_intrusions = 1;
  s.truth->missed_at = {150};
  const std::vector<ReportEvent> events = {
      {40, 40 / 30.0, "halt", "first halt: change in danger zone", "keyframes/000040.png", 0.4},
      {90, 3.0, "press", "button: ENABLE", "", NAN}};
  ReportContext c;
  c.cell = "cell";
  c.source = "a/../scenario.yaml";
  c.video = "overlay.mp4";
  c.video_mime = "video/mp4";
  writeReport(dir / "report.html", s, records(300), events, c);
  const std::string html = readAll(dir / "report.html");
  const std::string visible = withoutScripts(html);
  EXPECT_NE(visible.find("NOT SAFE: 1 missed intrusion at 5.00 s"), std::string::npos);
  EXPECT_NE(visible.find("unit &lt;run&gt;"), std::string::npos);
  EXPECT_NE(visible.find("scenario.yaml"), std::string::npos);
  EXPECT_EQ(visible.find("a/../"), std::string::npos);
  EXPECT_EQ(visible.find("{\""), std::string::npos);  // no JSON outside the data script
  EXPECT_FALSE(std::regex_search(visible, std::regex(">[^<]*\\d\\.\\d{5,}")));
  EXPECT_NE(visible.find("median 1.23 ms"), std::string::npos);
  EXPECT_EQ(visible.find("http"), std::string::npos);  // nothing from the network
  EXPECT_NE(visible.find("<video id='overlay-video'"), std::string::npos);
  EXPECT_NE(visible.find("<source src='overlay.mp4' type='video/mp4'>"), std::string::npos);
  EXPECT_NE(visible.find("data-kind='halt'"), std::string::npos);
  EXPECT_NE(visible.find("data-video='0.400'"), std::string::npos);
  EXPECT_NE(visible.find("src='keyframes/000040.png'"), std::string::npos);
  EXPECT_NE(visible.find("data-filter='press'>press (1)"), std::string::npos);
  EXPECT_NE(html.find(std::string(reportAsset("charts.js"))), std::string::npos);
  EXPECT_EQ(html.find("</script>", html.find("window.CELLGUARD_REPORT")),
            html.find(";</script>", html.find("window.CELLGUARD_REPORT")) + 1);
}

TEST(ReportHtmlTest, WithoutVideoTheNoteSaysWhy) {
  const fs::path dir = test::freshDir("report_novideo");
  RunSummary s;
  ReportContext c;
  c.video_note = "the FFmpeg backend in this build can write neither";
  writeReport(dir / "report.html", s, records(10), {}, c);
  const std::string html = readAll(dir / "report.html");
  EXPECT_EQ(html.find("<video"), std::string::npos);
  EXPECT_NE(html.find(c.video_note), std::string::npos);
  EXPECT_NE(html.find("No truth to judge safety against"), std::string::npos);
}

TEST(ReportHtmlTest, DataIsDecimatedKeepingTheClosestDistanceAndLongestTime) {
  std::vector<FrameRecord> r = records(20000);
  r[12345].min_distance = 0.0123;
  r[777].times.total = 25000.0;
  ReportContext c;
  const nlohmann::json d = reportData(r, {}, c, 3000);
  ASSERT_EQ(d["distance"]["t"].size(), 3000u);
  ASSERT_EQ(d["timing"]["ms"].size(), 3000u);
  double closest = 10, longest = 0;
  for (const auto& v : d["distance"]["d"]) {
    if (!v.is_null()) closest = std::min(closest, v.get<double>());
  }
  for (const auto& v : d["timing"]["ms"]) {
    if (!v.is_null()) longest = std::max(longest, v.get<double>());
  }
  EXPECT_DOUBLE_EQ(closest, 0.0123);
  EXPECT_DOUBLE_EQ(longest, 25.0);
  // The state at each change only: HALT at 0, RUN from frame 30.
  EXPECT_EQ(d["state"]["s"], nlohmann::json({1, 0}));
  EXPECT_EQ(d["state"]["t"], nlohmann::json({0.0, 1.0}));
  EXPECT_EQ(d["state_names"][0], "RUN");
  EXPECT_TRUE(d["latency"].is_null());    // offline
  EXPECT_TRUE(d["video_map"].is_null());  // no video
  c.video = "overlay.mp4";
  c.video_anchors = {{0.5, 0.0}, {12.25, 11.5}};
  const nlohmann::json m = reportData(records(10), {}, c, 3000)["video_map"];
  EXPECT_EQ(m["t"], nlohmann::json({0.5, 12.25}));
  EXPECT_EQ(m["v"], nlohmann::json({0.0, 11.5}));
  // Short runs keep every frame; 4 decimals at most.
  const nlohmann::json small = reportData(records(100), {}, c, 3000);
  EXPECT_EQ(small["timing"]["ms"].size(), 100u);
  EXPECT_DOUBLE_EQ(small["timing"]["ms"][40].get<double>(), 1.2346);
}

TEST(ReportHtmlTest, LiveRunsGetTheLatencyChart) {
  std::vector<FrameRecord> r = records(50);
  for (FrameRecord& f : r) f.latency_ms = 0.75;
  ReportContext c;
  const nlohmann::json d = reportData(r, {}, c, 3000);
  ASSERT_TRUE(d["latency"].is_object());
  EXPECT_EQ(d["latency"]["ms"].size(), 50u);
  RunSummary s;
  s.latency_ms = Stats{0.75, 0.9, 1.0};
  const fs::path dir = test::freshDir("report_live");
  writeReport(dir / "report.html", s, r, {}, c);
  const std::string html = readAll(dir / "report.html");
  EXPECT_NE(html.find("id='chart-latency'"), std::string::npos);
  EXPECT_NE(html.find("p50 0.750 ms, p99 0.900 ms, max 1.00 ms"), std::string::npos);
}

TEST(ReportHtmlTest, FrameTimeUsesRecordsAndExtrapolatesGaps) {
  std::vector<FrameRecord> r = records(10);
  r.erase(r.begin() + 4);  // frame 4 dropped
  EXPECT_DOUBLE_EQ(frameTime(r, 3, 1.0 / 30), 0.1);
  EXPECT_NEAR(frameTime(r, 4, 1.0 / 30), 4.0 / 30, 1e-12);
  EXPECT_NEAR(frameTime(r, 20, 1.0 / 30), 20.0 / 30, 1e-12);
  EXPECT_DOUBLE_EQ(frameTime({}, 30, 0.1), 3.0);
}

TEST(ReportHtmlTest, EvaluationIndexLinksEveryScenarioWithItsVerdict) {
  const fs::path dir = test::freshDir("eval_index");
  RunSummary safe, unsafe;
  safe.truth = TruthMetrics{};
  safe.truth->intrusions = 2;
  unsafe.truth = TruthMetrics{};
  unsafe.truth->intrusions = 2;
  unsafe.truth->contacts = 1;
  unsafe.truth->contact_at = {30};
  unsafe.frames = 300;
  unsafe.duration_s = 10;
  writeEvaluationIndex(dir / "index.html",
                       {{"intrusions", "open_loop", safe}, {"approaches", "closed_loop", unsafe}});
  const std::string html = readAll(dir / "index.html");
  EXPECT_NE(html.find("<a href='intrusions/report.html'>intrusions</a>"), std::string::npos);
  EXPECT_NE(html.find("<a href='approaches/report.html'>approaches</a>"), std::string::npos);
  EXPECT_NE(html.find("NOT SAFE: 1 of 2 scenarios (approaches)."), std::string::npos);
  EXPECT_NE(html.find("Safe: 2 of 2 intrusions halted"), std::string::npos);
  EXPECT_NE(html.find("NOT SAFE: 1 contact with the moving robot at 1.00 s"), std::string::npos);
}

}  // namespace
}  // namespace cellguard::run
