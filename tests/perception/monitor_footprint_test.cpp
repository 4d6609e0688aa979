// Monitor-level behaviour of footprints (docs/monitor.md, "The carried object and footprints"):
// the pick-up / set-down places and the cells the resting arm hid while learning belong to Z_r
// while the robot works there, and a cluster reaching into one from outside halts. Exact
// synthetic renders of the engine-assembly cell, 1 mm noise; each test states what it
// guarantees.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "geometry/zones.hpp"
#include "tests/perception/monitor_fixture.hpp"

namespace cellguard::perception {
namespace {

using test::MonitorHarness;
using test::Scene;

const geometry::JointVector kHome = test::reachPose(1.6);  // the arm reaches toward -y

/// The motor frame at the tool when the robot is at q (to leave it there after a release).
geometry::OrientedBox heldFrame(const MonitorHarness& h, const geometry::JointVector& q) {
  geometry::ObjectConfig part = h.setup().objects[0];
  EXPECT_EQ(part.name, "motor_frame");
  return *h.robot().bodyAt(q, &part).object;
}

geometry::Mask footprintOf(const MonitorHarness& h, const geometry::OrientedBox& box) {
  geometry::RobotBody b;
  b.object = box;
  return geometry::objectMask(h.grid(), b, h.setup().zones.robot_margin,
                              h.setup().zones.disk_segments);
}

// Where an object was set down belongs to Z_r cell by cell: each footprint cell until
// release_settle (0.3 s here) after the robot's own Z_r last covered it. The object, a cluster
// inside Z_r ∪ footprint, is taken into the model without halting; the footprint's ring cells the
// robot never covered go after 0.3 s although the robot stays; those under the arm stay while it
// is there and go 0.3 s after the swing leaves them. (The frame's own cells wait until the camera
// has seen what is there: AnObjectSetDownStaysTheRobotsWhileTheArmsShadowHidesIt.)
TEST(Footprint, EachFootprintCellLastsUntilSettleAfterTheRobotLeftIt) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.confirm.release_settle = 0.3;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  for (int i = 0; i < 3; ++i) ASSERT_EQ(h.step({}, kHome, "motor_frame").state, SafetyState::kRun);
  const geometry::OrientedBox box = heldFrame(h, kHome);
  const geometry::Mask footprint = footprintOf(h, box);
  auto ownZone = [&](const geometry::JointVector& q) {
    return geometry::computeZones(h.grid(), h.robot().bodyAt(q), setup.zones).robot;
  };
  const geometry::Mask own = ownZone(kHome);
  // The frame's own cells wait until the camera has seen what is there (the test below): the
  // timing here is that of the footprint's ring around it.
  geometry::RobotBody only;
  only.object = box;
  const geometry::Mask place =
      geometry::objectMask(h.grid(), only, h.grid().cellSize(), setup.zones.disk_segments);
  const geometry::Mask extra = footprint - own - place;  // not in the robot's own Z_r
  const geometry::Mask under = (footprint & own) - place;
  ASSERT_GT(extra.count(), 100);
  ASSERT_GT(under.count(), 100);
  auto inRobotZone = [&](const geometry::Mask& m) { return (h.monitor().zones().robot & m) == m; };
  Scene left;
  left.oriented_boxes.push_back(box);
  int taken = 0;
  const double released = h.time() + h.period();
  for (int i = 0; i < 30; ++i) {  // released, the robot holds still for 1 s
    const FrameResult r = h.step(left, kHome);
    ASSERT_EQ(r.state, SafetyState::kRun) << "frame " << i;
    taken += r.model_cells_updated;
    const double since = h.time() - released;
    if (since < 0.3 - 0.5 * h.period()) {
      EXPECT_TRUE(inRobotZone(extra)) << "frame " << i;
    }
    if (since > 0.3 + 0.5 * h.period()) {
      EXPECT_FALSE(h.monitor().zones().robot.intersects(extra)) << "frame " << i;
    }
    EXPECT_TRUE(inRobotZone(under)) << "frame " << i;
  }
  EXPECT_GT(taken, 500);  // the 40 x 30 cm frame's top
  // Swing away fast; per cell under the arm, the last frame the robot's own Z_r covered it.
  geometry::JointVector q = kHome;
  std::vector<double> last(static_cast<size_t>(h.grid().size()), h.time());
  int live_after = 0, gone_after = 0, wrong = 0;
  for (int i = 0; i < 40; ++i) {
    q[0] -= 0.06;
    const FrameResult r = h.step(left, q);
    ASSERT_EQ(r.state, SafetyState::kRun) << "swing frame " << i;
    const geometry::Mask now = ownZone(q);
    for (int c = 0; c < h.grid().size(); ++c) {
      if (!under.at(c)) continue;
      if (now.at(c)) last[static_cast<size_t>(c)] = h.time();
      const double since = h.time() - last[static_cast<size_t>(c)];
      const bool live = h.monitor().zones().robot.at(c);
      if (since > 0.0 && since < 0.3 - 0.5 * h.period()) {
        wrong += live ? 0 : 1;
        live_after += 1;
      } else if (since > 0.3 + 0.5 * h.period()) {
        wrong += live ? 1 : 0;
        gone_after += 1;
      }
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(live_after, 100);
  EXPECT_GT(gone_after, 100);
}

// A narrow danger zone (Δω = 5 cm) so that the motor frame's footprint (box + ω) reaches past
// Z_d and borders Z_h. While the footprint is live, a hand from Z_h reaching into it counts as in
// Z_d and halts (kIntrusion) although none of its cells is in Z_d; the same hand a few cm back,
// wholly in Z_h, does not halt.
TEST(Footprint, AHandReachingIntoALiveFootprintFromOutsideTheRobotZoneHalts) {
  MonitorSetup setup = test::engineSetup();
  setup.zones.robot_margin = 0.10;
  setup.zones.danger_margin = 0.05;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  for (int i = 0; i < 3; ++i) ASSERT_EQ(h.step({}, kHome, "motor_frame").state, SafetyState::kRun);
  const geometry::OrientedBox box = heldFrame(h, kHome);
  Scene left;
  left.oriented_boxes.push_back(box);
  for (int i = 0; i < 10; ++i) {
    const FrameResult r = h.step(left, kHome);
    ASSERT_EQ(r.state, SafetyState::kRun);
  }
  ASSERT_TRUE(h.step(left, kHome).clusters.empty());  // the frame is in the model now
  const auto& g = h.grid();
  const geometry::Zones& zones = h.monitor().zones();
  const geometry::Mask footprint = footprintOf(h, box);
  const geometry::Mask own = geometry::computeZones(g, h.robot().bodyAt(kHome), setup.zones).robot;
  geometry::RobotBody object_only;
  object_only.object = box;
  const geometry::Mask object = geometry::objectMask(g, object_only, 0.02, 32);
  const geometry::Mask keep_off = zones.danger.dilated(3.0) | own.dilated(3.0) | object;
  // A 7 cm hand whose cells reach 2-3 cells into the footprint from Z_h, away from Z_d, Z_r
  // proper and the frame itself; and the same hand 6 cm further out.
  auto handCells = [&](const Eigen::Vector2d& c) {
    return test::cellsIn(g, c.x() - 0.035, c.x() + 0.035, c.y() - 0.035, c.y() + 0.035);
  };
  std::optional<Eigen::Vector2d> into, back;
  for (int c = 0; c < g.size() && !into; ++c) {
    if (!footprint.at(c) || keep_off.at(c)) continue;
    const Eigen::Vector2d p = g.center(g.cellAt(c));
    for (const Eigen::Vector2d& d : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0),
                                     Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)}) {
      const geometry::Mask in_cells = handCells(p + d * 0.03);
      const geometry::Mask out_cells = handCells(p + d * 0.09);
      const int inside = (in_cells & footprint).count();
      if (inside >= 7 && inside <= 21 && !in_cells.intersects(keep_off) &&
          !out_cells.intersects(footprint.dilated(2.0) | keep_off) &&
          (out_cells - zones.human).count() == 0) {
        into = p + d * 0.03;
        back = p + d * 0.09;
        break;
      }
    }
  }
  ASSERT_TRUE(into.has_value()) << "no place where the footprint borders Z_h";
  Scene outside = left, reaching = left;
  outside.boxes.push_back(test::handBox(back->x(), back->y(), 0.07, 0.05));
  reaching.boxes.push_back(test::handBox(into->x(), into->y(), 0.07, 0.05));
  FrameResult r = h.step(outside, kHome);
  ASSERT_EQ(r.clusters.size(), 1u);
  EXPECT_FALSE(r.clusters[0].in_danger);
  EXPECT_FALSE(r.clusters[0].unseen_danger);
  EXPECT_EQ(r.state, SafetyState::kRun);
  r = h.step(reaching, kHome);
  ASSERT_EQ(r.clusters.size(), 1u);
  EXPECT_EQ(r.clusters[0].danger_cells, 0);  // no cell of it is in Z_d proper
  EXPECT_FALSE(r.clusters[0].robot_zone_only);
  EXPECT_TRUE(r.clusters[0].in_danger);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kIntrusion));
  EXPECT_EQ(r.model_cells_updated, 0);
}

