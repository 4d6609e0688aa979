// zones.mode speed_separation (ISO/TS 15066): the monitor reports the share of its speed the
// robot may keep, from the distance between the changes and the moving body, and halts when even
// a standing robot could not keep the protective separation. Exact synthetic renders of the
// engine-assembly cell, 1 mm noise.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/perception/monitor_fixture.hpp"

namespace cellguard::perception {
namespace {

using test::MonitorHarness;
using test::Scene;

const geometry::JointVector kHome = test::reachPose(1.6);

MonitorSetup separationSetup(ZoneMode mode) {
  MonitorSetup s = test::engineSetup();
  s.separation.mode = mode;
  s.separation.robot_stop_time = 0.15;
  s.separation.robot_stop_distance = 0.06;
  s.detection.min_cluster_size = 12;  // d = 39 mm: C = 0.2 m
  return s;
}

// A 6 cm hand, 10 cm high, whose nearest point lies about `distance` [m] from the robot's body
// at q, toward the operator (+y) from the tool.
Scene handAt(const MonitorHarness& h, const geometry::JointVector& q, double distance) {
  const geometry::RobotBody body = h.robot().bodyAt(q);
  const Eigen::Vector3d tool = h.robot().tool(q).translation();
  double y = tool.y();
  while (body.signedDistance({tool.x(), y - 0.03, 0.1}) < distance) y += 0.005;
  Scene s;
  s.boxes.push_back(test::handBox(tool.x(), y, 0.06, 0.1));
  return s;
}

// The arm swings at about 0.9 rad/s; the frame after each step is the one judged.
FrameResult stepMoving(MonitorHarness& h, geometry::JointVector& q, const Scene& scene) {
  q[0] += 0.03;
  return h.step(scene, q);
}

TEST(MonitorSpeedSeparation, TheAllowedSpeedFallsAsAChangeNearsTheMovingRobot) {
  MonitorHarness h(separationSetup(ZoneMode::kSpeedSeparation));
  h.startRunning(kHome);
  geometry::JointVector q = kHome;
  const FrameResult empty = stepMoving(h, q, {});
  ASSERT_EQ(empty.state, SafetyState::kRun);
  EXPECT_DOUBLE_EQ(empty.speed_fraction, 1.0);
  stepMoving(h, q, {});
  geometry::JointVector next = q;
  next[0] += 0.03;
  const FrameResult far = stepMoving(h, q, handAt(h, next, 1.0));
  next[0] += 0.03;
  const FrameResult near = stepMoving(h, q, handAt(h, next, 0.6));
  ASSERT_EQ(far.state, SafetyState::kRun);
  ASSERT_EQ(near.state, SafetyState::kRun);
  EXPECT_GT(far.speed_fraction, near.speed_fraction);
  EXPECT_GT(near.speed_fraction, 0.0);
  EXPECT_LT(near.speed_fraction, 1.0);
}

TEST(MonitorSpeedSeparation, ItHaltsWhenEvenAStandingRobotIsTooClose) {
  // v_h T_r + C + Z = 1.6 * 0.144 + 0.2 + 0.02 = 0.45 m; the hand is 0.40 m from the body,
  // outside the 0.35 m of Z_r and Z_d.
  for (const ZoneMode mode : {ZoneMode::kFixed, ZoneMode::kSpeedSeparation}) {
    MonitorHarness h(separationSetup(mode));
    h.startRunning(kHome);
    geometry::JointVector q = kHome;
    stepMoving(h, q, {});
    geometry::JointVector next = q;
    next[0] += 0.03;
    const FrameResult r = stepMoving(h, q, handAt(h, next, 0.40));
    ASSERT_EQ(r.clusters.size(), 1u);
    EXPECT_FALSE(r.clusters[0].in_danger);
    if (mode == ZoneMode::kFixed) {
      EXPECT_EQ(r.state, SafetyState::kRun);
      EXPECT_DOUBLE_EQ(r.speed_fraction, 1.0);
    } else {
      EXPECT_EQ(r.state, SafetyState::kHalt);
      EXPECT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kSeparationLost));
      EXPECT_DOUBLE_EQ(r.speed_fraction, 0.0);
    }
  }
}

}  // namespace
}  // namespace cellguard::perception
