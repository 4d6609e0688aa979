#include "app/robot/ur/dashboard_client.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <type_traits>

#include "tests/robot/fake_ur_process.hpp"

namespace cellguard::robot {
namespace {

using test::FakeUr;
using test::TempDir;
using Json = nlohmann::json;

// The client has no member that could resume or re-arm a robot, and no way to send free text:
// each of these detectors must find nothing.
template <class T, class = void>
struct HasPlay : std::false_type {};
template <class T>
struct HasPlay<T, std::void_t<decltype(std::declval<T&>().play())>> : std::true_type {};
template <class T, class = void>
struct HasUnlock : std::false_type {};
template <class T>
struct HasUnlock<T, std::void_t<decltype(std::declval<T&>().unlockProtectiveStop())>>
    : std::true_type {};
template <class T, class = void>
struct HasPowerOn : std::false_type {};
template <class T>
struct HasPowerOn<T, std::void_t<decltype(std::declval<T&>().powerOn())>> : std::true_type {};
template <class T, class = void>
struct HasBrakeRelease : std::false_type {};
template <class T>
struct HasBrakeRelease<T, std::void_t<decltype(std::declval<T&>().brakeRelease())>>
    : std::true_type {};
template <class T, class = void>
struct SendsText : std::false_type {};
template <class T>
struct SendsText<T, std::void_t<decltype(std::declval<T&>().request(std::string()))>>
    : std::true_type {};

TEST(DashboardClient, CannotSendPlayUnlockPowerOnOrBrakeRelease) {
  static_assert(!HasPlay<DashboardClient>::value, "no play()");
  static_assert(!HasUnlock<DashboardClient>::value, "no unlockProtectiveStop()");
  static_assert(!HasPowerOn<DashboardClient>::value, "no powerOn()");
  static_assert(!HasBrakeRelease<DashboardClient>::value, "no brakeRelease()");
  static_assert(!SendsText<DashboardClient>::value, "request() takes only a DashboardCommand");
  const auto texts = dashboardCommandTexts();
  EXPECT_EQ(texts, (std::vector<std::string>{"pause", "stop", "robotmode", "safetymode",
                                             "safetystatus", "programState"}));
  for (const char* banned : {"play", "unlock protective stop", "power on", "brake release",
                             "close safety popup", "restart safety"}) {
    EXPECT_EQ(std::count(texts.begin(), texts.end(), banned), 0) << banned;
  }
}

TEST(DashboardClient, TalksToTheDashboardServer) {
  TempDir dir;
  FakeUr ur(dir.path());
  DashboardClient d("127.0.0.1", ur.dashboardPort(), 1.0);
  d.connect();
  EXPECT_EQ(d.greeting(), "Connected: Universal Robots Dashboard Server");
  EXPECT_EQ(d.robotMode(), "Robotmode: RUNNING");
  EXPECT_EQ(d.safetyMode(), "Safetymode: NORMAL");
  EXPECT_EQ(d.safetyStatus(), "Safetystatus: NORMAL");
  EXPECT_EQ(d.programState(), "PLAYING cellguard.urp");
  EXPECT_EQ(d.pause(), "Pausing program");
  EXPECT_EQ(d.programState(), "PAUSED cellguard.urp");
  EXPECT_EQ(d.stop(), "Stopped");
  EXPECT_EQ(d.programState(), "STOPPED cellguard.urp");
  const Json pause = ur.waitFor([](const Json& j) { return j.value("command", "") == "pause"; }, 1);
  ASSERT_FALSE(pause.is_null());
  EXPECT_EQ(pause["reply"], "Pausing program");
}

TEST(DashboardClient, SilentServerTimesOut) {
  int port = 0;
  Socket listener = listenTcp("127.0.0.1", 0, port);  // accepts (backlog) but never answers
  DashboardClient d("127.0.0.1", port, 0.2);
  const auto start = std::chrono::steady_clock::now();
  try {
    d.connect();
    FAIL() << "connect() returned without a greeting";
  } catch (const DashboardError& e) {
    EXPECT_NE(std::string(e.what()).find("no reply in time"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  EXPECT_FALSE(d.connected());
  EXPECT_THROW(d.pause(), DashboardError);
}

TEST(DashboardClient, KilledServerIsAnError) {
  TempDir dir;
  FakeUr ur(dir.path());
  DashboardClient d("127.0.0.1", ur.dashboardPort(), 1.0);
  d.connect();
  ur.kill();
  EXPECT_THROW(d.robotMode(), DashboardError);
  EXPECT_FALSE(d.connected());
}

}  // namespace
}  // namespace cellguard::robot