// The cells the resting arm hid while learning form a footprint: a box that was partly under the
// forearm while the background was learnt is revealed when the robot first moves away; that
// change lies in the footprint, so it is taken into the model and nothing halts.
TEST(Footprint, ABoxRevealedWhenTheRestingArmFirstMovesIsTakenWithoutAHalt) {
  MonitorHarness probe(test::fastLearningSetup());
  const geometry::RobotBody body = probe.robot().bodyAt(kHome);
  const geometry::Capsule& fore = body.links[4];
  const Eigen::Vector3d mid = 0.5 * (fore.a + fore.b);
  Scene base;
  base.boxes.push_back(test::handBox(mid.x(), mid.y(), 0.12, 0.06));
  MonitorHarness h(test::fastLearningSetup(), base, /*learn=*/true);
  for (int i = 0; i < 10; ++i) h.step({}, kHome);
  ASSERT_FALSE(h.monitor().learning());
  const auto& g = h.grid();
  const geometry::Mask top =
      test::cellsIn(g, mid.x() - 0.05, mid.x() + 0.05, mid.y() - 0.05, mid.y() + 0.05);
  std::vector<int> revealed;  // box cells the arm hid while learning
  for (int c = 0; c < g.size(); ++c) {
    if (top.at(c) && !h.monitor().background().observed()[static_cast<size_t>(c)])
      revealed.push_back(c);
  }
  ASSERT_GE(revealed.size(), 20u) << "the forearm hides too little of the box";
  h.startRunning(kHome);
  int taken = 0, via_footprint = 0;
  for (int i = 0; i < 40; ++i) {
    const geometry::JointVector q = test::reachPose(kHome[0] + 0.04 * std::min(i, 25));
    const FrameResult r = h.step({}, q);
    ASSERT_EQ(r.state, SafetyState::kRun) << "frame " << i;
    taken += r.model_cells_updated;
    if (r.model_cells_updated == 0) continue;
    // Revealed cells that are in Z_r only because of the footprint when the model takes them.
    const geometry::Mask own =
        geometry::computeZones(g, h.robot().bodyAt(q), h.setup().zones).robot;
    for (const int c : revealed) via_footprint += h.monitor().zones().robot.at(c) && !own.at(c);
  }
  EXPECT_GE(taken, static_cast<int>(revealed.size()) / 2);
  EXPECT_GT(via_footprint, 0);
  int box_height = 0, observed = 0;
  for (const int c : revealed) {
    const size_t i = static_cast<size_t>(c);
    box_height += std::abs(h.monitor().background().heights()[i] - 0.06f) < 0.011f ? 1 : 0;
    observed += h.monitor().background().observed()[i];
  }
  EXPECT_GE(box_height, static_cast<int>(revealed.size()) * 9 / 10);
  EXPECT_GE(observed, static_cast<int>(revealed.size()) * 9 / 10);
}

