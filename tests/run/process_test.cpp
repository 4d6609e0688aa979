#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "app/run/overlay.hpp"
#include "app/run/process_dataset.hpp"
#include "app/run/scenario_run.hpp"
#include "config/config_error.hpp"
#include "tests/run/run_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::run {
namespace {

namespace fs = std::filesystem;

nlohmann::json readJson(const fs::path& p) { return nlohmann::json::parse(std::ifstream(p)); }

ProcessOptions quiet(const fs::path& out) {
  ProcessOptions o;
  o.runner.out = out;
  o.runner.video = false;
  o.runner.progress = false;
  return o;
}

// intrusions.yaml: the first reach (2.0 m/s, after the start-up ENABLE+GO) enters the danger
// zone at t = 4.87 s with the robot standing still.
TEST(ProcessTest, SimulatedIntrusionIsHaltedWithinOneFrame) {
  const fs::path data = test::simulateDataset("intrusions", 6.0, test::freshDir("intr_data"));
  const fs::path out = test::freshDir("intr_out");
  const RunSummary s = processDataset(data, quiet(out));
  EXPECT_EQ(s.frames, 180);
  ASSERT_TRUE(s.truth.has_value());
  EXPECT_GE(s.truth->intrusions, 1);
  EXPECT_EQ(s.truth->missed_intrusions, 0);
  ASSERT_TRUE(s.truth->delay_max.has_value());
  EXPECT_LE(*s.truth->delay_max, 1.0);
  const nlohmann::json j = readJson(out / "summary.json");
  for (const char* key : {"frames", "duration_s", "halts", "halt_time_s", "confirm_requests",
                          "button_presses", "faults", "timing_ms"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["frames"], 180);
  EXPECT_NEAR(j["duration_s"].get<double>(), 6.0, 1e-6);
  EXPECT_GT(j["timing_ms"]["median"].get<double>(), 0.0);
  EXPECT_TRUE(j["truth"].contains("detection_delay_frames"));
  EXPECT_TRUE(j["truth"].contains("false_halts_per_min"));
  EXPECT_TRUE(j["truth"].contains("idle_fraction"));
  EXPECT_EQ(test::readLines(out / "frames.csv").size(), 181u);
  EXPECT_TRUE(fs::exists(out / "background.bt"));
  EXPECT_TRUE(fs::exists(out / "report.html"));
}

TEST(ProcessTest, EmptyCellHasNoFalseHalts) {
  // 20 s of the robot working alone: learning, leaving its rest pose (revealing what the arm hid
  // while learning), picking the motor frame off its fixture, carrying it and setting it down
  // over the table's edge. Not one frame may halt, for any reason.
  const fs::path data = test::simulateDataset("empty_cell", 20.0, test::freshDir("empty_data"));
  const fs::path out = test::freshDir("empty_out");
  const RunSummary s = processDataset(data, quiet(out));
  ASSERT_TRUE(s.truth.has_value());
  EXPECT_EQ(s.truth->intrusions, 0);
  EXPECT_EQ(s.truth->false_halts, 0);
  EXPECT_EQ(s.faults, 0);
  const std::vector<std::string> rows = test::readLines(out / "frames.csv");
  ASSERT_EQ(rows.size(), 601u);
  int halting = 0, evaluated = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    halting += rows[i].find(",halt,") != std::string::npos ? 1 : 0;
    evaluated += rows[i].find(",clear,") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(halting, 0);
  EXPECT_GT(evaluated, 500);  // all but the learning frames were judged clear
  // Nobody presses ENABLE+GO: the monitor never leaves its start-up HALT.
  EXPECT_DOUBLE_EQ(s.idle_fraction, 1.0);
}

TEST(ProcessTest, CloudsGiveTheSameDecisionsAsDepthImages) {
  const fs::path data =
      test::simulateDataset("intrusions", 5.5, test::freshDir("cloud_data"), /*clouds=*/true);
  ProcessOptions a = quiet(test::freshDir("cloud_out_png"));
  ProcessOptions b = quiet(test::freshDir("cloud_out_pcd"));
  b.list.clouds = true;
  const RunSummary sa = processDataset(data, a);
  const RunSummary sb = processDataset(data, b);
  EXPECT_EQ(sa.frames, sb.frames);
  EXPECT_EQ(sa.halts, sb.halts);
  EXPECT_EQ(sa.truth->missed_intrusions, sb.truth->missed_intrusions);
  EXPECT_EQ(sa.truth->delay_max, sb.truth->delay_max);
}

TEST(ProcessTest, SetOverridesTheCellConfig) {
  const fs::path data = test::simulateDataset("empty_cell", 1.5, test::freshDir("set_data"));
  ProcessOptions o = quiet(test::freshDir("set_out"));
  o.sets = {"zones.danger_margin=-1"};
  EXPECT_THROW(processDataset(data, o), std::exception);
}

// The zone is sized, not guessed: a zone smaller than the required separation is refused unless
// overridden.
TEST(ProcessTest, UndersizedZoneIsRefusedUnlessAllowed) {
  const fs::path data = test::simulateDataset("empty_cell", 1.5, test::freshDir("sized_data"));
  ProcessOptions o = quiet(test::freshDir("sized_out"));
  o.sets = {"zones.danger_margin=0.25"};
  try {
    processDataset(data, o);
    ADD_FAILURE() << "an undersized zone was run";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.keyPath(), "zones.danger_margin");
    EXPECT_NE(std::string(e.what()).find("short by 0.45 m"), std::string::npos) << e.what();
  }
  o.allow_undersized = true;
  EXPECT_GT(processDataset(data, o).frames, 0);
}

TEST(ProcessTest, LearntBackgroundCanBeLoadedBack) {
  const fs::path data = test::simulateDataset("empty_cell", 1.5, test::freshDir("bg_data"));
  const fs::path first = test::freshDir("bg_out1");
  processDataset(data, quiet(first));
  ProcessOptions o = quiet(test::freshDir("bg_out2"));
  o.background = first / "background.bt";
  const RunSummary s = processDataset(data, o);
  // With a background nothing is learnt: every frame is evaluated.
  EXPECT_EQ(s.evaluated, s.frames);
}

TEST(ProcessTest, EventsAreOnDiskBeforeTheNextFrame) {
  const fs::path out = test::freshDir("events_out");
  size_t expected = 0;
  int checked = 0;
  ScenarioRunOptions o;
  o.duration = 4.0;
  o.runner.out = out;
  o.runner.video = false;
  o.runner.progress = false;
  o.runner.on_frame = [&](const perception::FrameResult& r) {
    expected += r.events.size();
    EXPECT_EQ(test::readLines(out / "events.jsonl").size(), expected) << "frame " << r.frame;
    ++checked;
  };
  const ScenarioResult res = runScenario(test::sourcePath("datasets/scenarios/intrusions.yaml"), o);
  EXPECT_EQ(checked, 120);
  EXPECT_GT(expected, 0u);
  EXPECT_EQ(res.summary.frames, 120);
}

TEST(ProcessTest, ClosedLoopDemoWritesReportAndKeyFrames) {
  const fs::path out = test::freshDir("demo_out");
  ScenarioRunOptions o;
  o.duration = 2.0;
  o.closed_loop = true;
  o.runner.out = out;
  o.runner.progress = false;
  o.runner.frame_pngs = true;
  const ScenarioResult r =
      runScenario(test::sourcePath("datasets/scenarios/engine_assembly.yaml"), o);
  EXPECT_EQ(r.mode, "closed_loop");
  EXPECT_EQ(r.summary.frames, 60);
  std::ifstream html(out / "report.html");
  const std::string text((std::istreambuf_iterator<char>(html)), {});
  EXPECT_NE(text.find("id='verdict'"), std::string::npos);
  EXPECT_NE(text.find("id='chart-distance'"), std::string::npos);
  EXPECT_NE(text.find("window.CELLGUARD_REPORT"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "frames" / "000059.png"));
  // The overlay video in the format the probe found, embedded in the page.
  const std::optional<VideoFormat> format = browserVideoFormat();
  ASSERT_TRUE(format.has_value()) << "OpenCV here writes neither MP4 (H.264) nor WebM (VP8)";
  const fs::path video = out / ("overlay" + format->extension);
  ASSERT_TRUE(fs::exists(video));
  EXPECT_GT(fs::file_size(video), 1000u);
  EXPECT_NE(text.find("<video id='overlay-video'"), std::string::npos);
  EXPECT_NE(text.find("src='overlay" + format->extension + "'"), std::string::npos);
}

}  // namespace
}  // namespace cellguard::run
