#include "app/robot/ur/ur_link.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <tuple>

#include "tests/robot/fake_ur_process.hpp"

namespace cellguard::robot {
namespace {

using test::FakeUr;
using test::TempDir;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

TEST(UrAddress, ParsesHostAndPorts) {
  const auto a = parseUrAddress("192.168.1.10");
  EXPECT_EQ(a.host, "192.168.1.10");
  EXPECT_EQ(a.rtde_port, 30004);
  EXPECT_EQ(a.dashboard_port, 29999);
  const auto b = parseUrAddress("robot.local:31004");
  EXPECT_EQ(b.host, "robot.local");
  EXPECT_EQ(b.rtde_port, 31004);
  EXPECT_EQ(b.dashboard_port, 29999);
  const auto c = parseUrAddress("[::1]:1:2");
  EXPECT_EQ(c.host, "::1");
  EXPECT_EQ(c.rtde_port, 1);
  EXPECT_EQ(c.dashboard_port, 2);
}

TEST(UrAddress, BadFormsShowTheExpectedForm) {
  for (const char* bad :
       {"", ":30004", "host:", "host:x", "host:70000", "host:1:2:3", "[::1", "host:0"}) {
    try {
      parseUrAddress(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("HOST[:RTDE_PORT[:DASHBOARD_PORT]]"), std::string::npos)
          << e.what();
    }
  }
}

config::LiveConfig fastConfig() {
  config::LiveConfig c;
  c.reconnect_min = 0.05;
  c.reconnect_max = 0.2;
  c.ur.link_timeout = 0.1;
  c.ur.connect_timeout = 1.0;
  return c;
}

live::Decision decision(std::uint64_t seq, bool may_move, double speed = 1.0) {
  live::Decision d;
  d.seq = seq;
  d.may_move = may_move;
  d.state = may_move ? perception::SafetyState::kRun : perception::SafetyState::kHalt;
  d.speed_fraction = may_move ? speed : 0.0;
  return d;
}

/// Runs the link like the monitor loop (send + poll every 10 ms) until `done` or `timeout` [s].
bool drive(live::RobotLink& link, std::uint64_t& seq, bool may_move, double timeout,
           const std::function<bool(const live::LinkInput&)>& done) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout);
  while (Clock::now() < end) {
    link.send(decision(++seq, may_move));
    if (done(link.poll())) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

const auto kClear = [](const live::LinkInput& in) { return in.hold.empty(); };

/// Drives the link until its hold names `text` (or is not empty, for ""); the last hold in
/// `hold`. False after `timeout` [s].
bool driveUntilHold(live::RobotLink& link, std::uint64_t& seq, const std::string& text,
                    double timeout, std::string& hold) {
  return drive(link, seq, true, timeout, [&](const live::LinkInput& in) {
    hold = in.hold;
    return !hold.empty() && hold.find(text) != std::string::npos;
  });
}

/// fake_ur in a temporary folder and a UR link to it on loopback.
struct UrPair {
  explicit UrPair(const config::LiveConfig& config = fastConfig(),
                  std::vector<std::string> fake_ur_args = {})
      : ur(dir.path(), std::move(fake_ur_args)),
        link(makeUrLink({"127.0.0.1", ur.rtdePort(), ur.dashboardPort()}, config, clock)) {}
  /// Sends decisions with the permit `may_move` until the link's hold clears (3 s at most).
  bool connect(bool may_move = true) { return drive(*link, seq, may_move, 3.0, kClear); }

  TempDir dir;
  FakeUr ur;
  live::MonitorClock clock;
  std::unique_ptr<live::RobotLink> link;
  std::uint64_t seq = 0;
};

TEST(UrLink, StreamsJointsAndClearsItsHoldOnceConnected) {
  UrPair p;
  auto& link = p.link;
  auto& ur = p.ur;
  auto& clock = p.clock;
  auto& seq = p.seq;
  EXPECT_TRUE(link->providesJoints());
  ASSERT_TRUE(p.connect()) << link->poll().hold;
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto before = clock.now();
  const auto in = link->poll();
  ASSERT_GT(in.joints.size(), 5u);
  EXPECT_TRUE(in.joints.back().valid);
  EXPECT_LE(in.joints.back().timestamp, before + 0.05);  // some may arrive during poll()
  EXPECT_GT(in.joints.back().timestamp, before - 0.1);
  for (std::size_t i = 1; i < in.joints.size(); ++i) {
    EXPECT_GE(in.joints[i].timestamp, in.joints[i - 1].timestamp);
  }
  const auto sent = link->send(decision(++seq, true, 0.4));
  EXPECT_NE(sent, live::SteadyTime{});
  EXPECT_LE(sent, Clock::now());
  const Json j =
      ur.waitFor([&](const Json& l) { return l["kind"] == "rtde_in" && l["heartbeat"] == seq; }, 2);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["permit"], 1);
  EXPECT_EQ(j["halt"], 0);
  EXPECT_EQ(j["values"]["speed_slider_fraction"], 0.4);
  const auto h = link->health();
  EXPECT_TRUE(h.connected);
  EXPECT_EQ(h.name, "ur:127.0.0.1:" + std::to_string(ur.rtdePort()));
  EXPECT_GT(h.rate_hz, 0.0);
  EXPECT_GE(h.last_message, 0.0);
}

TEST(UrLink, HaltSendsTheStateCodeAndTheSliderFloor) {
  UrPair p;
  auto& link = p.link;
  auto& ur = p.ur;
  ASSERT_TRUE(p.connect(false));
  live::Decision d = decision(0x1'0000'BEEFull, false);  // seq beyond 32 bits: truncated
  d.state = perception::SafetyState::kWaitConfirm;
  link->send(d);
  const Json j = ur.waitFor([](const Json& l) { return l["heartbeat"] == 0xBEEF; }, 2);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["permit"], 0);
  EXPECT_EQ(j["halt"], 1 + static_cast<int>(perception::SafetyState::kWaitConfirm));
  EXPECT_EQ(j["values"]["speed_slider_fraction"], 0.01);
}

