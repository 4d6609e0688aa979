// `cellguard monitor` as a user runs it: a signal stops it cleanly, the status file is valid
// JSON with the documented keys, and bad arguments fail with a message.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/live/live_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::test {
namespace {

const std::string kExe = CELLGUARD_EXE;

std::string cell() { return sourcePath("config/cells/engine_assembly.yaml").string(); }

// Paced simulation, SIGINT after 4 s (the --duration of 60 s is only a bound).
TEST(MonitorCommand, SigintStopsCleanlyAndTheStatusFileHasItsKeys) {
  const auto dir = freshDir("sigint");
  const std::string status = (dir / "status.json").string();
  const std::string cmd =
      kExe + " monitor " + cell() +
      " --source sim:" + sourcePath("datasets/scenarios/empty_cell.yaml").string() +
      " --duration 60 --quiet --status " + status + " --out " + (dir / "out").string() + " 2>" +
      (dir / "log.txt").string() + " & pid=$!; sleep 4; kill -INT $pid; wait $pid";
  ASSERT_EQ(runCommand("sh -c '" + cmd + "'"), 0) << lines(dir / "log.txt").back();
  const auto log = lines(dir / "log.txt");
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log[log.size() - 2].find("stopped (stopped by a signal)"), std::string::npos)
      << log[log.size() - 2];
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "out" / "summary.json"));
  EXPECT_GT(summary["frames"].get<int>(), 10);
  EXPECT_LT(summary["frames"].get<int>(), 60 * 30);
  EXPECT_TRUE(summary["latency_ms"].contains("p99"));
  const auto s = nlohmann::json::parse(std::ifstream(status));
  for (const char* key : {"state", "reasons", "fps", "frames", "halts", "latency_ms", "links"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_TRUE(s["latency_ms"].contains("p50"));
  EXPECT_TRUE(s["latency_ms"].contains("p99"));
  EXPECT_EQ(s["links"][0]["role"], "source");
  EXPECT_GT(s["fps"].get<double>(), 0.0);
  EXPECT_FALSE(std::filesystem::exists(status + ".tmp"));
}

TEST(MonitorCommand, UnknownSourceAndLinkFailWithTheForms) {
  const auto dir = freshDir("badargs");
  const std::string log = (dir / "log.txt").string();
  EXPECT_EQ(runCommand(kExe + " monitor " + cell() + " --source usb:0 2>" + log), 1);
  EXPECT_NE(lines(log).back().find("expected one of replay:DATASET"), std::string::npos)
      << lines(log).back();
  EXPECT_EQ(runCommand(kExe + " monitor " + cell() + " --source sim:x.yaml --robot kuka 2>" + log),
            1);
  EXPECT_FALSE(lines(log).empty());
  EXPECT_EQ(runCommand(kExe + " monitor " + cell() + " --source replay:/nonexistent 2>" + log), 1);
  EXPECT_NE(lines(log).back().find("/nonexistent"), std::string::npos) << lines(log).back();
}

// `none` is no link, so it cannot stand beside one; two links that both report the robot's
// joints are refused by name (nothing is connected: ports 1 and 2 on loopback are closed).
TEST(MonitorCommand, BadRobotListsFailNamingTheLinks) {
  const auto dir = freshDir("badrobots");
  const std::string log = (dir / "log.txt").string();
  const std::string run = kExe + " monitor " + cell() + " --source sim:" +
                          sourcePath("datasets/scenarios/empty_cell.yaml").string() +
                          " --duration 1 --quiet --out " + (dir / "out").string();
  EXPECT_EQ(runCommand(run + " --robot none --robot modbus:1502 2>" + log), 1);
  EXPECT_NE(lines(log).back().find("--robot none"), std::string::npos) << lines(log).back();
  EXPECT_NE(lines(log).back().find("modbus:1502"), std::string::npos) << lines(log).back();
  EXPECT_EQ(runCommand(run + " --robot ur:127.0.0.1:1 --robot ur:127.0.0.1:2 2>" + log), 1);
  const std::string both = lines(log).back();
  EXPECT_NE(both.find("'ur:127.0.0.1:1'"), std::string::npos) << both;
  EXPECT_NE(both.find("'ur:127.0.0.1:2'"), std::string::npos) << both;
  EXPECT_NE(both.find("both provide the robot's joints"), std::string::npos) << both;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));  // it never ran
}

}  // namespace
}  // namespace cellguard::test

namespace cellguard::test {
namespace {

// The real OpenNI2 library's Dummy device (320×240 at 30 Hz) through `cellguard monitor`.
TEST(MonitorCommand, OpenNi2DummyDeviceFeedsTheMonitor) {
#ifndef CELLGUARD_TEST_OPENNI2
  GTEST_SKIP() << "this build has no OpenNI2 support (libopenni2-dev)";
#else
  const auto dir = freshDir("openni2");
  const std::string cmd = kExe + " monitor " +
                          sourcePath("config/cells/tabletop_kinect.yaml").string() +
                          " --set cameras.0.intrinsics.width=320" +
                          " --set cameras.0.intrinsics.height=240 --source openni2:Dummy" +
                          " --duration 3 --quiet --status " + (dir / "status.json").string() +
                          " --out " + (dir / "out").string() + " 2>" + (dir / "log.txt").string();
  ASSERT_EQ(runCommand(cmd), 0) << lines(dir / "log.txt").back();
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "out" / "summary.json"));
  EXPECT_GT(summary["frames"].get<int>(), 30);  // about 30 Hz for 3 s, less its start-up
  const auto s = nlohmann::json::parse(std::ifstream(dir / "status.json"));
  EXPECT_EQ(s["links"][0]["name"], "openni2:Dummy");
  EXPECT_TRUE(s["links"][0]["connected"].get<bool>());
  EXPECT_NE(s["state"], "RUN");  // no robot link, no joints: the pose is unknown
#endif
}

}  // namespace
}  // namespace cellguard::test
