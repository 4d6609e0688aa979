// One test per pitfall that breaks a naive monitor (docs/monitor.md), on exact synthetic renders of
// the engine-assembly cell with 1 mm depth noise. Each states the scene it relies on.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tests/perception/monitor_fixture.hpp"

namespace cellguard::perception {
namespace {

using test::MonitorHarness;
using test::Scene;

const geometry::JointVector kHome = test::reachPose(1.6);  // reaching away from the operator

geometry::JointVector sweep(int frame, double speed) {
  // Base turns at `speed` rad/s; at ~0.8 m reach the tool moves at ~0.8 * speed m/s.
  return test::reachPose(1.6 + 0.3 * std::sin(speed * frame / 30.0 / 0.3));
}

// Ghosts: a robot sweeping over an empty table is self-filtered; its trail is table again, so
// nothing reads as a change in Z_d and the model never takes the robot's body.
TEST(Pitfalls, MovingRobotOverAnEmptyTableNeverHalts) {
  MonitorHarness h;
  h.startRunning(kHome);
  const long writes = h.monitor().background().columnWrites();
  for (int i = 0; i < 40; ++i) {
    const FrameResult r = h.step({}, sweep(i, 1.0));
    ASSERT_EQ(r.state, SafetyState::kRun) << "frame " << i;
    EXPECT_TRUE(r.clusters.empty()) << "frame " << i;
  }
  EXPECT_EQ(h.monitor().background().columnWrites(), writes);
}

// The carried object: attached, it is filtered with the robot; released inside Z_r, it becomes
// background, and the robot leaving it behind does not halt.
TEST(Pitfalls, CarriedObjectIsFilteredAndBecomesBackgroundWhenReleased) {
  MonitorHarness h;
  h.startRunning(kHome);
  for (int i = 0; i < 20; ++i) {
    const FrameResult r = h.step({}, sweep(i, 1.0), "motor_frame");
    ASSERT_EQ(r.state, SafetyState::kRun) << "carrying, frame " << i;
    EXPECT_TRUE(r.clusters.empty());
  }
  // Set it down where it is and open the gripper; the object stays where it was released.
  const geometry::JointVector at = sweep(20, 1.0);
  geometry::ObjectConfig frame_cfg = h.setup().objects[0];
  ASSERT_EQ(frame_cfg.name, "motor_frame");
  const geometry::RobotBody held = h.robot().bodyAt(at, &frame_cfg);
  Scene left;
  left.oriented_boxes.push_back(*held.object);
  int taken = 0;
  for (int i = 0; i < 60; ++i) {
    // Hold still for a few frames, then swing away to the other side.
    const geometry::JointVector q = i < 5 ? at : test::reachPose(at[0] + 0.02 * (i - 4));
    const FrameResult r = h.step(left, q);
    ASSERT_EQ(r.state, SafetyState::kRun) << "after release, frame " << i;
    taken += r.model_cells_updated;
  }
  EXPECT_GT(taken, 300);  // the 40 x 30 cm frame's top
  const Eigen::Vector3d c = held.object->pose.translation();
  const auto cell = h.grid().cellOf(c.x(), c.y());
  EXPECT_NEAR(h.monitor().background().heights()[static_cast<size_t>(h.grid().index(*cell))],
              c.z() + held.object->half_extents.z(), 0.015);
}

// The dual of the release: where the robot picks a part up, the surface it leaves is taken by
// the model while that spot is still part of Z_r (the part's footprint stays in Z_r for
// release_settle), so carrying the part away at ~0.9 m/s does not halt.
TEST(Pitfalls, ThePlaceAPartWasPickedFromBecomesBackground) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.background.frames = 10;
  MonitorHarness h(setup, Scene{}, /*learn=*/true);
  geometry::ObjectConfig part = h.setup().objects[0];
  const geometry::RobotBody at_pick = h.robot().bodyAt(kHome, &part);
  Scene lying;
  lying.oriented_boxes.push_back(*at_pick.object);
  for (int i = 0; i < 10; ++i) h.step(lying, kHome);  // learnt with the part lying there
  ASSERT_FALSE(h.monitor().learning());
  ASSERT_TRUE(h.step(lying, kHome).clusters.empty());
  h.monitor().command({CommandKind::kResume, "test"}, h.time());
  ASSERT_EQ(h.monitor().state(), SafetyState::kRun);
  int taken = 0;
  for (int i = 0; i < 45; ++i) {
    const geometry::JointVector q = i < 3 ? kHome : test::reachPose(kHome[0] - 0.05 * (i - 2));
    const FrameResult r = h.step({}, q, "motor_frame");
    ASSERT_EQ(r.state, SafetyState::kRun) << "after pick-up, frame " << i;
    taken += r.model_cells_updated;
  }
  EXPECT_GT(taken, 100);
}

// Timing skew: a joint reading older than the frame draws the hull where the robot was; the
// padding (0.02 m + 1 m/s × 0.02 s) absorbs a stale pose within the limit, beyond it the
// monitor halts.
TEST(Pitfalls, StalePoseWithinThePaddingDoesNotHaltBeyondTheLimitHalts) {
  MonitorHarness h;
  h.startRunning(kHome);
  for (int i = 0; i < 30; ++i) {
    const FrameResult r = h.step({}, sweep(i, 1.2), "", 0.015);
    ASSERT_EQ(r.state, SafetyState::kRun) << "frame " << i;
    EXPECT_NEAR(r.joint_skew, 0.015, 1e-9);
  }
  const FrameResult r = h.step({}, sweep(30, 1.2), "", 0.03);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kStaleJointState));
}

