// The ros1 link against a real roscore: a roscpp subscriber in the test, and `rostopic echo`
// as a late subscriber in another process for the latched state.
#include "app/ros1/ros1_link.hpp"

#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float32.h>
#include <std_msgs/String.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <mutex>

#include "perception/monitor.hpp"
#include "tests/ros1/ros1_test_support.hpp"

namespace cellguard::ros1 {
namespace {

using test::waitFor;

/// Everything the link published, as one subscriber saw it.
struct Seen {
  std::mutex mutex;
  std::vector<std::string> states;
  std::vector<bool> permits;
  std::vector<float> distances;
  std::vector<nav_msgs::OccupancyGrid> zones;
};

class Ros1LinkTest : public test::RosCoreTest {
 protected:
  void SetUp() override {
    test::RosCoreTest::SetUp();
    if (HasFatalFailure()) return;
    grid_.width = 40;
    grid_.height = 30;
    grid_.cell_size = 0.05;
    grid_.origin_x = -1.0;
    grid_.origin_y = -0.75;
    link_ = makeRos1Link(live_, clock_, grid_);
  }
  void subscribe() {
    ros::NodeHandle nh;
    subs_.push_back(nh.subscribe<std_msgs::String>("/cellguard/state", 10, [this](auto m) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.states.push_back(m->data);
    }));
    subs_.push_back(nh.subscribe<std_msgs::Bool>("/cellguard/safe_to_move", 100, [this](auto m) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.permits.push_back(m->data);
    }));
    subs_.push_back(nh.subscribe<std_msgs::Float32>("/cellguard/min_distance", 100, [this](auto m) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.distances.push_back(m->data);
    }));
    subs_.push_back(nh.subscribe<nav_msgs::OccupancyGrid>("/cellguard/zones", 10, [this](auto m) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.zones.push_back(*m);
    }));
    // safe_to_move has a subscriber once send() reports a time.
    ASSERT_TRUE(waitFor([&] { return link_->health().connected; }, 5.0));
  }
  live::Decision decision(std::uint64_t seq, perception::SafetyState state) const {
    live::Decision d;
    d.seq = seq;
    d.state = state;
    d.may_move = state == perception::SafetyState::kRun;
    d.speed_fraction = d.may_move ? 1.0 : 0.0;
    d.time = clock_.now();
    return d;
  }
  template <class T>
  std::vector<T> copy(std::vector<T> Seen::*field) {
    std::lock_guard<std::mutex> lock(seen_.mutex);
    return seen_.*field;
  }

  config::LiveConfig live_;
  live::MonitorClock clock_;
  geometry::GridConfig grid_;
  std::unique_ptr<live::RobotLink> link_;
  std::vector<ros::Subscriber> subs_;
  Seen seen_;
};

TEST_F(Ros1LinkTest, PublishesPermitDistanceAndState) {
  EXPECT_EQ(link_->send(decision(1, perception::SafetyState::kHalt)), live::SteadyTime{});
  subscribe();
  live::Decision run = decision(2, perception::SafetyState::kRun);
  run.min_distance = 0.75;
  EXPECT_NE(link_->send(run), live::SteadyTime{});
  live::Decision halt = decision(3, perception::SafetyState::kHalt);
  halt.may_move = true;  // inconsistent: the permit follows the state
  link_->send(halt);
  ASSERT_TRUE(waitFor([&] { return copy(&Seen::permits).size() >= 2; }, 2.0));
  ASSERT_TRUE(waitFor([&] { return copy(&Seen::states).size() >= 3; }, 2.0));
  // A re-advertisement after a master hiccup repeats the latched state: compare the changes.
  std::vector<std::string> changes = copy(&Seen::states);
  changes.erase(std::unique(changes.begin(), changes.end()), changes.end());
  EXPECT_EQ(changes, (std::vector<std::string>{"HALT", "RUN", "HALT"}));
  const auto permits = copy(&Seen::permits);
  EXPECT_EQ(std::vector<bool>(permits.end() - 2, permits.end()), (std::vector<bool>{true, false}));
  const auto distances = copy(&Seen::distances);
  ASSERT_GE(distances.size(), 2u);
  EXPECT_FLOAT_EQ(distances[distances.size() - 2], 0.75f);
  EXPECT_TRUE(std::isnan(distances.back()));
  const std::size_t states = copy(&Seen::states).size();
  const std::uint64_t reconnects = link_->health().reconnects;
  link_->send(decision(4, perception::SafetyState::kHalt));  // no change: no new state message
  ASSERT_TRUE(waitFor([&] { return copy(&Seen::permits).size() >= 3; }, 2.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (link_->health().reconnects == reconnects) {
    EXPECT_EQ(copy(&Seen::states).size(), states);
  }
  EXPECT_TRUE(link_->poll().hold.empty());
  EXPECT_FALSE(link_->providesJoints());
}

TEST_F(Ros1LinkTest, LateSubscriberInAnotherProcessSeesTheLatchedState) {
  link_->send(decision(1, perception::SafetyState::kWaitConfirm));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // rostopic is a separate Python process: the state reaches it over TCPROS, latched.
  FILE* echo = ::popen("timeout 20 rostopic echo -n 1 /cellguard/state 2>&1", "r");
  ASSERT_NE(echo, nullptr);
  std::string output;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), echo)) output += buffer.data();
  EXPECT_EQ(::pclose(echo), 0) << output;
  EXPECT_NE(output.find("data: \"WAIT_CONFIRM\""), std::string::npos) << output;
}

