#include "app/robot/ur/rtde_client.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "tests/robot/fake_ur_process.hpp"

namespace cellguard::robot {
namespace {

using test::FakeUr;
using test::kSlopes;
using test::TempDir;
using Json = nlohmann::json;

RtdeClientOptions optionsFor(const FakeUr& ur) {
  RtdeClientOptions o;
  o.port = ur.rtdePort();
  o.connect_timeout = 2.0;
  o.speed_slider = true;
  return o;
}

/// Collects samples for `seconds`.
std::vector<RtdeSample> collect(RtdeClient& c, double seconds) {
  std::vector<RtdeSample> all;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (auto& s : c.take()) all.push_back(s);
  }
  return all;
}

double medianStep(const std::vector<RtdeSample>& s) {
  std::vector<double> dt;
  for (std::size_t i = 1; i < s.size(); ++i) {
    dt.push_back(s[i].controller_time - s[i - 1].controller_time);
  }
  std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
  return dt[dt.size() / 2];
}

/// Writes inputs at 100 Hz on its own thread, like the monitor loop, until destroyed.
class Writer {
 public:
  Writer(RtdeClient& c, bool permit, bool count)
      : thread_([this, &c, permit, count] {
          for (std::int32_t hb = 1; !stop_; ++hb) {
            RtdeInputs in;
            in.permit = permit;
            in.halt = permit ? 0 : 2;
            in.heartbeat = count && !freeze_ ? hb : frozen_;
            if (count && !freeze_) frozen_ = hb;
            in.speed_fraction = fraction_;
            c.write(in);
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
          }
        }) {}
  ~Writer() {
    stop_ = true;
    thread_.join();
  }
  void freeze() { freeze_ = true; }
  void setFraction(double f) { fraction_ = f; }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<bool> freeze_{false};
  std::atomic<double> fraction_{1.0};
  std::int32_t frozen_ = 0;
  std::thread thread_;
};

bool isState(const Json& j, const std::string& event, const std::string& reason = "") {
  return j["kind"] == "state" && j.value("event", "") == event &&
         (reason.empty() || j.value("reason", "") == reason);
}

TEST(RtdeClient, HandshakeV2WithAnESeriesStreamsAt500Hz) {
  TempDir dir;
  FakeUr ur(dir.path(), {"--version", "5.11.2"});
  RtdeClient c(optionsFor(ur));
  c.connect();
  EXPECT_EQ(c.protocol(), 2);
  EXPECT_EQ(c.version().major, 5u);
  EXPECT_EQ(c.version().minor, 11u);
  EXPECT_EQ(c.frequency(), 500.0);
  const auto samples = collect(c, 0.6);
  ASSERT_GT(samples.size(), 100u);
  EXPECT_NEAR(medianStep(samples), 0.002, 0.0004);
  EXPECT_EQ(samples.back().robot_mode, 7);
  EXPECT_EQ(samples.back().safety_mode, 1);
  const Json setup = ur.waitFor([](const Json& j) { return j.value("request", "") == "O"; }, 1);
  ASSERT_FALSE(setup.is_null());
  EXPECT_EQ(setup["frequency"], 500.0);
  EXPECT_EQ(setup["names"], Json(rtdeOutputNames()));
}

TEST(RtdeClient, Cb3StreamsAt125Hz) {
  TempDir dir;
  FakeUr ur(dir.path(), {"--version", "3.15.7"});
  RtdeClient c(optionsFor(ur));
  c.connect();
  EXPECT_EQ(c.frequency(), 125.0);
  const auto samples = collect(c, 1.1);  // rateHz() counts over the last second
  ASSERT_GT(samples.size(), 80u);
  EXPECT_NEAR(medianStep(samples), 0.008, 0.0008);
  EXPECT_GT(c.rateHz(), 80.0);
  EXPECT_LT(c.rateHz(), 140.0);
}

TEST(RtdeClient, FallsBackToProtocolV1) {
  TempDir dir;
  FakeUr ur(dir.path(), {"--max-protocol", "1", "--version", "3.3"});
  RtdeClient c(optionsFor(ur));
  c.connect();
  EXPECT_EQ(c.protocol(), 1);
  EXPECT_GT(collect(c, 0.3).size(), 10u);
  const Json refused = ur.waitFor([](const Json& j) { return j.value("request", "") == "V"; }, 0);
  ASSERT_FALSE(refused.is_null());
  EXPECT_EQ(refused["version"], 2);  // asked for v2 first
  EXPECT_EQ(refused["accepted"], false);
}

TEST(RtdeClient, JointsFollowTheTrajectoryWhilePermitted) {
  TempDir dir;
  FakeUr ur(dir.path(), {"--rate", "125"});
  RtdeClient c(optionsFor(ur));
  c.connect();
  const auto still = collect(c, 0.2);  // no permit yet: the robot holds its first pose
  ASSERT_FALSE(still.empty());
  for (double q : still.back().q) EXPECT_EQ(q, 0.0);
  Writer w(c, true, true);
  ASSERT_FALSE(ur.waitFor([](const Json& j) { return isState(j, "moving"); }, 2).is_null());
  const auto moving = collect(c, 0.5);
  ASSERT_GT(moving.size(), 20u);
  for (const auto& s : moving) {
    const double t = s.q[0] / kSlopes[0];  // every joint must be at the same trajectory time
    for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(s.q[j], kSlopes[j] * t, 1e-9);
  }
  EXPECT_GT(moving.back().q[0], moving.front().q[0]);
  EXPECT_NEAR(moving.back().qd[1], kSlopes[1], 1e-9);
  EXPECT_EQ(moving.back().runtime_state, 2u);
}

TEST(RtdeClient, PermitAndHeartbeatReachTheController) {
  TempDir dir;
  FakeUr ur(dir.path());
  RtdeClient c(optionsFor(ur));
  c.connect();
  RtdeInputs in;
  in.permit = true;
  in.halt = 0;
  in.heartbeat = 4242;
  in.speed_fraction = 0.5;
  EXPECT_NE(c.write(in), live::SteadyTime{});
  const Json j = ur.waitFor([](const Json& l) { return l["kind"] == "rtde_in"; }, 2);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["permit"], 1);
  EXPECT_EQ(j["heartbeat"], 4242);
  EXPECT_EQ(j["values"]["input_int_register_24"], 0);
  EXPECT_EQ(j["values"]["input_bit_register_64"], true);
  EXPECT_EQ(j["values"]["speed_slider_mask"], 1);
  EXPECT_EQ(j["values"]["speed_slider_fraction"], 0.5);
  const auto s = collect(c, 0.1);
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s.back().speed_scaling, 0.5);
}

