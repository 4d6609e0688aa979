// The live loop on the simulator and on recordings: every decision reaches the links, the
// watchdog and a link's hold stop the robot, and `process` of a recording reproduces every live
// decision frame for frame.
#include "app/live/live_loop.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "app/dataset/live_inputs.hpp"
#include "app/live/replay_source.hpp"
#include "app/live/sim_source.hpp"
#include "app/run/process_dataset.hpp"
#include "config/scenario.hpp"
#include "tests/live/live_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::live {
namespace {

using perception::SafetyState;
namespace fs = std::filesystem;

struct LiveRun {
  LiveResult result;
  std::vector<Decision> decisions;
};

/// Runs the monitor live on a scenario at full speed, recording to dir/rec.
LiveRun runSim(
    const std::string& scenario, double duration, const fs::path& dir,
    std::function<std::string(double)> hold = [](double) { return std::string(); }) {
  const fs::path file = test::sourcePath("datasets/scenarios/" + scenario);
  const config::CellConfig cell = config::loadScenario(file).cell;
  MonitorClock clock;
  SimSource source(file, cell, /*paced=*/false, clock);
  std::vector<std::unique_ptr<RobotLink>> links;
  links.push_back(std::make_unique<test::ScriptedLink>(std::move(hold)));
  auto* link = static_cast<test::ScriptedLink*>(links.back().get());
  LiveOptions o;
  o.record = dir / "rec";
  o.out = dir / "rec" / "decisions";
  o.duration = duration;
  o.progress = false;
  LiveRun run;
  run.result = LiveLoop(cell, source, links, clock, o).run();
  run.decisions = link->decisions;
  EXPECT_TRUE(link->closed);
  return run;
}

/// `cellguard process` of the recording, into dir/processed.
void processRecording(const fs::path& dir) {
  run::ProcessOptions p;
  p.runner.out = dir / "processed";
  p.runner.video = false;
  p.runner.progress = false;
  run::processDataset(dir / "rec", p);
}

void expectReproduced(const fs::path& dir) {
  const auto live = test::decisionRows(dir / "rec" / "decisions" / "frames.csv");
  const auto offline = test::decisionRows(dir / "processed" / "frames.csv");
  ASSERT_EQ(live.size(), offline.size());
  for (size_t k = 0; k < live.size(); ++k) ASSERT_EQ(live[k], offline[k]) << "row " << k;
  EXPECT_EQ(test::lines(dir / "rec" / "decisions" / "events.jsonl"),
            test::lines(dir / "processed" / "events.jsonl"));
}

// faults.yaml's first 13 s: 0.5 s of dropped frames at 3 s (the watchdog ticks between
// frames), frozen frames at 6 s, a blind patch at 9 s, joint readings stopping at 12 s.
TEST(LiveLoop, RecordingReproducesEveryDecisionThroughCameraAndJointFaults) {
  const fs::path dir = test::freshDir("faults");
  const LiveRun run = runSim("faults.yaml", 13.0, dir);
  EXPECT_EQ(run.result.stop_reason, "--duration reached");
  EXPECT_GE(run.result.summary.frames, 13 * 30 - 20);

  // Decisions kept flowing while the camera was silent: the heartbeat a controller watches.
  int during_gap = 0;
  for (size_t k = 0; k < run.decisions.size(); ++k) {
    if (k > 0) {
      ASSERT_GT(run.decisions[k].seq, run.decisions[k - 1].seq);
    }
    const Decision& d = run.decisions[k];
    if (d.time > 3.05 && d.time < 3.45) ++during_gap;
    // Each decision names the frame it is about and that frame's time: a frame's own decision
    // its time, a tick the latest frame before it (older by the gap while frames are dropped).
    if (k > 0 && d.frame_time >= 0) {
      EXPECT_GE(d.frame, run.decisions[k - 1].frame);
      EXPECT_GE(d.frame_time, run.decisions[k - 1].frame_time);
      EXPECT_LE(d.frame_time, d.time);
    }
    if (d.time > 3.3 && d.time < 3.45) {
      EXPECT_GE(d.frame_time, 0.0);
      EXPECT_GT(d.time - d.frame_time, 0.2) << "a tick in the gap names a frame from before it";
    }
    if (d.may_move) {
      EXPECT_EQ(d.state, SafetyState::kRun);
    }
  }
  EXPECT_GE(during_gap, 8) << "no heartbeat while frames were dropped";
  int ticks = 0;
  for (const auto& in : dataset::readLiveInputs(dir / "rec" / "live_inputs.csv"))
    ticks += in.kind == dataset::LiveInput::Kind::kTick ? 1 : 0;
  EXPECT_GE(ticks, 10);

  processRecording(dir);
  expectReproduced(dir);
}

// buttons.yaml: ENABLE+GO at 8 s starts the robot; a link then holds (a controller out of
// NORMAL) from 9.5 to 10.5 s. The robot stops at once and stays stopped after the hold clears:
// only ENABLE+GO resumes (the next one comes at 29 s).
TEST(LiveLoop, LinkHoldStopsTheRobotAndItStaysStoppedAfterwards) {
  const fs::path dir = test::freshDir("hold");
  const LiveRun run = runSim("buttons.yaml", 13.0, dir, [](double t) {
    return t >= 9.5 && t < 10.5 ? std::string("test: safety_mode PROTECTIVE_STOP") : "";
  });
  bool ran = false;
  for (const Decision& d : run.decisions) {
    if (d.time > 8.8 && d.time < 9.4) ran = ran || d.may_move;
    if (d.time >= 9.5 + 0.04) {
      EXPECT_FALSE(d.may_move) << "at t = " << d.time;
      EXPECT_NE(d.state, SafetyState::kRun) << "at t = " << d.time;
    }
  }
  EXPECT_TRUE(ran) << "ENABLE+GO at 8 s did not start the robot";
  int stops = 0;
  for (const auto& in : dataset::readLiveInputs(dir / "rec" / "live_inputs.csv"))
    stops += in.kind == dataset::LiveInput::Kind::kCommand ? 1 : 0;
  EXPECT_EQ(stops, 1);

  processRecording(dir);
  expectReproduced(dir);
}

/// The simulator, with the camera unplugged for a while: frames in [from, to) of simulated time
/// are swallowed and the source says kDisconnected instead.
class UnpluggedSim : public FrameSource {
 public:
  UnpluggedSim(SimSource& inner, double from, double to) : inner_(inner), from_(from), to_(to) {}
  SourceStatus next(double deadline, perception::DepthFrame& frame,
                    std::vector<perception::RobotState>& joints) override {
    const SourceStatus s = inner_.next(deadline, frame, joints);
    if (s == SourceStatus::kFrame && frame.timestamp >= from_ && frame.timestamp < to_)
      return SourceStatus::kDisconnected;
    return s;
  }
  void decided(bool may_move) override { inner_.decided(may_move); }
  bool robotObeys() const override { return inner_.robotObeys(); }
  bool unpaced() const override { return inner_.unpaced(); }
  bool timestampIsArrival() const override { return false; }
  LinkHealth health() const override {
    LinkHealth h = inner_.health();
    h.name = "unplugged sim";
    return h;
  }

