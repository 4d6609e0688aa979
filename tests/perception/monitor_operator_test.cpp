// The operator's side of the monitor: virtual buttons, CONFIRM of still regions, commands from
// other inputs, start-up learning of the background, the distance report.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include "geometry/zones.hpp"
#include "tests/perception/monitor_fixture.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard::perception {
namespace {

using test::MonitorHarness;
using test::Scene;

const geometry::JointVector kHome = test::reachPose(1.6);
const geometry::JointVector kLater = test::reachPose(1.2);

// A point in Z_d at `later` whose 8 cm surroundings lie in Z_h at `now`, as far toward the
// operator (+y) as possible: a place the danger zone will reach when the arm swings.
Eigen::Vector2d futureDangerSpot(const MonitorHarness& h, const geometry::JointVector& now,
                                 const geometry::JointVector& later) {
  const auto& g = h.grid();
  const geometry::Zones z0 = geometry::computeZones(g, h.robot().bodyAt(now), h.setup().zones);
  const geometry::Zones z1 = geometry::computeZones(g, h.robot().bodyAt(later), h.setup().zones);
  const geometry::Mask near = (z0.robot | z0.danger).dilated(8.0);
  int best = -1;
  for (int c = 0; c < g.size(); ++c) {
    if (z1.danger.at(c) && !near.at(c) && (best < 0 || g.cellAt(c).iy > g.cellAt(best).iy))
      best = c;
  }
  EXPECT_GE(best, 0);
  return g.center(g.cellAt(std::max(0, best)));
}

// Swings the base from `now` toward `later` in 0.01 rad steps until the state leaves RUN.
FrameResult swingUntilStopped(MonitorHarness& h, const std::function<Scene(int)>& scene,
                              geometry::JointVector& q) {
  FrameResult r;
  for (int i = 0; i < 60; ++i) {
    q[0] += (kLater[0] - kHome[0]) / 40.0;
    r = h.step(scene(i), q);
    if (r.state != SafetyState::kRun) break;
  }
  return r;
}

TEST(Operator, AButtonPressIsNeitherAnIntrusionNorAModelChange) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.confirm.still_time = 0.3;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  const long writes = h.monitor().background().columnWrites();
  Scene go;
  go.boxes.push_back(h.onButton("GO"));
  for (int i = 0; i < 20; ++i) {  // held longer than the still time
    const FrameResult r = h.step(go, kHome);
    ASSERT_EQ(r.state, SafetyState::kRun);
    ASSERT_EQ(r.clusters.size(), 1u);
    EXPECT_TRUE(r.clusters[0].press);
    EXPECT_TRUE(r.confirm_requests.empty());
  }
  int m_h = 0;
  for (const auto v : h.monitor().humanChanges()) m_h += v;
  EXPECT_EQ(m_h, 0);
  EXPECT_EQ(h.monitor().background().columnWrites(), writes);
}

TEST(Operator, AHandOnAButtonInsideTheDangerZoneStillHalts) {
  MonitorHarness h;
  const geometry::JointVector toward = test::reachPose(0.0);  // reaching toward the buttons
  h.startRunning(kHome);
  const auto& b = h.setup().buttons[2].button;  // CONFIRM (engine_assembly.yaml)
  ASSERT_EQ(h.setup().buttons[2].name, "CONFIRM");
  const geometry::Zones zones =
      geometry::computeZones(h.grid(), h.robot().bodyAt(toward), h.setup().zones);
  ASSERT_TRUE(zones.danger.at(h.grid().index(*h.grid().cellOf(b.x, b.y))));
  EXPECT_EQ(h.step({}, toward).state, SafetyState::kRun);
  Scene press;
  press.boxes.push_back(h.onButton("CONFIRM"));
  const FrameResult r = h.step(press, toward);
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kIntrusion));
}

TEST(Operator, StopActsAtOnceAndGoNeedsEnable) {
  MonitorHarness h;
  h.startRunning(kHome);
  Scene stop;
  stop.boxes.push_back(h.onButton("STOP"));
  FrameResult r = h.step(stop, kHome);  // the first frame it is seen
  EXPECT_EQ(r.state, SafetyState::kStop);
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kStop, Reason::kStopCommand));
  for (int i = 0; i < 5; ++i) h.step({}, kHome);
  Scene go;
  go.boxes.push_back(h.onButton("GO"));
  for (int i = 0; i < 15; ++i) EXPECT_EQ(h.step(go, kHome).state, SafetyState::kStop);
  EXPECT_EQ(h.pressEnableWith("GO", {}, kHome).state, SafetyState::kRun);
}

TEST(Operator, StillBoxMetByTheDangerZoneIsConfirmedIntoTheModel) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.confirm.still_time = 0.5;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  // A box put down in Z_h where the danger zone will reach when the arm swings.
  const Eigen::Vector2d spot = futureDangerSpot(h, kHome, kLater);
  Scene box;
  box.boxes.push_back(test::handBox(spot.x(), spot.y(), 0.1, 0.1));
  for (int i = 0; i < 20; ++i) ASSERT_EQ(h.step(box, kHome).state, SafetyState::kRun);
  geometry::JointVector q = kHome;
  FrameResult r = swingUntilStopped(
      h, [&](int) { return box; }, q);
  ASSERT_EQ(r.state, SafetyState::kWaitConfirm);
  ASSERT_EQ(r.confirm_requests.size(), 1u);
  EXPECT_GT(r.confirm_requests[0].cells.size(), 60u);
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kWaitConfirm, Reason::kStillRegion));
  Scene pressing = box;
  pressing.boxes.push_back(h.onButton("ENABLE"));
  pressing.boxes.push_back(h.onButton("CONFIRM"));
  for (int i = 0; i < 12 && r.state != SafetyState::kRun; ++i) r = h.step(pressing, q);
  EXPECT_EQ(r.state, SafetyState::kRun);
  const int cell = h.grid().index(*h.grid().cellOf(spot.x(), spot.y()));
  EXPECT_NEAR(h.monitor().background().heights()[static_cast<size_t>(cell)], 0.1, 0.01);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(h.step(box, q).state, SafetyState::kRun);
}