TEST(UrLink, NothingListeningHoldsAndSendFails) {
  int port = 0;
  {
    TempDir dir;
    FakeUr ur(dir.path());
    port = ur.rtdePort();
  }
  live::MonitorClock clock;
  auto link = makeUrLink({"127.0.0.1", port, 1}, fastConfig(), clock);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(link->send(decision(1, true)), live::SteadyTime{});
  const auto in = link->poll();
  EXPECT_EQ(in.hold.rfind("ur: not connected", 0), 0u) << in.hold;
  EXPECT_FALSE(link->health().connected);
  link->close();
  link->close();  // idempotent
}

TEST(UrLink, KilledControllerHoldsWithinTheLinkTimeoutAndRestartReconnects) {
  TempDir dir;
  auto ur = std::make_unique<FakeUr>(dir.path());
  const int rtde = ur->rtdePort(), dash = ur->dashboardPort();
  live::MonitorClock clock;
  auto link = makeUrLink({"127.0.0.1", rtde, dash}, fastConfig(), clock);
  std::uint64_t seq = 0;
  ASSERT_TRUE(drive(*link, seq, true, 3.0, kClear));
  ur->kill();
  const auto killed = Clock::now();
  ASSERT_TRUE(drive(*link, seq, true, 2.0, [](const auto& in) { return !in.hold.empty(); }));
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - killed).count(), 0.1 + 0.05);
  EXPECT_FALSE(link->health().connected);
  ur = std::make_unique<FakeUr>(dir.path(), std::vector<std::string>{}, rtde, dash);
  ASSERT_TRUE(drive(*link, seq, true, 5.0, kClear)) << link->poll().hold;
  EXPECT_TRUE(link->health().connected);
  EXPECT_GE(link->health().reconnects, 1u);
}