 private:
  SimSource& inner_;
  double from_, to_;
};

// buttons.yaml again: the robot runs from 8 s; the camera is unplugged from 9.5 to 10 s. The
// state is FAULT while it is away (and logged), and STOP once it is back: only ENABLE+GO
// restarts the robot. The recording reproduces it, fault events included.
TEST(LiveLoop, AnUnpluggedCameraIsAFaultAndTheRobotStaysStoppedAfterwards) {
  const fs::path dir = test::freshDir("unplugged");
  const fs::path file = test::sourcePath("datasets/scenarios/buttons.yaml");
  const config::CellConfig cell = config::loadScenario(file).cell;
  MonitorClock clock;
  SimSource sim(file, cell, /*paced=*/false, clock);
  UnpluggedSim source(sim, 9.5, 10.0);
  std::vector<std::unique_ptr<RobotLink>> links;
  links.push_back(std::make_unique<test::ScriptedLink>([](double) { return std::string(); }));
  auto* link = static_cast<test::ScriptedLink*>(links.back().get());
  LiveOptions o;
  o.record = dir / "rec";
  o.out = dir / "rec" / "decisions";
  o.duration = 12.0;
  o.progress = false;
  LiveLoop(cell, source, links, clock, o).run();
  bool ran = false, faulted = false;
  for (const Decision& d : link->decisions) {
    if (d.time > 8.8 && d.time < 9.4) ran = ran || d.may_move;
    if (d.time >= 9.5) {
      EXPECT_FALSE(d.may_move) << "at t = " << d.time;
    }
    faulted = faulted || d.state == SafetyState::kFault;
    if (d.time >= 10.05) {
      EXPECT_EQ(d.state, SafetyState::kStop) << "at t = " << d.time;
    }
  }
  EXPECT_TRUE(ran);
  EXPECT_TRUE(faulted);
  int faults = 0;
  for (const std::string& line : test::lines(dir / "rec" / "decisions" / "events.jsonl"))
    faults += line.find("\"kind\":\"fault\"") != std::string::npos &&
                      line.find("camera lost: unplugged sim") != std::string::npos
                  ? 1
                  : 0;
  EXPECT_EQ(faults, 1);
  processRecording(dir);
  expectReproduced(dir);
}

// A recording replayed paced takes its recorded time, and live again reproduces its decisions.
TEST(LiveLoop, PacedReplayKeepsTheRecordedRate) {
  const fs::path dir = test::freshDir("paced");
  runSim("empty_cell.yaml", 2.0, dir);
  const config::CellConfig cell = config::loadCellConfig(dir / "rec" / "cell.yaml");
  MonitorClock clock;
  ReplaySource source(dir / "rec", cell, /*paced=*/true, clock);
  std::vector<std::unique_ptr<RobotLink>> links;
  LiveOptions o;
  o.out = dir / "replayed";
  o.progress = false;
  const auto start = std::chrono::steady_clock::now();
  const LiveResult r = LiveLoop(cell, source, links, clock, o).run();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.stop_reason, "the source ended");
  EXPECT_EQ(r.summary.frames, 60);
  EXPECT_GT(wall, 1.8);  // 60 frames at 30 Hz: the last one 1.97 s after the first
  EXPECT_LT(wall, 4.0);
}

}  // namespace
}  // namespace cellguard::live