// Flying pixels: isolated spikes anywhere (Z_d included) are in the raster, but never a change
// that halts (the thin-change filter and the minimum cluster size drop them).
TEST(Pitfalls, IsolatedSpikesNeverHalt) {
  MonitorHarness h;
  h.startRunning(kHome);
  std::mt19937 rng(42);
  for (int i = 0; i < 30; ++i) {
    const FrameResult r = h.step({}, sweep(i, 1.0), "", 0.0, [&](DepthFrame& f) {
      std::uniform_int_distribution<size_t> pixel(0, f.depth_mm.size() - 1);
      std::uniform_int_distribution<int> depth(800, 2400);
      for (int k = 0; k < 300; ++k) f.depth_mm[pixel(rng)] = static_cast<std::uint16_t>(depth(rng));
    });
    ASSERT_EQ(r.state, SafetyState::kRun) << "frame " << i;
    const auto& heights = h.monitor().currentHeights();
    const auto spikes = std::count_if(heights.begin(), heights.end(),
                                      [](float z) { return z > 0.1f; });  // the table is at 0
    EXPECT_GT(spikes, 50) << "frame " << i;                               // the spikes are there
    EXPECT_TRUE(r.clusters.empty());
  }
}

// The robot's shadow: with narrow zones (ω = 5 cm, Δω = 5 cm) the arm's shadow reaches from
// Z_d into Z_h. A forearm on the table in Z_h touching the shadow may hide a hand in the unseen
// part of Z_d: it halts. The same forearm away from the shadow does not.
TEST(Pitfalls, ChangeRunningIntoTheRobotsShadowInTheDangerZoneHalts) {
  MonitorSetup setup = test::engineSetup();
  setup.zones.robot_margin = 0.05;
  setup.zones.danger_margin = 0.05;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  const auto& zones = h.monitor().zones();
  const auto& hidden = h.monitor().robotHidden();
  const auto& height = h.monitor().currentHeights();
  const int w = h.grid().width();
  // A shadow cell in Z_h next to a seen Z_h cell; the arm lies on the seen side.
  int from = -1, to = -1;
  for (int c = w; c < h.grid().size() - w && from < 0; ++c) {
    if (!hidden[static_cast<size_t>(c)] || !zones.human.at(c)) continue;
    for (const int d : {-w, w, -1, 1}) {
      const int n = c + d;
      if (zones.human.at(n) && !std::isnan(height[static_cast<size_t>(n)])) from = c, to = n;
    }
  }
  ASSERT_GE(from, 0) << "no shadow reaches Z_h in this set-up";
  const Eigen::Vector2d a = h.grid().center(h.grid().cellAt(from));
  const Eigen::Vector2d b = h.grid().center(h.grid().cellAt(to));
  const Eigen::Vector2d arm = b + (b - a).normalized() * 0.04;
  Scene touching;
  touching.boxes.push_back(test::handBox(arm.x(), arm.y(), 0.07, 0.05));
  FrameResult r = h.step(touching, kHome);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_TRUE(test::hasReason(r, Reason::kUnseenIntrusion));
  EXPECT_FALSE(test::hasReason(r, Reason::kIntrusion));  // no seen cell of it is in Z_d

  MonitorHarness away(setup);
  away.startRunning(kHome);
  Scene far;
  far.boxes.push_back(test::handBox(-0.6, 0.8, 0.07, 0.05));
  r = away.step(far, kHome);
  EXPECT_EQ(r.state, SafetyState::kRun);
  EXPECT_EQ(r.clusters.size(), 1u);
}