TEST(UrLink, SilentControllerHoldsWithNoDataReason) {
  UrPair p;
  ASSERT_TRUE(p.connect());
  ::kill(p.ur.pid(), SIGSTOP);  // the socket stays open, the data stops
  std::string hold;
  const bool held = driveUntilHold(*p.link, p.seq, "", 1.0, hold);
  ::kill(p.ur.pid(), SIGCONT);
  ASSERT_TRUE(held);
  EXPECT_EQ(hold, "ur: no RTDE data for 0.1 s");
}

TEST(UrLink, ProtectiveStopHolds) {
  UrPair p(fastConfig(), {"--protective-stop-at", "0.3"});
  std::string hold;
  ASSERT_TRUE(driveUntilHold(*p.link, p.seq, "safety_mode", 5.0, hold)) << hold;
  EXPECT_EQ(hold, "ur: safety_mode PROTECTIVE_STOP");
  EXPECT_FALSE(
      p.ur.waitFor([](const Json& j) { return j.value("event", "") == "protective_stop"; }, 1)
          .is_null());
}

TEST(UrLink, PauseOnHaltSendsPauseOnTheDashboard) {
  auto config = fastConfig();
  config.ur.dashboard = "pause_on_halt";
  UrPair p(config);
  auto& link = p.link;
  auto& ur = p.ur;
  auto& seq = p.seq;
  ASSERT_TRUE(p.connect());
  EXPECT_TRUE(ur.waitFor([](const Json& j) { return j["kind"] == "dashboard"; }, 0).is_null());
  const auto start = Clock::now();
  link->send(decision(++seq, false));
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 0.05);
  const Json j = ur.waitFor([](const Json& l) { return l.value("command", "") == "pause"; }, 2);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["reply"], "Pausing program");
  link->send(decision(++seq, false));  // no second pause while it stays halted
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  int pauses = 0;
  for (const auto& l : ur.log()) pauses += l.value("command", "") == "pause";
  EXPECT_EQ(pauses, 1);
  EXPECT_NE(link->health().detail.find("Pausing program"), std::string::npos);
}

TEST(UrLink, StopOnHaltSendsStopOnTheDashboard) {
  auto config = fastConfig();
  config.ur.dashboard = "stop_on_halt";
  UrPair p(config);
  ASSERT_TRUE(p.connect());
  p.link->send(decision(++p.seq, false));
  const Json j = p.ur.waitFor([](const Json& l) { return l.value("command", "") == "stop"; }, 2);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["reply"], "Stopped");
  EXPECT_EQ(j["program"], "STOPPED");
}

TEST(UrLink, UnknownDashboardOptionIsRejected) {
  auto config = fastConfig();
  config.ur.dashboard = "play_on_go";
  live::MonitorClock clock;
  EXPECT_THROW(makeUrLink({"127.0.0.1", 1, 1}, config, clock), std::invalid_argument);
}

TEST(UrLink, CloseSendsPermitLowOnce) {
  UrPair p;
  auto& link = p.link;
  auto& ur = p.ur;
  auto& seq = p.seq;
  ASSERT_TRUE(p.connect());
  link->close();
  EXPECT_EQ(link->send(decision(++seq, true)), live::SteadyTime{});
  ASSERT_FALSE(ur.waitFor([](const Json& j) { return j["kind"] == "disconnect"; }, 2).is_null());
  Json last;
  for (const auto& l : ur.log()) {
    if (l["kind"] == "rtde_in") last = l;
  }
  EXPECT_EQ(last["permit"], 0);
  EXPECT_EQ(last["halt"], 1 + static_cast<int>(perception::SafetyState::kStop));
}

TEST(UrLink, InUseInputsShowInTheHold) {
  UrPair p;
  ASSERT_TRUE(p.connect());
  auto second =
      makeUrLink({"127.0.0.1", p.ur.rtdePort(), p.ur.dashboardPort()}, fastConfig(), p.clock);
  std::string hold;
  ASSERT_TRUE(driveUntilHold(*second, p.seq, "IN_USE", 3.0, hold)) << hold;
  EXPECT_NE(hold.find("input_int_register_24: IN_USE"), std::string::npos) << hold;
}

}  // namespace
}  // namespace cellguard::robot