// A cell the resting arm hid while learning stays in the footprint, once the arm has left it,
// until the camera has seen it: a box under the forearm while learning, then in the arm's shadow
// (here: its pixels read no depth) for far longer than release_settle while the arm works
// nearby, is taken into the model without a halt when the camera first sees it. Were the
// footprint to expire on time alone, the box would appear as a change in Z_d and halt.
TEST(Footprint, TheRestFootprintWaitsUntilTheCameraHasSeenWhatTheArmHid) {
  MonitorSetup setup = test::fastLearningSetup();
  setup.monitor.confirm.release_settle = 0.3;
  MonitorHarness probe(setup);
  const geometry::RobotBody body = probe.robot().bodyAt(kHome);
  const geometry::Capsule& fore = body.links[4];
  const Eigen::Vector3d mid = 0.5 * (fore.a + fore.b);
  Scene base;
  base.boxes.push_back(test::handBox(mid.x(), mid.y(), 0.12, 0.06));
  MonitorHarness h(setup, base, /*learn=*/true);
  for (int i = 0; i < 10; ++i) h.step({}, kHome);
  ASSERT_FALSE(h.monitor().learning());
  const auto& g = h.grid();
  const geometry::Mask top =
      test::cellsIn(g, mid.x() - 0.05, mid.x() + 0.05, mid.y() - 0.05, mid.y() + 0.05);
  std::vector<int> revealed;
  for (int c = 0; c < g.size(); ++c) {
    if (top.at(c) && !h.monitor().background().observed()[static_cast<size_t>(c)])
      revealed.push_back(c);
  }
  ASSERT_GE(revealed.size(), 20u) << "the forearm hides too little of the box";
  const auto shadow = test::noDepth(test::pixelsOverTable(h, [&](double x, double y) {
    return std::abs(x - mid.x()) < 0.12 && std::abs(y - mid.y()) < 0.12;
  }));
  h.startRunning(kHome);
  // The arm swings to one side and works there (it keeps moving), 1.5 s in the shadow.
  auto working = [&](int i) { return test::reachPose(kHome[0] - 1.2 - 0.01 * (i % 2)); };
  for (int i = 0; i < 45; ++i) {
    const FrameResult r = h.step({}, working(i), "", 0.0, shadow);
    ASSERT_EQ(r.state, SafetyState::kRun) << "in the shadow, frame " << i;
  }
  for (int i = 45; i < 75; ++i) {
    const FrameResult r = h.step({}, working(i));
    ASSERT_EQ(r.state, SafetyState::kRun) << "seen, frame " << i;
  }
  // Every revealed cell is now in the model at the box's top, or still the robot's: never a
  // change in Z_d.
  int accounted = 0;
  for (const int c : revealed) {
    const size_t i = static_cast<size_t>(c);
    const bool modelled = h.monitor().background().observed()[i] &&
                          std::abs(h.monitor().background().heights()[i] - 0.06f) < 0.011f;
    accounted += modelled || h.monitor().zones().robot.at(c);
  }
  EXPECT_EQ(accounted, static_cast<int>(revealed.size()));
}

