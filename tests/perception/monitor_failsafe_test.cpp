// The fail-safe rules (fail safe; unseen is not empty), each on the monitor as a whole.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/perception/monitor_fixture.hpp"

namespace cellguard::perception {
namespace {

using test::MonitorHarness;
using test::Scene;

const geometry::JointVector kHome = test::reachPose(1.6);

TEST(FailSafe, WatchdogHaltsWhenNoFrameArrivesAndTheHaltStays) {
  MonitorHarness h;
  h.startRunning(kHome);
  const double last = h.time();
  EXPECT_TRUE(h.monitor().tick(last + 0.05).empty());  // within 2 periods (66.7 ms)
  EXPECT_EQ(h.monitor().state(), SafetyState::kRun);
  const auto events = h.monitor().tick(last + 0.07);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].to, SafetyState::kHalt);
  EXPECT_EQ(events[0].reason, Reason::kWatchdog);
  EXPECT_EQ(h.step({}, kHome).state, SafetyState::kHalt);  // frames again: still halted
  // A late frame halts by itself too, without tick().
  MonitorHarness late;
  late.startRunning(kHome);
  late.skipTime(0.1);
  EXPECT_TRUE(test::hasTransition(late.step({}, kHome), SafetyState::kHalt, Reason::kWatchdog));
}

TEST(FailSafe, FrozenFrameHaltsAfterTheConfiguredRepeats) {
  MonitorHarness h;
  h.startRunning(kHome);
  DepthFrame frozen = h.renderer().render({}, 0, 0.0, 1.0, 99);
  Scene robot;
  robot.addRobot(h.robot().bodyAt(kHome));
  frozen = h.renderer().render(robot, 0, 0.0, 1.0, 99);
  EXPECT_EQ(h.stepWith(frozen, kHome).state, SafetyState::kRun);  // first time: a fresh frame
  FrameResult r;
  for (int i = 0; i < 2; ++i) {
    r = h.stepWith(frozen, kHome);
    EXPECT_FALSE(r.evaluated);
    EXPECT_EQ(r.state, SafetyState::kRun);
  }
  r = h.stepWith(frozen, kHome);  // third repeat
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kFrozenFrame));
}

TEST(FailSafe, UnknownPoseOrUnknownObjectHalts) {
  MonitorHarness h;
  h.startRunning(kHome);
  DepthFrame f = h.renderer().render({}, 100, h.time() + h.period(), 1.0, 5);
  RobotState invalid;
  invalid.timestamp = f.timestamp;
  invalid.valid = false;
  const FrameResult r = h.monitor().process(f, invalid);
  EXPECT_FALSE(r.evaluated);
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kUnknownPose));

  MonitorHarness o;
  o.startRunning(kHome);
  EXPECT_TRUE(test::hasTransition(o.step({}, kHome, "no_such_object"), SafetyState::kHalt,
                                  Reason::kUnknownPose));
}

TEST(FailSafe, BadFrameHaltsWithAMessageNamingIt) {
  MonitorHarness h;
  h.startRunning(kHome);
  DepthFrame f;
  f.width = 640;
  f.height = 480;
  f.depth_mm.assign(640 * 480, 1000);
  const FrameResult r = h.stepWith(f, kHome);
  ASSERT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kBadFrame));
  EXPECT_NE(r.events.back().detail.find("640x480"), std::string::npos);
  EXPECT_NE(r.events.back().detail.find("frame"), std::string::npos);
}

// Blank out the pixels that see a set of grid cells at table level.
void blind(DepthFrame& f, const geometry::PinholeCamera& cam, const geometry::WorkspaceGrid& grid,
           const geometry::Mask& cells) {
  for (size_t i = 0; i < f.depth_mm.size(); ++i) {
    const Eigen::Vector3d p = cam.origin() + 2.5 * cam.robotRays()[i].cast<double>();
    const auto c = grid.cellOf(p.x(), p.y());
    if (c && cells.at(grid.index(*c))) f.depth_mm[i] = 0;
  }
}

TEST(FailSafe, InvalidDepthPersistingInTheDangerZoneHalts) {
  MonitorHarness h;
  h.startRunning(kHome);
  // The inside of Z_d, 3 cells from its edges: a blind patch there touches no change and no
  // cell outside the zones, so only the bulk rule applies: 3 frames in a row at >= 5 % of Z_d.
  const geometry::Mask danger = ~(~h.monitor().zones().danger).dilated(3.0);
  FrameResult r;
  for (int i = 0; i < 2; ++i) {
    r = h.step({}, kHome, "", 0.0, [&](DepthFrame& f) { blind(f, h.camera(), h.grid(), danger); });
    EXPECT_EQ(r.state, SafetyState::kRun) << i;
  }
  EXPECT_EQ(h.step({}, kHome).state, SafetyState::kRun);  // one good frame resets the count
  for (int i = 0; i < 3; ++i) {
    r = h.step({}, kHome, "", 0.0, [&](DepthFrame& f) { blind(f, h.camera(), h.grid(), danger); });
  }
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kBlindDangerZone));
}

TEST(FailSafe, ChangeContinuingIntoUnknownDangerCellsHalts) {
  MonitorHarness h;
  h.startRunning(kHome);
  const geometry::Zones zones = h.monitor().zones();
  // A forearm lying in Z_h right next to Z_d, and a dead patch covering the Z_d side of it.
  const Eigen::Vector2d spot = h.dangerSpot();
  Scene arm;
  arm.boxes.push_back(test::handBox(spot.x(), spot.y() + 0.05, 0.08, 0.06));
  geometry::Mask dead(h.grid().width(), h.grid().height());
  const auto c = *h.grid().cellOf(spot.x(), spot.y());
  for (int dy = -8; dy <= 0; ++dy)
    for (int dx = -6; dx <= 6; ++dx)
      if (h.grid().contains({c.ix + dx, c.iy + dy})) dead.set(c.ix + dx, c.iy + dy);
  dead &= zones.danger;
  ASSERT_GT(dead.count(), 20);
  const FrameResult r =
      h.step(arm, kHome, "", 0.0, [&](DepthFrame& f) { blind(f, h.camera(), h.grid(), dead); });
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_TRUE(test::hasReason(r, Reason::kUnseenIntrusion));
}

TEST(FailSafe, CameraMovedFaultsAndNothingResumes) {
  MonitorHarness h;
  h.startRunning(kHome);
  geometry::CameraConfig moved_cfg = h.setup().camera;
  moved_cfg.T_robot_camera.translate(Eigen::Vector3d(0.0, 0.0, -0.15));  // 15 cm lower
  const geometry::PinholeCamera moved(moved_cfg);
  const test::Renderer bumped(moved, Scene{});
  FrameResult r;
  for (int i = 0; i < 3; ++i) r = h.stepWith(bumped.render({}, 0, 0.0, 1.0, 30 + i), kHome);
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kFault, Reason::kCameraMoved));
  r = h.pressEnableWith("GO", {}, kHome);
  EXPECT_EQ(r.state, SafetyState::kFault);
}

TEST(FailSafe, DefaultResultIsHalt) {
  const FrameResult r;
  EXPECT_FALSE(r.evaluated);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_FALSE(r.robotMayMove());
}

TEST(FailSafe, PaddingLargerThanTheRobotMarginIsRefused) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.self_filter.max_body_speed = 5.0;  // 0.02 + 5 * 0.02 = 0.12 m > ω = 0.10 m
  EXPECT_THROW(Monitor{setup}, std::invalid_argument);
}

}  // namespace
}  // namespace cellguard::perception
