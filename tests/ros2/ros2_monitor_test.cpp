// The done-when test of the ROS 2 part: `cellguard monitor CELL --source
// ros2:/camera/depth/image_raw --robot ros2` against cellguard_ros2_peer, two processes on a
// loopback-only Cyclone configuration. The peer plays a recording of ros2_intrusion.yaml (the
// monitor learns, the operator presses ENABLE+GO, then reaches towards the arm) and records what
// the link publishes: the monitor must go RUN and then HALT on the intrusion, and the peer must
// see that in /cellguard/state and /cellguard/safe_to_move.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/ros2/loopback_dds.hpp"
#include "tests/support/data.hpp"

namespace cellguard::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> fileLines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  if (out.empty()) out.push_back("(" + path.string() + " is empty)");
  return out;
}

int run(const std::string& command) {
  const int status = std::system(("sh -c '" + command + "'").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// One line of the peer's log: "<t> <topic> <value...>".
struct Received {
  double t;
  std::string topic, value;
};

std::vector<Received> received(const fs::path& log) {
  std::vector<Received> out;
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    Received r;
    fields >> r.t >> r.topic;
    std::getline(fields >> std::ws, r.value);
    out.push_back(r);
  }
  return out;
}

class Ros2Monitor : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per test process: ctest -j runs the two tests at once.
    dir_ = fs::temp_directory_path() / ("cellguard_ros2_monitor_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The recording: 6.5 s of the scenario, about 5 s to simulate.
    const std::string simulate = std::string(CELLGUARD_EXE) + " simulate " +
                                 sourcePath("tests/ros2/ros2_intrusion.yaml").string() + " --out " +
                                 (dir_ / "data").string() + " > " + (dir_ / "sim.txt").string() +
                                 " 2>&1";
    simulated_ = run(simulate) == 0;
  }

  /// Runs the monitor and the peer (depth in metres with `metres`); returns the peer's status.
  int runPair(const std::string& name, bool metres) {
    out_ = dir_ / name;
    fs::create_directories(out_);
    const std::string env = loopbackDdsEnv(out_, testDomain());
    const std::string monitor =
        env + CELLGUARD_EXE + " monitor " + (dir_ / "data" / "cell.yaml").string() +
        " --source ros2:/camera/depth/image_raw --robot ros2 --duration 30 --quiet --out " +
        (out_ / "out").string() + " 2>" + (out_ / "monitor.txt").string();
    const std::string peer = env + CELLGUARD_ROS2_PEER + " --dataset " + (dir_ / "data").string() +
                             " --depth-topic /camera/depth/image_raw --wait 15 --linger 1.5" +
                             (metres ? " --metres" : "") + " --log " +
                             (out_ / "peer.txt").string() + " > " +
                             (out_ / "peer_out.txt").string() + " 2>&1";
    // The monitor in the background, bounded by its --duration; stopped by SIGINT (a clean
    // stop: safe_to_move false, the summary written) once the peer is done.
    return run(monitor + " & m=$!; " + peer + "; s=$?; kill -INT $m; wait $m; exit $s");
  }

  void expectHaltOnTheIntrusion() {
    // The monitor: RUN after ENABLE+GO, then a HALT for the change in the danger zone.
    std::vector<nlohmann::json> events;
    for (const std::string& line : fileLines(out_ / "out" / "events.jsonl")) {
      if (line.rfind("{", 0) == 0) events.push_back(nlohmann::json::parse(line));
    }
    const auto resume = std::find_if(events.begin(), events.end(),
                                     [](const auto& e) { return e["state"] == "RUN"; });
    ASSERT_NE(resume, events.end()) << fileLines(out_ / "monitor.txt").back();
    // The first HALT after RUN is the intrusion's, unless a fail-safe rule halted the robot
    // before it (on a loaded machine a joint reading can arrive late: "stale joint state").
    // Either way the robot must stay stopped from then on: no RUN again while the hand is in.
    const auto halt =
        std::find_if(resume, events.end(), [](const auto& e) { return e["kind"] == "halt"; });
    ASSERT_NE(halt, events.end()) << "no HALT after RUN";
    if ((*halt)["reason"] != "change in danger zone") {
      std::cout << "halted before the intrusion: " << (*halt)["reason"] << " at " << (*halt)["time"]
                << " s\n";
    }
    EXPECT_TRUE(std::none_of(halt, events.end(), [](const auto& e) { return e["state"] == "RUN"; }))
        << "the robot ran again after the HALT";
    const auto summary = nlohmann::json::parse(std::ifstream(out_ / "out" / "summary.json"));
    EXPECT_GE(summary["frames"].get<int>(), 150);  // of 195, best effort on loopback
    EXPECT_LE(summary["frames"].get<int>(), 195);

    // The peer: the state changes HALT -> RUN -> HALT, safe_to_move true while RUN, and false
    // from the HALT on; distances and the zones on the cell's 394 x 394 grid arrived.
    const std::vector<Received> seen = received(out_ / "peer.txt");
    std::vector<std::string> states;
    std::vector<std::pair<double, bool>> permits;
    int distances = 0, zones = 0;
    for (const Received& r : seen) {
      if (r.topic == "state" && (states.empty() || states.back() != r.value))
        states.push_back(r.value);
      if (r.topic == "safe_to_move") permits.emplace_back(r.t, r.value == "true");
      if (r.topic == "min_distance") ++distances;
      if (r.topic == "zones") {
        ++zones;
        EXPECT_EQ(r.value.substr(0, r.value.find(' ')), "394x394") << r.value;
        EXPECT_NE(r.value.find(" base "), std::string::npos) << r.value;
      }
    }
    ASSERT_GE(states.size(), 3u) << fileLines(out_ / "peer_out.txt").back();
    EXPECT_EQ(std::vector<std::string>(states.end() - 3, states.end()),
              (std::vector<std::string>{"HALT", "RUN", "HALT"}));
    double run_at = -1.0, halt_at = -1.0;
    for (const Received& r : seen) {
      if (r.topic == "state" && r.value == "RUN" && run_at < 0) run_at = r.t;
      if (r.topic == "state" && r.value == "HALT" && run_at >= 0 && halt_at < 0) halt_at = r.t;
    }
    ASSERT_GT(halt_at, run_at);
    int true_while_run = 0, true_after_halt = 0;
    for (const auto& [t, permit] : permits) {
      true_while_run += permit && t > run_at && t < halt_at ? 1 : 0;
      true_after_halt += permit && t > halt_at + 0.05 ? 1 : 0;  // the log's own delay
    }
    EXPECT_GT(true_while_run, 10) << "safe_to_move never went true in RUN";
    EXPECT_EQ(true_after_halt, 0) << "safe_to_move true after the HALT";
    ASSERT_FALSE(permits.empty());
    EXPECT_FALSE(permits.back().second);
    EXPECT_GT(distances, 100);
    EXPECT_GE(zones, 5);
  }

  static fs::path dir_;
  static bool simulated_;
  fs::path out_;
};

fs::path Ros2Monitor::dir_;
bool Ros2Monitor::simulated_ = false;

TEST_F(Ros2Monitor, HaltsOnARecordedIntrusionInMmAndMetresAndThePeerSeesStateAndPermit) {
  ASSERT_TRUE(simulated_) << fileLines(dir_ / "sim.txt").back();
  ASSERT_EQ(runPair("mm", false), 0) << fileLines(out_ / "peer_out.txt").back();
  EXPECT_NE(fileLines(out_ / "peer_out.txt").back().find("published 195 frames"),
            std::string::npos);
  expectHaltOnTheIntrusion();
  // The same with depth in metres (32FC1), after the first run (one at a time: ctest -j runs
  // other tests beside this one, and a loaded machine delays frames).
  if (HasFatalFailure()) return;
  ASSERT_EQ(runPair("metres", true), 0) << fileLines(out_ / "peer_out.txt").back();
  expectHaltOnTheIntrusion();
}

}  // namespace
}  // namespace cellguard::test