TEST(RtdeClient, FrozenHeartbeatStopsTheTrajectory) {
  TempDir dir;
  FakeUr ur(dir.path(), {"--watchdog-hz", "10"});
  RtdeClient c(optionsFor(ur));
  c.connect();
  Writer w(c, true, true);
  ASSERT_FALSE(ur.waitFor([](const Json& j) { return isState(j, "moving"); }, 2).is_null());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  w.freeze();
  const auto frozen_at = std::chrono::steady_clock::now();
  const Json stop = ur.waitFor([](const Json& j) { return isState(j, "stopped", "watchdog"); }, 2);
  ASSERT_FALSE(stop.is_null());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - frozen_at).count(),
            1.0);
  collect(c, 0.05);
  const auto held = collect(c, 0.3);
  ASSERT_GT(held.size(), 10u);
  EXPECT_EQ(held.front().q, held.back().q);
  for (double v : held.back().qd) EXPECT_EQ(v, 0.0);
}

TEST(RtdeClient, PermitLowStopsTheTrajectory) {
  TempDir dir;
  FakeUr ur(dir.path());
  RtdeClient c(optionsFor(ur));
  c.connect();
  {
    Writer w(c, true, true);
    ASSERT_FALSE(ur.waitFor([](const Json& j) { return isState(j, "moving"); }, 2).is_null());
  }
  Writer low(c, false, true);  // heartbeat alive, permit low
  ASSERT_FALSE(
      ur.waitFor([](const Json& j) { return isState(j, "stopped", "permit"); }, 2).is_null());
}

TEST(RtdeClient, UnknownInputIsNotFoundNamingTheField) {
  TempDir dir;
  FakeUr ur(dir.path());
  RtdeClientOptions o = optionsFor(ur);
  o.halt_register = 99;
  RtdeClient c(o);
  try {
    c.connect();
    FAIL() << "connect() accepted input_int_register_99";
  } catch (const RtdeError& e) {
    EXPECT_NE(std::string(e.what()).find("input_int_register_99: NOT_FOUND"), std::string::npos)
        << e.what();
  }
}

TEST(RtdeClient, SecondClientOnTheSameInputsIsInUse) {
  TempDir dir;
  FakeUr ur(dir.path());
  auto first = std::make_unique<RtdeClient>(optionsFor(ur));
  first->connect();
  RtdeClient second(optionsFor(ur));
  try {
    second.connect();
    FAIL() << "a second client took the same inputs";
  } catch (const RtdeError& e) {
    EXPECT_NE(std::string(e.what()).find("input_int_register_24: IN_USE"), std::string::npos)
        << e.what();
  }
  first.reset();  // closing releases the inputs
  ASSERT_FALSE(ur.waitFor([](const Json& j) { return j["kind"] == "disconnect"; }, 2).is_null());
  RtdeClient third(optionsFor(ur));
  EXPECT_NO_THROW(third.connect());
}

TEST(RtdeClient, RefusedConnectionThrowsNetError) {
  TempDir dir;
  int port = 0;
  {
    FakeUr ur(dir.path());
    port = ur.rtdePort();
  }  // gone: nothing listens there now
  RtdeClientOptions o;
  o.port = port;
  o.connect_timeout = 0.5;
  RtdeClient c(o);
  EXPECT_THROW(c.connect(), NetError);
  EXPECT_EQ(c.write({}), live::SteadyTime{});
}

TEST(RtdeClient, KilledControllerEndsTheStream) {
  TempDir dir;
  FakeUr ur(dir.path());
  RtdeClient c(optionsFor(ur));
  c.connect();
  collect(c, 0.05);
  ur.kill();
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (c.connected() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_FALSE(c.connected());
  EXPECT_FALSE(c.error().empty());
  EXPECT_EQ(c.write({}), live::SteadyTime{});
}

}  // namespace
}  // namespace cellguard::robot
