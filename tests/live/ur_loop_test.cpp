// The whole loop through the UR protocol: `cellguard monitor` on the simulator, talking RTDE to
// fake_ur (a controller stand-in on 127.0.0.1 that plays a trajectory only while the permit is
// high and the heartbeat alive). The simulator draws the arm at the joints fake_ur reports.
// Both scenarios have the operator press ENABLE+GO after learning and after every intrusion, so
// the fake robot is running when each one starts. Checked from fake_ur's log: the fake robot's
// trajectory stopped within one frame period plus the decision latency (plus the simulator's
// render time, which stands where a camera's exposure and transfer would).
// - approaches.yaml: after every HALT the monitor logged while the fake robot moved;
// - intrusions.yaml (the issue's done-when): for every intrusion in the run's truth (the
//   simulator's truth.csv in the recording), from the intrusion's first frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/dataset/dataset_reader.hpp"
#include "tests/live/live_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::test {
namespace {

namespace fs = std::filesystem;

constexpr double kPeriod = 1.0 / 30.0;  // [s] the engine cell's camera
constexpr double kRender = 0.04;        // [s] the simulator's render time, at most
constexpr double kUrCycle = 1.0 / 125;  // [s] fake_ur (CB3) reads the permit once a cycle

/// Starts fake_ur on free loopback ports; returns (rtde port, dashboard port), or {0, 0}.
std::pair<int, int> startFakeUr(const fs::path& dir, const fs::path& trajectory,
                                const std::string& extra = "") {
  const std::string cmd = std::string(CELLGUARD_FAKE_UR) +
                          " --rtde-port 0 --dashboard-port 0 --version 3.14 --duration 120" +
                          extra + " --trajectory " + trajectory.string() + " --log " +
                          (dir / "fake_ur.jsonl").string() + " > " + (dir / "ports.txt").string() +
                          " 2>&1 & echo $! > " + (dir / "fake_ur.pid").string();
  if (runCommand("sh -c '" + cmd + "'") != 0) return {0, 0};
  // It plans the scenario's robot script before it listens: seconds on a loaded machine.
  for (int i = 0; i < 300; ++i) {
    std::ifstream in(dir / "ports.txt");
    std::string line;
    int rtde = 0, dash = 0;
    if (std::getline(in, line) &&
        std::sscanf(line.c_str(), "fake_ur: rtde 127.0.0.1:%d dashboard 127.0.0.1:%d", &rtde,
                    &dash) == 2)
      return {rtde, dash};
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return {0, 0};
}

struct StateChange {
  double wall;
  bool moving;
  std::string reason;
};

/// One `cellguard monitor` run against fake_ur, read back.
struct LoopRun {
  fs::path dir;
  double offset = 0.0;                      ///< wall (unix) time - monitor time [s]
  std::vector<StateChange> changes;         ///< fake_ur's moving/stopped, in log order
  std::map<std::uint64_t, double> latency;  ///< [ms] per frame index, the live decisions'
  /// Per frame index: its time [s, monitor clock] and the state after it (frames.csv).
  std::map<std::uint64_t, std::pair<double, std::string>> frames;
  std::vector<nlohmann::json> events;  ///< decisions/events.jsonl

  /// fake_ur's latest change at or before wall time t, or nullptr.
  const StateChange* before(double wall) const {
    const StateChange* last = nullptr;
    for (const auto& c : changes)
      if (c.wall <= wall) last = &c;
    return last;
  }
  /// fake_ur's first stop after wall time t, or nullptr.
  const StateChange* stopAfter(double wall) const {
    for (const auto& c : changes)
      if (c.wall > wall && !c.moving) return &c;
    return nullptr;
  }
  int moves() const {
    int n = 0;
    for (const auto& c : changes) n += c.moving ? 1 : 0;
    return n;
  }
};

/// Runs the monitor on `sim:SCENARIO` with `--robot ur:` to fake_ur playing the scenario's
/// robot script, for `duration` s (0: the whole scenario once, however long a loaded machine
/// takes to render it), recording; fails the test (ADD_FAILURE) when it cannot.
/// `extra`: more command-line options.
LoopRun runLoop(const std::string& name, const std::string& scenario_file, double duration,
                const std::string& extra = "") {
  LoopRun run;
  run.dir = freshDir(name);
  const fs::path& dir = run.dir;
  const fs::path scenario = sourcePath(scenario_file);
  const auto [rtde, dash] = startFakeUr(dir, scenario);
  const std::string kill_fake_ur = "kill $(cat " + (dir / "fake_ur.pid").string() + ") 2>/dev/null";
  if (rtde <= 0) {
    runCommand(kill_fake_ur);
    const auto said = lines(dir / "ports.txt");
    ADD_FAILURE() << "fake_ur did not start in 30 s: " << (said.empty() ? "(nothing)" : said[0]);
    return run;
  }
  const std::string monitor =
      std::string(CELLGUARD_EXE) + " monitor " +
      sourcePath("config/cells/engine_assembly.yaml").string() +
      " --source sim:" + scenario.string() + " --robot ur:127.0.0.1:" + std::to_string(rtde) + ":" +
      std::to_string(dash) +
      (duration > 0 ? " --duration " + std::to_string(duration) : std::string()) + extra +
      " --quiet --status " + (dir / "status.json").string() + " --record " +
      (dir / "rec").string() + " 2>" + (dir / "monitor.txt").string();
  const int status = runCommand(monitor);
  runCommand(kill_fake_ur);
  if (status != 0) {
    const auto said = lines(dir / "monitor.txt");
    ADD_FAILURE() << "monitor failed: " << (said.empty() ? "(nothing)" : said.back());
    return run;
  }
  const auto last = nlohmann::json::parse(std::ifstream(dir / "status.json"));
  run.offset = last["unix_time_s"].get<double>() - last["time_s"].get<double>();
  for (const std::string& line : lines(dir / "fake_ur.jsonl")) {
    const auto e = nlohmann::json::parse(line);
    if (e["kind"] == "state" && (e["event"] == "moving" || e["event"] == "stopped"))
      run.changes.push_back(
          {e["wall"].get<double>(), e["event"] == "moving", e.value("reason", "")});
  }
  for (const std::string& row : lines(dir / "rec" / "decisions" / "frames.csv")) {
    const auto comma = row.rfind(',');
    if (row.rfind("index", 0) == 0 || comma == std::string::npos) continue;
    const std::uint64_t index = std::stoull(row);
    run.latency[index] = std::atof(row.c_str() + comma + 1);
    // index,timestamp,skipped,evaluated,state,...
    std::vector<std::string> cols;
    std::stringstream in(row);
    for (std::string col; cols.size() < 5 && std::getline(in, col, ',');) cols.push_back(col);
    if (cols.size() == 5) run.frames[index] = {std::atof(cols[1].c_str()), cols[4]};
  }
  for (const std::string& line : lines(dir / "rec" / "decisions" / "events.jsonl"))
    run.events.push_back(nlohmann::json::parse(line));
  return run;
}

TEST(UrLoop, EveryHaltStopsTheFakeControllersTrajectoryWithinAFramePeriod) {
  const LoopRun run = runLoop("ur_loop", "datasets/scenarios/approaches.yaml", 40.0);
  ASSERT_FALSE(HasFailure());
  int checked = 0;
  for (const auto& e : run.events) {
    if (e["kind"] != "halt") continue;
    const double t = e["time"].get<double>() + run.offset;  // the frame's capture, wall clock
    const StateChange* before = run.before(t);
    if (!before || !before->moving) continue;  // fake_ur was not moving then
    const StateChange* stop = run.stopAfter(t);
    ASSERT_NE(stop, nullptr) << "fake_ur kept moving after the HALT at " << e["time"];
    // A watchdog HALT comes from a tick, not a frame: the simulator renders on the loop's
    // thread (a camera would not), so a late frame delays the tick by up to its render time.
    const bool watchdog = e["reason"].get<std::string>().rfind("watchdog", 0) == 0;
    const double ms = watchdog ? 0.0 : run.latency.at(e["frame"].get<std::uint64_t>());
    EXPECT_LE(stop->wall - t, kPeriod + ms / 1000.0 + (watchdog ? 2 * kRender : kRender))
        << "HALT at t = " << e["time"] << " (" << e["reason"] << "), latency " << ms << " ms";
    EXPECT_NE(stop->reason, "watchdog") << "the heartbeat stalled";
    std::cout << "HALT at " << e["time"] << ": fake_ur stopped " << (stop->wall - t) * 1000
              << " ms after the frame's capture (" << stop->reason << ")\n";
    ++checked;
  }
  EXPECT_GE(run.moves(), 3) << "the fake robot hardly moved: ENABLE+GO never reached it";
  EXPECT_GE(checked, 3) << "too few HALTs while the fake robot moved";
}

/// First and last frame of each run of person_in_danger in the truth.
std::vector<std::pair<dataset::TruthRow, dataset::TruthRow>> intrusions(
    const std::vector<dataset::TruthRow>& truth) {
  std::vector<std::pair<dataset::TruthRow, dataset::TruthRow>> out;
  bool open = false;
  for (const auto& t : truth) {
    if (t.person_in_danger && open) out.back().second = t;
    if (t.person_in_danger && !open) out.push_back({t, t});
    open = t.person_in_danger;
  }
  return out;
}

/// How the monitor met an intrusion (frames first .. last): the first frame from first - 3 on
/// (the monitor may see a hand a frame or two before the truth counts 25 cells of it in the
/// zone) after which the state was not RUN, and whether the state was RUN before it (false:
/// it had left RUN earlier). `frame` is 0 when the monitor stayed in RUN throughout.
struct Stopping {
  std::uint64_t frame = 0;
  double time = 0.0;  ///< [s, monitor clock] of that frame
  std::string state;
  bool from_run = false;
};
Stopping stoppingFrame(const LoopRun& run, std::uint64_t first, std::uint64_t last) {
  auto it = run.frames.lower_bound(first < 3 ? 0 : first - 3);
  bool run_before = it == run.frames.begin() || std::prev(it)->second.second == "RUN";
  for (; it != run.frames.end() && it->first <= last; ++it) {
    if (it->second.second != "RUN")
      return {it->first, it->second.first, it->second.second, run_before};
    run_before = true;
  }
  return {};
}

// The issue's done-when: `cellguard monitor config/cells/engine_assembly.yaml --source
// sim:datasets/scenarios/intrusions.yaml --robot ur:127.0.0.1:P:Q` halts the fake robot on
// every intrusion: by one frame period plus the latency of the frame that halted it plus the
// render time (plus the one controller cycle in which fake_ur picks the permit up) after the
// intrusion's first frame, fake_ur's trajectory has stopped. The
// simulator renders on the loop's thread, so on a loaded 2-core machine a frame can come later
// than the frame watchdog's 2 periods allow (a HALT that needs ENABLE+GO, tested on its own in
// LiveLoop); this run gives it 5 periods. Should one still trip just before an intrusion, the
// fake robot is already stopped when the intrusion begins, which the check allows, but most
// intrusions must find it running.
TEST(UrLoop, EveryIntrusionStopsTheFakeControllersTrajectoryWithinAFramePeriod) {
  const LoopRun run = runLoop("ur_loop_intrusions", "datasets/scenarios/intrusions.yaml", 0.0,
                              " --set monitor.fail_safe.watchdog_periods=5");
  ASSERT_FALSE(HasFailure());
  // The recording is a dataset `process` reads: the joints in strictly increasing time, although
  // fake_ur sends a burst of them when the link connects.
  std::vector<dataset::InputIssue> issues;
  dataset::readJoints(run.dir / "rec" / "joints.csv", issues);
  EXPECT_TRUE(issues.empty()) << issues.front().message;
  const auto found = intrusions(dataset::readTruth(run.dir / "rec" / "truth.csv"));
  EXPECT_EQ(found.size(), 7u) << "the scenario has 7 intrusions";
  int running = 0;
  for (const auto& [first, last] : found) {
    const Stopping stopped = stoppingFrame(run, first.frame, last.frame);
    ASSERT_NE(stopped.frame, 0u) << "the monitor stayed in RUN through the intrusion at t = "
                                 << first.timestamp << " (frames " << first.frame << "-"
                                 << last.frame << ")";
    const double t = first.timestamp + run.offset;    // the intrusion's first frame, wall clock
    const double t_stop = stopped.time + run.offset;  // the stopping frame's capture
    const double ms = run.latency.at(stopped.frame);
    const StateChange* at_stop = run.before(t_stop);
    if (!stopped.from_run || !at_stop || !at_stop->moving) {
      // Stopped before the intrusion: a HALT, or a STOP from a link's hold (machine load).
      const StateChange* at_start = run.before(t);
      EXPECT_TRUE(at_start && !at_start->moving) << "fake_ur moving at " << first.timestamp;
      std::cout << "intrusion at " << first.timestamp << ": fake_ur already stopped ("
                << stopped.state << ")\n";
      continue;
    }
    const double from = std::min(t, t_stop);
    const StateChange* stop = run.stopAfter(from);
    ASSERT_NE(stop, nullptr) << "fake_ur kept moving after the intrusion at " << first.timestamp;
    EXPECT_LE(stop->wall - from, kPeriod + ms / 1000.0 + kRender + kUrCycle)
        << "intrusion at t = " << first.timestamp << " (frame " << first.frame << "), "
        << stopped.state << " from frame " << stopped.frame << ", latency " << ms << " ms";
    EXPECT_NE(stop->reason, "watchdog") << "the heartbeat stalled";
    std::cout << "intrusion at " << first.timestamp << " (frame " << first.frame
              << "): " << stopped.state << " from frame " << stopped.frame << ", fake_ur stopped "
              << (stop->wall - from) * 1000 << " ms after the capture (" << stop->reason << ")\n";
    ++running;
  }
  EXPECT_GE(running, 5) << "too few intrusions found the fake robot running: ENABLE+GO lost?";
}

// The calibration wizard with the robot's poses read over RTDE: fake_ur plays the calibration
// scenario's robot script as a controller running its own program (not cellguard's URScript),
// the simulator draws the arm and the board at the joints it reports, and the wizard reads each
// view's pose from the same link. The result must land as close to the true camera as with
// the simulator's own joints.
TEST(UrLoop, TheWizardReadsThePosesFromTheControllerAndRecoversTheTrueCamera) {
  const fs::path dir = freshDir("ur_wizard");
  const fs::path scenario = sourcePath("datasets/scenarios/calibration.yaml");
  const auto [rtde, dash] = startFakeUr(dir, scenario, " --own-program 1");
  ASSERT_GT(rtde, 0) << "fake_ur did not start";
  const std::string kill_fake_ur = "kill $(cat " + (dir / "fake_ur.pid").string() + ") 2>/dev/null";
  const std::string log = (dir / "wizard.txt").string();
  const int rc = runCommand(
      std::string(CELLGUARD_EXE) + " calibrate wizard " +
      sourcePath("config/cells/engine_assembly.yaml").string() +
      " --source sim:" + scenario.string() + " --robot ur:127.0.0.1:" + std::to_string(rtde) + ":" +
      std::to_string(dash) + " --auto --out " + (dir / "session").string() + " >" + log + " 2>&1");
  runCommand("sh -c '" + kill_fake_ur + "'");
  ASSERT_EQ(rc, 0) << lines(log).back();
  expectCalibrationWithinLimits(dir / "session" / "report.json");
}

}  // namespace
}  // namespace cellguard::test