// The arm's shadow (its links between the camera and the place) can hide part of an object it
// set down for longer than release_settle after its own Z_r has left it: an arm held to a speed
// limit clears its shadow slowly. Those cells, and the cells the shadow's edge only partly
// hides, stay in the footprint until the shadow has left them: the motor frame, left at kHome
// while the arm then turns away at 0.08 m/s for 10 s (release_settle is 0.3 s), is taken into the
// model without a halt. Were the footprint to end where Z_r has gone, the pieces of the frame that
// come out from under the shadow a sliver at a time (too thin to be clusters) would stay changes
// that the model never takes (49 cells here), and halt the robot when Z_d next covers them.
TEST(Footprint, AnObjectSetDownStaysTheRobotsWhileTheArmsShadowHidesIt) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.confirm.release_settle = 0.3;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  for (int i = 0; i < 3; ++i) ASSERT_EQ(h.step({}, kHome, "motor_frame").state, SafetyState::kRun);
  const geometry::OrientedBox box = heldFrame(h, kHome);
  Scene left;
  left.oriented_boxes.push_back(box);
  geometry::JointVector q = kHome;
  int unseen_later = 0;  // frame cells unseen 0.3 s after release: what the shadow holds back
  for (int i = 0; i < 300; ++i) {
    if (i >= 10) q[0] -= 0.004;  // 0.12 rad/s: the tool, 0.7 m out, at about 0.08 m/s
    const FrameResult r = h.step(left, q);
    ASSERT_EQ(r.state, SafetyState::kRun)
        << "frame " << i << ": " << (r.halt_reasons.empty() ? "" : toString(r.halt_reasons[0]));
    if (i == 30) {
      for (int c = 0; c < h.grid().size(); ++c)
        unseen_later += footprintOf(h, box).at(c) &&
                        std::isnan(h.monitor().currentHeights()[static_cast<size_t>(c)]);
    }
  }
  EXPECT_GT(unseen_later, 50) << "the arm's shadow hides too little of the frame";
  const Eigen::Vector3d c = box.pose.translation();
  const float top = static_cast<float>(c.z() + box.half_extents.z());
  const geometry::Mask inner =
      test::cellsIn(h.grid(), c.x() - 0.18, c.x() + 0.18, c.y() - 0.13, c.y() + 0.13);
  int cells = 0, modelled = 0, accounted = 0;
  for (int k = 0; k < h.grid().size(); ++k) {
    if (!inner.at(k)) continue;
    ++cells;
    const bool taken =
        std::abs(h.monitor().background().heights()[static_cast<size_t>(k)] - top) < 0.011f;
    modelled += taken;
    accounted += taken || h.monitor().zones().robot.at(k);  // or still the robot's
  }
  EXPECT_GT(cells, 900);
  EXPECT_GT(modelled, cells * 9 / 10);
  EXPECT_EQ(accounted, cells);
}

}  // namespace
}  // namespace cellguard::perception