// OctoMap's slow forgetting: the per-frame path compares with I_S, and the model changes only
// when it accepts a change, so a hand that has left is gone in the very next frame.
TEST(Pitfalls, AHandThatLeftIsGoneInTheNextFrame) {
  MonitorHarness h;
  h.startRunning(kHome);
  const long writes = h.monitor().background().columnWrites();
  Scene hand;
  hand.spheres.push_back({{-0.5, 0.8, 0.25}, 0.07});
  for (int i = 0; i < 10; ++i) {
    const FrameResult r = h.step(hand, kHome);
    EXPECT_EQ(r.clusters.size(), 1u);
    EXPECT_EQ(r.state, SafetyState::kRun);
  }
  int m_h = 0;
  for (const auto v : h.monitor().humanChanges()) m_h += v;
  EXPECT_GT(m_h, 100);
  const FrameResult gone = h.step({}, kHome);
  EXPECT_TRUE(gone.clusters.empty());
  m_h = 0;
  for (const auto v : h.monitor().humanChanges()) m_h += v;
  EXPECT_EQ(m_h, 0);
  EXPECT_EQ(h.monitor().background().columnWrites(), writes);
}

// Restart: a HALT never ends by itself; only ENABLE+GO with a clear danger zone resumes.
TEST(Pitfalls, HaltClearsOnlyWithEnableAndGoAndAClearDangerZone) {
  MonitorHarness h;
  h.startRunning(kHome);
  const Eigen::Vector2d spot = h.dangerSpot();
  Scene intruder;
  intruder.boxes.push_back(test::handBox(spot.x(), spot.y(), 0.08, 0.3, 0.2));
  const std::uint64_t index = h.nextIndex();
  FrameResult r = h.step(intruder, kHome);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  ASSERT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kIntrusion));
  EXPECT_EQ(r.events.back().frame, index);  // the frame in which it entered
  for (int i = 0; i < 15; ++i) EXPECT_EQ(h.step({}, kHome).state, SafetyState::kHalt);
  r = h.pressEnableWith("GO", intruder, kHome);  // still in Z_d: refused
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_TRUE(std::any_of(r.events.begin(), r.events.end(),
                          [](const Event& e) { return e.reason == Reason::kDangerZoneNotClear; }));
  Scene go_only;
  go_only.boxes.push_back(h.onButton("GO"));
  for (int i = 0; i < 20; ++i) EXPECT_EQ(h.step(go_only, kHome).state, SafetyState::kHalt);
  // ENABLE now, with GO held since long before: not touched within 0.5 s of each other.
  r = h.pressEnableWith("GO", {}, kHome);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  h.step({}, kHome);  // both released
  r = h.pressEnableWith("GO", {}, kHome);
  EXPECT_EQ(r.state, SafetyState::kRun);
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kRun, Reason::kResume));
}

}  // namespace
}  // namespace cellguard::perception
