// The whole loop through the UR protocol: `cellguard monitor` on the simulator, talking RTDE to
// fake_ur (a controller stand-in on 127.0.0.1 that plays a trajectory only while the permit is
// high and the heartbeat alive). The simulator draws the arm at the joints fake_ur reports.
// approaches.yaml: eight approaches to the moving arm, each followed by a retreat and ENABLE+GO,
// so the fake robot is moving when each one starts. Checked from fake_ur's log: the robot
// moved, and after every HALT the monitor logged while it moved, fake_ur's trajectory stopped
// within one frame period plus the decision latency (plus the simulator's render time, which
// stands where a camera's exposure and transfer would).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/live/live_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::test {
namespace {

namespace fs = std::filesystem;

/// Starts fake_ur on free loopback ports; returns (rtde port, dashboard port), or {0, 0}.
std::pair<int, int> startFakeUr(const fs::path& dir, const fs::path& trajectory) {
  const std::string cmd = std::string(CELLGUARD_FAKE_UR) +
                          " --rtde-port 0 --dashboard-port 0 --version 3.14 --duration 120" +
                          " --trajectory " + trajectory.string() + " --log " +
                          (dir / "fake_ur.jsonl").string() + " > " + (dir / "ports.txt").string() +
                          " 2>&1 & echo $! > " + (dir / "fake_ur.pid").string();
  if (runCommand("sh -c '" + cmd + "'") != 0) return {0, 0};
  for (int i = 0; i < 100; ++i) {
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

TEST(UrLoop, EveryHaltStopsTheFakeControllersTrajectoryWithinAFramePeriod) {
  const fs::path dir = freshDir("ur_loop");
  const fs::path scenario = sourcePath("datasets/scenarios/approaches.yaml");
  // fake_ur plays the scenario's robot script (as it would run without stops).
  const auto [rtde, dash] = startFakeUr(dir, scenario);
  ASSERT_GT(rtde, 0) << "fake_ur did not start: " << lines(dir / "ports.txt").front();
  const std::string monitor =
      std::string(CELLGUARD_EXE) + " monitor " +
      sourcePath("config/cells/engine_assembly.yaml").string() +
      " --source sim:" + scenario.string() + " --robot ur:127.0.0.1:" + std::to_string(rtde) + ":" +
      std::to_string(dash) + " --duration 40 --quiet --status " + (dir / "status.json").string() +
      " --record " + (dir / "rec").string() + " 2>" + (dir / "monitor.txt").string();
  const int status = runCommand(monitor);
  runCommand("kill $(cat " + (dir / "fake_ur.pid").string() + ")");
  ASSERT_EQ(status, 0) << lines(dir / "monitor.txt").back();

  const auto last = nlohmann::json::parse(std::ifstream(dir / "status.json"));
  const double offset = last["unix_time_s"].get<double>() - last["time_s"].get<double>();
  std::vector<StateChange> changes;
  for (const std::string& line : lines(dir / "fake_ur.jsonl")) {
    const auto e = nlohmann::json::parse(line);
    if (e["kind"] == "state" && (e["event"] == "moving" || e["event"] == "stopped"))
      changes.push_back({e["wall"].get<double>(), e["event"] == "moving", e.value("reason", "")});
  }
  // Latency of each frame, by index, from the live decisions.
  std::map<std::uint64_t, double> latency;
  for (const std::string& row : lines(dir / "rec" / "decisions" / "frames.csv")) {
    const auto comma = row.rfind(',');
    if (row.rfind("index", 0) == 0 || comma == std::string::npos) continue;
    latency[std::stoull(row)] = std::atof(row.c_str() + comma + 1);
  }
  const double period = 1.0 / 30.0, render = 0.04;
  int checked = 0, moved = 0;
  for (const auto& c : changes) moved += c.moving ? 1 : 0;
  for (const std::string& line : lines(dir / "rec" / "decisions" / "events.jsonl")) {
    const auto e = nlohmann::json::parse(line);
    if (e["kind"] != "halt") continue;
    const double t = e["time"].get<double>() + offset;  // the frame's capture, wall clock
    // Was fake_ur moving then? (its latest change before t)
    const StateChange* before = nullptr;
    for (const auto& c : changes)
      if (c.wall <= t) before = &c;
    if (!before || !before->moving) continue;
    const StateChange* stop = nullptr;
    for (const auto& c : changes)
      if (!stop && c.wall > t && !c.moving) stop = &c;
    ASSERT_NE(stop, nullptr) << "fake_ur kept moving after the HALT at " << e["time"];
    // A watchdog HALT comes from a tick, not a frame: the simulator renders on the loop's
    // thread (a camera would not), so a late frame delays the tick by up to its render time.
    const bool watchdog = e["reason"].get<std::string>().rfind("watchdog", 0) == 0;
    const double ms = watchdog ? 0.0 : latency[e["frame"].get<std::uint64_t>()];
    EXPECT_LE(stop->wall - t, period + ms / 1000.0 + (watchdog ? 2 * render : render))
        << "HALT at t = " << e["time"] << " (" << e["reason"] << "), latency " << ms << " ms";
    EXPECT_NE(stop->reason, "watchdog") << "the heartbeat stalled";
    std::cout << "HALT at " << e["time"] << ": fake_ur stopped " << (stop->wall - t) * 1000
              << " ms after the frame's capture (" << stop->reason << ")\n";
    ++checked;
  }
  EXPECT_GE(moved, 3) << "the fake robot hardly moved: ENABLE+GO never reached it";
  EXPECT_GE(checked, 3) << "too few HALTs while the fake robot moved";
}

}  // namespace
}  // namespace cellguard::test