TEST(Operator, ARegionJoinedToAMovingArmIsNeverOffered) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.confirm.still_time = 0.5;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  const Eigen::Vector2d at = futureDangerSpot(h, kHome, kLater);
  auto scene = [&](int i) {
    Scene s;
    s.boxes.push_back(test::handBox(at.x(), at.y(), 0.1, 0.1));
    // A forearm resting on the box and waving: one cluster with it.
    const double wave = 0.03 * std::sin(i * 0.7);
    s.capsules.push_back({{at.x() + wave, at.y() + 0.02, 0.13}, {at.x() + wave, 1.3, 0.6}, 0.04});
    return s;
  };
  for (int i = 0; i < 20; ++i) {
    const FrameResult r = h.step(scene(i), kHome);
    ASSERT_EQ(r.state, SafetyState::kRun);
    EXPECT_TRUE(r.confirm_requests.empty());
  }
  geometry::JointVector q = kHome;
  const FrameResult r = swingUntilStopped(
      h, [&](int i) { return scene(20 + i); }, q);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_TRUE(r.confirm_requests.empty());
}

TEST(Operator, CommandsFromAnotherInputUseTheSameRules) {
  MonitorHarness h;
  h.step({}, kHome);
  auto ev = h.monitor().command({CommandKind::kResume, "hololens"}, h.time());
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].to, SafetyState::kRun);
  EXPECT_NE(ev[0].detail.find("hololens"), std::string::npos);
  ev = h.monitor().command({CommandKind::kStop, "web"}, h.time());
  EXPECT_EQ(h.monitor().state(), SafetyState::kStop);
  // The latest frame is older than the watchdog limit: nothing is vouched for, refuse.
  ev = h.monitor().command({CommandKind::kResume, "web"}, h.time() + 1.0);
  EXPECT_EQ(h.monitor().state(), SafetyState::kStop);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].reason, Reason::kDangerZoneNotClear);
}

TEST(Operator, LearnsTheBackgroundAtStartUpAndRoundTripsItAsBt) {
  Scene base;
  base.boxes.push_back(test::handBox(-0.6, 0.7, 0.2, 0.15));
  MonitorHarness h(test::engineSetup(), base, /*learn=*/true);
  EXPECT_TRUE(h.monitor().learning());
  FrameResult r;
  for (int i = 0; i < 30; ++i) {
    r = h.step({}, kHome);
    EXPECT_FALSE(r.evaluated);
  }
  EXPECT_FALSE(h.monitor().learning());
  const auto& bg = h.monitor().background().heights();
  const auto& grid = h.grid();
  EXPECT_NEAR(bg[static_cast<size_t>(grid.index(*grid.cellOf(-0.6, 0.7)))], 0.15, 0.006);
  // Under the resting robot the model is the table, not the robot.
  const Eigen::Vector3d elbow = h.robot().bodyAt(kHome).links[3].a;
  EXPECT_NEAR(bg[static_cast<size_t>(grid.index(*grid.cellOf(elbow.x(), elbow.y())))], 0.0, 0.006);
  r = h.step({}, kHome);
  EXPECT_TRUE(r.evaluated);
  EXPECT_TRUE(r.clusters.empty());
  EXPECT_EQ(r.state, SafetyState::kHalt);  // learning does not start the robot
  const auto path = test::scratchFile("monitor.bt");
  h.monitor().saveBackground(path);
  const BackgroundModel loaded =
      BackgroundModel::load(path, grid, 0.0, 2.0, backgroundIdentity(h.setup()));
  std::filesystem::remove(path);
  for (size_t c = 0; c < bg.size(); ++c) EXPECT_FLOAT_EQ(loaded.heights()[c], bg[c]);
}

TEST(Operator, ReportsTheDistanceBetweenChangesAndTheRobot) {
  MonitorHarness h;
  h.startRunning(kHome);
  const geometry::RobotBody body = h.robot().bodyAt(kHome);
  Scene hand;
  hand.spheres.push_back({{-0.5, 0.8, 0.2}, 0.06});
  const FrameResult r = h.step(hand, kHome);
  ASSERT_EQ(r.clusters.size(), 1u);
  // The nearest seen point of the sphere's top lies within a few cm of its nearest point.
  const double to_centre = body.signedDistance({-0.5, 0.8, 0.2});
  EXPECT_GT(r.min_distance, to_centre - 0.06 - 0.01);
  EXPECT_LT(r.min_distance, to_centre + 0.03);
  EXPECT_GE(r.times.total, r.times.deproject + r.times.self_filter_rasterise);
  EXPECT_GT(r.times.self_filter_rasterise, 0.0);
}

}  // namespace
}  // namespace cellguard::perception