TEST_F(Ros1LinkTest, PublishesTheZonesAsAnOccupancyGrid) {
  subscribe();
  perception::MonitorSetup setup;
  setup.grid = grid_;
  setup.camera.intrinsics.width = 64;
  setup.camera.intrinsics.height = 48;
  setup.camera.intrinsics.fx = setup.camera.intrinsics.fy = 50.0;
  setup.camera.intrinsics.cx = 32.0;
  setup.camera.intrinsics.cy = 24.0;
  perception::Monitor monitor(setup);
  perception::DepthFrame frame;
  frame.width = 64;
  frame.height = 48;
  frame.depth_mm.assign(64 * 48, 2000);
  perception::RobotState robot;
  robot.valid = true;
  robot.q = {0.0, -1.57, 1.57, -1.57, -1.57, 0.0};
  monitor.process(frame, robot);
  const geometry::Zones& zones = monitor.zones();
  ASSERT_EQ(zones.danger.size(), grid_.width * grid_.height);
  ASSERT_TRUE(zones.robot.any());
  ASSERT_TRUE(zones.danger.any());
  live::Decision d = decision(1, perception::SafetyState::kHalt);
  d.monitor = &monitor;
  for (int i = 0; i < 20; ++i) {  // 20 decisions in 0.2 s: one or two grids at 5 Hz
    d.seq = i;
    link_->send(d);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(waitFor([&] { return !copy(&Seen::zones).empty(); }, 2.0));
  const auto grids = copy(&Seen::zones);
  EXPECT_LE(grids.size(), 2u);
  const nav_msgs::OccupancyGrid& g = grids.front();
  EXPECT_EQ(g.header.frame_id, "base");
  EXPECT_EQ(g.info.width, 40u);
  EXPECT_EQ(g.info.height, 30u);
  EXPECT_FLOAT_EQ(g.info.resolution, 0.05f);
  EXPECT_DOUBLE_EQ(g.info.origin.position.x, -1.0);
  EXPECT_DOUBLE_EQ(g.info.origin.position.y, -0.75);
  ASSERT_EQ(g.data.size(), 1200u);
  for (int i = 0; i < 1200; ++i) {
    const int expected = zones.danger.at(i) ? 100 : zones.robot.at(i) ? 50 : 0;
    ASSERT_EQ(g.data[i], expected) << "cell " << i;
  }
}

TEST_F(Ros1LinkTest, CloseSendsTheLastPermitLow) {
  subscribe();
  link_->send(decision(1, perception::SafetyState::kRun));
  ASSERT_TRUE(waitFor([&] { return !copy(&Seen::permits).empty(); }, 2.0));
  link_->close();
  ASSERT_TRUE(waitFor([&] { return copy(&Seen::permits).size() >= 2; }, 2.0));
  EXPECT_FALSE(copy(&Seen::permits).back());
  EXPECT_EQ(link_->send(decision(2, perception::SafetyState::kRun)), live::SteadyTime{});
  link_->close();  // idempotent
  EXPECT_FALSE(link_->health().connected);
}

}  // namespace
}  // namespace cellguard::ros1
