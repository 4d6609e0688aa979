// Monitor-level behaviour of the changes against false halts (docs/monitor.md): which unseen
// Z_d cells count as blind, where the unseen-danger flood may travel, the footprints of the
// robot's doing (pick-up / set-down places, the cells the resting arm hid while learning), and
// the stillness clock. Exact synthetic renders of the engine-assembly cell, 1 mm noise; each test
// states what it guarantees.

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

/// Pixels whose ray meets the table plane (z = 0) at an (x, y) for which `inside` holds.
std::vector<int> pixelsOverTable(const MonitorHarness& h,
                                 const std::function<bool(double, double)>& inside) {
  const auto& rays = h.camera().robotRays();
  const Eigen::Vector3d& o = h.camera().origin();
  std::vector<int> out;
  for (size_t i = 0; i < rays.size(); ++i) {
    const Eigen::Vector3d r = rays[i].cast<double>();
    if (r.z() > -1e-9) continue;
    const double t = -o.z() / r.z();
    const Eigen::Vector3d p = o + t * r;
    if (inside(p.x(), p.y())) out.push_back(static_cast<int>(i));
  }
  return out;
}

/// An edit that sets the listed pixels to "no depth".
std::function<void(DepthFrame&)> dead(const std::vector<int>& pixels) {
  return [pixels](DepthFrame& f) {
    for (const int i : pixels) f.depth_mm[static_cast<size_t>(i)] = 0;
  };
}

/// The robot-frame point a pixel's depth [mm] gives (p = origin + z * ray, as the Deprojector).
Eigen::Vector3d pointOf(const MonitorHarness& h, int pixel, std::uint16_t mm) {
  return h.camera().origin() +
         (mm * 0.001) * h.camera().robotRays()[static_cast<size_t>(pixel)].cast<double>();
}

/// Cells whose centre lies in the axis-aligned rectangle.
geometry::Mask cellsIn(const geometry::WorkspaceGrid& g, double x0, double x1, double y0,
                       double y1) {
  geometry::Mask m(g.width(), g.height());
  for (int c = 0; c < g.size(); ++c) {
    const Eigen::Vector2d p = g.center(g.cellAt(c));
    if (p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1) m.setAt(c);
  }
  return m;
}

MonitorSetup fastLearning() {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.background.frames = 10;
  return setup;
}

// The right-hand strip of Z_d at kHome (x in [0.40, 0.60]): a patch of it, 16 x 46 cells
// (~9 % of Z_d, above invalid_share = 5 %).
constexpr double kPatchX0 = 0.42, kPatchX1 = 0.58, kPatchY0 = -0.5, kPatchY1 = -0.05;
bool inPatch(double x, double y) {
  return x >= kPatchX0 && x <= kPatchX1 && y >= kPatchY0 && y <= kPatchY1;
}

// Z_d cells the camera never saw while learning (a patch of pixels that read no depth then and
// still does) are not blind: the monitor runs on, blind_cells stays ~0, no kBlindDangerZone.
TEST(BlindShare, CellsNeverSeenWhileLearningAreNotBlind) {
  MonitorHarness h(fastLearning(), Scene{}, /*learn=*/true);
  const auto patch = pixelsOverTable(h, inPatch);
  for (int i = 0; i < 10; ++i) h.step({}, kHome, "", 0.0, dead(patch));
  ASSERT_FALSE(h.monitor().learning());
  const geometry::Mask area =
      cellsIn(h.grid(), kPatchX0 + 0.01, kPatchX1 - 0.01, kPatchY0 + 0.01, kPatchY1 - 0.01);
  int unobserved = 0;
  for (int c = 0; c < h.grid().size(); ++c)
    unobserved += area.at(c) && !h.monitor().background().observed()[static_cast<size_t>(c)];
  ASSERT_EQ(unobserved, area.count());
  h.step({}, kHome, "", 0.0, dead(patch));  // the first evaluated frame; then resume
  h.monitor().command({CommandKind::kResume, "test"}, h.time());
  for (int i = 0; i < 10; ++i) {
    const FrameResult r = h.step({}, kHome, "", 0.0, dead(patch));
    ASSERT_TRUE(r.evaluated);
    EXPECT_EQ(r.state, SafetyState::kRun) << "frame " << i;
    EXPECT_FALSE(test::hasReason(r, Reason::kBlindDangerZone)) << "frame " << i;
    EXPECT_LT(r.blind_cells, 20) << "frame " << i;  // of the patch's ~700 Z_d cells
  }
}

// A dropout burst inside Z_d (the same patch, seen while learning, reads 0 afterwards) is blind:
// blind_cells counts it, and the monitor halts with kBlindDangerZone on the invalid_frames-th
// frame, not before.
TEST(BlindShare, ADropoutBurstInTheDangerZoneHaltsAfterInvalidFrames) {
  MonitorHarness h(fastLearning(), Scene{}, /*learn=*/true);
  for (int i = 0; i < 10; ++i) h.step({}, kHome);
  ASSERT_FALSE(h.monitor().learning());
  h.startRunning(kHome);
  const auto patch = pixelsOverTable(h, inPatch);
  const int frames = h.setup().monitor.fail_safe.invalid_frames;
  ASSERT_GE(frames, 2);
  for (int i = 1; i <= frames; ++i) {
    const FrameResult r = h.step({}, kHome, "", 0.0, dead(patch));
    EXPECT_GT(r.blind_cells, 600) << "frame " << i;
    EXPECT_GT(r.blind_cells, h.setup().monitor.fail_safe.invalid_share * r.danger_cells);
    if (i < frames) {
      EXPECT_EQ(r.state, SafetyState::kRun) << "frame " << i;
    } else {
      EXPECT_EQ(r.state, SafetyState::kHalt);
      EXPECT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kBlindDangerZone));
    }
  }
}

// Z_d cells hidden behind a tall static box (part of the model) read no point but their pixel
// has a depth: occluded, not blind. blind_cells stays ~0 although 100+ observed Z_d cells are
// unseen, and nothing halts.
TEST(BlindShare, CellsOccludedByAStaticObjectAreNotBlind) {
  Scene tall;
  tall.boxes.push_back({{-0.42, -0.35, 0.0}, {-0.27, -0.2, 0.8}});  // in Z_d, left of the arm
  MonitorHarness h(test::engineSetup(), tall);
  h.startRunning(kHome);
  for (int i = 0; i < 6; ++i) {
    const FrameResult r = h.step({}, kHome);
    const auto& zones = h.monitor().zones();
    const auto& hidden = h.monitor().robotHidden();
    int unseen = 0;
    for (int c = 0; c < h.grid().size(); ++c) {
      unseen += zones.danger.at(c) &&
                std::isnan(h.monitor().currentHeights()[static_cast<size_t>(c)]) &&
                !hidden[static_cast<size_t>(c)];
    }
    ASSERT_GT(unseen, 100) << "the box hides too little of Z_d";
    EXPECT_LT(r.blind_cells, 10) << "frame " << i << ", " << unseen << " unseen";
    EXPECT_EQ(r.state, SafetyState::kRun) << "frame " << i;
    EXPECT_TRUE(r.clusters.empty());
  }
}

// A 4-cell-wide strip x in [0.10, 0.14] from inside Z_d (y 0.30) out into Z_h (y 0.70), and a
// flat hand in Z_h at the strip's far end (not near Z_d).
constexpr double kStripX0 = 0.10, kStripX1 = 0.14, kStripY0 = 0.30, kStripY1 = 0.70;
bool inStrip(double x, double y) {
  return x >= kStripX0 && x <= kStripX1 && y >= kStripY0 && y <= kStripY1;
}
Scene handAtStripEnd() {
  Scene s;
  s.boxes.push_back(test::handBox(0.12, 0.745, 0.08, 0.05));
  return s;
}

// The unseen-danger flood does not travel through cells never observed while learning: with the
// strip dead while learning and after, the hand touching its Z_h end is a plain Z_h change (no
// unseen_danger, no halt).
TEST(UnseenDanger, TheFloodDoesNotTravelThroughNeverObservedCells) {
  MonitorHarness h(fastLearning(), Scene{}, /*learn=*/true);
  const auto strip = pixelsOverTable(h, inStrip);
  for (int i = 0; i < 10; ++i) h.step({}, kHome, "", 0.0, dead(strip));
  ASSERT_FALSE(h.monitor().learning());
  h.step({}, kHome, "", 0.0, dead(strip));
  h.monitor().command({CommandKind::kResume, "test"}, h.time());
  ASSERT_EQ(h.step({}, kHome, "", 0.0, dead(strip)).state, SafetyState::kRun);
  for (int i = 0; i < 5; ++i) {
    const FrameResult r = h.step(handAtStripEnd(), kHome, "", 0.0, dead(strip));
    ASSERT_EQ(r.clusters.size(), 1u);
    EXPECT_FALSE(r.clusters[0].in_danger);
    EXPECT_FALSE(r.clusters[0].unseen_danger) << "frame " << i;
    EXPECT_EQ(r.state, SafetyState::kRun) << "frame " << i;
  }
}

// ... but it does travel through cells observed while learning and unseen now: the same strip
// going dead after learning joins the hand to the unseen part of Z_d, which halts at once
// (kUnseenIntrusion; the strip is too small to be blind).
TEST(UnseenDanger, TheFloodTravelsThroughCellsUnseenNow) {
  MonitorHarness h(fastLearning(), Scene{}, /*learn=*/true);
  for (int i = 0; i < 10; ++i) h.step({}, kHome);
  ASSERT_FALSE(h.monitor().learning());
  h.startRunning(kHome);
  const auto strip = pixelsOverTable(h, inStrip);
  ASSERT_EQ(h.step({}, kHome, "", 0.0, dead(strip)).state, SafetyState::kRun);
  const FrameResult r = h.step(handAtStripEnd(), kHome, "", 0.0, dead(strip));
  ASSERT_EQ(r.clusters.size(), 1u);
  EXPECT_FALSE(r.clusters[0].in_danger);
  EXPECT_TRUE(r.clusters[0].unseen_danger);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kUnseenIntrusion));
  EXPECT_FALSE(test::hasReason(r, Reason::kBlindDangerZone));
}

// Cells hidden now behind an object (a tall box in Z_d, in the model) are a path for the flood
// too: a hand in Z_h touching the part of the box's shadow that lies in Z_h halts
// (kUnseenIntrusion); the same hand 6 cm away does not.
TEST(UnseenDanger, TheFloodTravelsThroughTheShadowOfAnObject) {
  Scene tall;
  tall.boxes.push_back({{0.45, -0.35, 0.0}, {0.55, -0.25, 0.7}});  // in Z_d right of the arm
  MonitorHarness h(test::engineSetup(), tall);
  h.startRunning(kHome);
  const auto& zones = h.monitor().zones();
  const auto& height = h.monitor().currentHeights();
  const auto& g = h.grid();
  const int w = g.width();
  // The unseen cells joined to unseen Z_d cells, as the monitor floods them.
  std::vector<std::uint8_t> flood(static_cast<size_t>(g.size()), 0);
  std::vector<int> stack;
  for (int c = 0; c < g.size(); ++c) {
    if (zones.danger.at(c) && std::isnan(height[static_cast<size_t>(c)])) {
      flood[static_cast<size_t>(c)] = 1;
      stack.push_back(c);
    }
  }
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = c % w + dx, y = c / w + dy;
        if (x < 0 || y < 0 || x >= w || y >= g.height()) continue;
        const int n = y * w + x;
        if (flood[static_cast<size_t>(n)] || !std::isnan(height[static_cast<size_t>(n)])) continue;
        flood[static_cast<size_t>(n)] = 1;
        stack.push_back(n);
      }
    }
  }
  // The shadow cell in Z_h farthest along +x (away from Z_d), and a seen Z_h cell beyond it.
  int far = -1;
  for (int c = 0; c < g.size(); ++c) {
    if (flood[static_cast<size_t>(c)] && zones.human.at(c) &&
        (far < 0 || g.cellAt(c).ix > g.cellAt(far).ix)) {
      far = c;
    }
  }
  ASSERT_GE(far, 0) << "the box's shadow does not reach Z_h";
  const Eigen::Vector2d a = g.center(g.cellAt(far));
  ASSERT_TRUE(zones.human.at(far + 1) && !std::isnan(height[static_cast<size_t>(far + 1)]));
  // A flat hand from x = a + 1 cell outward, 8 cm wide: its cells touch the shadow.
  Scene touching;
  touching.boxes.push_back(test::handBox(a.x() + 0.005 + 0.04, a.y(), 0.08, 0.05));
  Scene away;
  away.boxes.push_back(test::handBox(a.x() + 0.005 + 0.10, a.y(), 0.08, 0.05));
  FrameResult r = h.step(away, kHome);
  ASSERT_EQ(r.clusters.size(), 1u);
  EXPECT_FALSE(r.clusters[0].unseen_danger);
  EXPECT_EQ(r.state, SafetyState::kRun);
  r = h.step(touching, kHome);
  ASSERT_EQ(r.clusters.size(), 1u);
  EXPECT_FALSE(r.clusters[0].in_danger);
  EXPECT_TRUE(r.clusters[0].unseen_danger);
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kUnseenIntrusion));
}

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

// Where an object was set down belongs to Z_r while the robot's own Z_r overlaps it (here 1 s,
// far longer than release_settle = 0.3 s) and release_settle after the last overlap, then no
// longer; the object, a cluster inside Z_r ∪ footprint, is taken into the model without halting.
TEST(Footprint, ASetDownPlaceStaysInTheRobotZoneWhileTheRobotIsThereAndSettleAfter) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.confirm.release_settle = 0.3;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  for (int i = 0; i < 3; ++i) ASSERT_EQ(h.step({}, kHome, "motor_frame").state, SafetyState::kRun);
  const geometry::OrientedBox box = heldFrame(h, kHome);
  const geometry::Mask footprint = footprintOf(h, box);
  const geometry::Mask own =
      geometry::computeZones(h.grid(), h.robot().bodyAt(kHome), setup.zones).robot;
  const geometry::Mask extra = footprint - own;  // footprint cells not in the robot's own Z_r
  ASSERT_GT(extra.count(), 100);
  auto inRobotZone = [&](const geometry::Mask& m) { return (h.monitor().zones().robot & m) == m; };
  Scene left;
  left.oriented_boxes.push_back(box);
  int taken = 0;
  for (int i = 0; i < 30; ++i) {  // released, the robot holds still for 1 s
    const FrameResult r = h.step(left, kHome);
    ASSERT_EQ(r.state, SafetyState::kRun) << "frame " << i;
    EXPECT_TRUE(inRobotZone(extra)) << "frame " << i;
    taken += r.model_cells_updated;
  }
  EXPECT_GT(taken, 500);  // the 40 x 30 cm frame's top
  // Swing away fast; find the last frame in which the robot's own Z_r overlaps the footprint.
  geometry::JointVector q = kHome;
  double last_overlap = h.time();
  int live_after = 0, gone_after = 0;
  for (int i = 0; i < 40; ++i) {
    q[0] -= 0.06;
    const FrameResult r = h.step(left, q);
    ASSERT_EQ(r.state, SafetyState::kRun) << "swing frame " << i;
    const bool overlap = geometry::computeZones(h.grid(), h.robot().bodyAt(q), setup.zones)
                             .robot.intersects(footprint);
    if (overlap) last_overlap = h.time();
    const double since = h.time() - last_overlap;
    if (overlap || since < 0.3 - 0.5 * h.period()) {
      EXPECT_TRUE(inRobotZone(extra)) << "swing frame " << i << ", " << since << " s after";
      live_after += overlap ? 0 : 1;
    } else if (since > 0.3 + 0.5 * h.period()) {
      EXPECT_FALSE(h.monitor().zones().robot.intersects(extra)) << "swing frame " << i;
      ++gone_after;
    }
  }
  EXPECT_GE(live_after, 7);  // ~0.3 s of frames after the last overlap
  EXPECT_GT(gone_after, 5);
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
    return cellsIn(g, c.x() - 0.035, c.x() + 0.035, c.y() - 0.035, c.y() + 0.035);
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
  MonitorHarness probe(fastLearning());
  const geometry::RobotBody body = probe.robot().bodyAt(kHome);
  const geometry::Capsule& fore = body.links[4];
  const Eigen::Vector3d mid = 0.5 * (fore.a + fore.b);
  Scene base;
  base.boxes.push_back(test::handBox(mid.x(), mid.y(), 0.12, 0.06));
  MonitorHarness h(fastLearning(), base, /*learn=*/true);
  for (int i = 0; i < 10; ++i) h.step({}, kHome);
  ASSERT_FALSE(h.monitor().learning());
  const auto& g = h.grid();
  const geometry::Mask top =
      cellsIn(g, mid.x() - 0.05, mid.x() + 0.05, mid.y() - 0.05, mid.y() + 0.05);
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

// ---- The stillness clock ----

/// Edits frame k (0 = the box appears) of a stillness run; `box` is the box's centre cell.
using Perturb = std::function<void(MonitorHarness&, int k, const geometry::Cell& box, DepthFrame&)>;

/// What a stillness run saw in the edited frame: clusters, changed cells after the thin filter,
/// and how many cells of the box's previous cluster were seen at the box's height (> 8 cm).
struct EditedFrame {
  size_t clusters = 0;
  int changed = 0;
  int raised = 0;
  int cells = 0;  ///< cells of the box's cluster before
};

constexpr int kPerturbed = 7;  // the frame that is edited

/// A still box (10 x 10 cm, 10 cm tall) across the top edge of Z_d, with still_time = 0.5 s.
/// Returns the first frame (0 = the box appears) with a confirm request, or -1.
int firstConfirmFrame(const Perturb& perturb, EditedFrame* edited = nullptr) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.confirm.still_time = 0.5;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  const Eigen::Vector2d spot = h.dangerSpot();
  const Eigen::Vector2d centre(spot.x(), spot.y() - 0.02);
  const geometry::Cell cell = *h.grid().cellOf(centre.x(), centre.y());
  Scene box;
  box.boxes.push_back(test::handBox(centre.x(), centre.y(), 0.1, 0.1));
  for (int k = 0; k < 40; ++k) {
    std::vector<int> before;
    const auto& label = h.monitor().clusters().label;
    for (size_t c = 0; c < label.size(); ++c)
      if (label[c] >= 0) before.push_back(static_cast<int>(c));
    const FrameResult r =
        h.step(box, kHome, "", 0.0, [&](DepthFrame& f) { perturb(h, k, cell, f); });
    if (k == 0) {
      EXPECT_EQ(r.clusters.size(), 1u);
      EXPECT_TRUE(test::hasTransition(r, SafetyState::kHalt, Reason::kIntrusion));
    }
    if (k == kPerturbed && edited) {
      edited->clusters = r.clusters.size();
      edited->changed = r.changed_cells;
      edited->cells = static_cast<int>(before.size());
      for (const int c : before)
        edited->raised += h.monitor().currentHeights()[static_cast<size_t>(c)] > 0.08f ? 1 : 0;
    }
    if (!r.confirm_requests.empty()) return k;
  }
  return -1;
}

/// Of the pixels whose point lies in a cell of the box's cluster in the previous frame, only
/// those in the cells [x0, x1) × [y0, y1) relative to the box's centre cell keep their depth; the
/// rest read 0, so that the other cells of the box are unseen (not showing the table either).
void keepOnly(MonitorHarness& h, const geometry::Cell& box, DepthFrame& f, int x0, int x1, int y0,
              int y1) {
  const auto& label = h.monitor().clusters().label;
  for (int i = 0; i < f.width * f.height; ++i) {
    const std::uint16_t mm = f.depth_mm[static_cast<size_t>(i)];
    if (mm == 0) continue;
    const Eigen::Vector3d p = pointOf(h, i, mm);
    const auto cell = h.grid().cellOf(p.x(), p.y());
    if (!cell || label[static_cast<size_t>(h.grid().index(*cell))] < 0) continue;
    const int dx = cell->ix - box.ix, dy = cell->iy - box.iy;
    if (dx >= x0 && dx < x1 && dy >= y0 && dy < y1) continue;
    f.depth_mm[static_cast<size_t>(i)] = 0;
  }
}

const Perturb kNone = [](MonitorHarness&, int, const geometry::Cell&, DepthFrame&) {};

/// The undisturbed run's first request frame (computed once).
int baseFrame() {
  static const int k = firstConfirmFrame(kNone);
  return k;
}

// Baseline: with still_time = 0.5 s (15 frames at 30 Hz) the request comes at frame 15 or 16.
TEST(Stillness, AStillBoxInTheDangerZoneIsOfferedAfterTheStillTime) {
  const int k = baseFrame();
  EXPECT_GE(k, 15);
  EXPECT_LE(k, 16);
}

/// An edit of frame kPerturbed that keeps the box cells [x0, x1) × [y0, y1) only.
Perturb keeping(int x0, int x1, int y0, int y1) {
  return [=](MonitorHarness& h, int k, const geometry::Cell& box, DepthFrame& f) {
    if (k == kPerturbed) keepOnly(h, box, f, x0, x1, y0, y1);
  };
}

// One frame in which every cell of the box is unseen (its pixels read 0) does not restart the
// clock: the request comes in the same frame as without that frame.
TEST(Stillness, AFrameInWhichTheObjectIsUnseenDoesNotRestartTheClock) {
  const int base = baseFrame();
  EditedFrame e;
  const int k = firstConfirmFrame(keeping(0, 0, 0, 0), &e);
  EXPECT_EQ(e.clusters, 0u);
  EXPECT_GT(e.cells, 90);
  EXPECT_EQ(e.raised, 0);
  EXPECT_EQ(k, base);
}

// One frame in which only a 3 x 3 cell part of the box is seen: a cluster of 9 cells, below
// min_cluster_size, so the box's cells drop out of every cluster. The clock does not restart.
TEST(Stillness, AFrameInWhichTheCellsDropOutOfTheirClusterDoesNotRestartTheClock) {
  const int base = baseFrame();
  EditedFrame e;
  const int k = firstConfirmFrame(keeping(-1, 2, -1, 2), &e);
  EXPECT_EQ(e.clusters, 0u);
  EXPECT_EQ(e.raised, 9);
  EXPECT_EQ(k, base);
}

// One frame in which only a 2-cell-wide strip of the box (8 x 2 cells) is seen: those cells still
// read the box's height (|I_S − I| >= τ) but the thin-change filter drops them, so they are in no
// cluster. They never showed the background, so by the documented rule (the clock stops "only
// when it shows the background again") their clock must not restart either.
// FAILS at the time of writing (reported): Monitor::process overwrites `changed` with
// keepWideChanges' result, and scanCells restarts the clock of every known cell that is not in
// `changed`, so the request comes 8 frames late (frame 24 instead of 16).
TEST(Stillness, AFrameInWhichTheThinFilterDropsTheCellsDoesNotRestartTheClock) {
  const int base = baseFrame();
  EditedFrame e;
  const int k = firstConfirmFrame(keeping(-4, 4, -1, 1), &e);
  EXPECT_EQ(e.clusters, 0u);
  EXPECT_EQ(e.raised, 16);
  EXPECT_EQ(e.changed, 0);  // all 16 removed by the thin filter
  EXPECT_EQ(k, base);
}

}  // namespace
}  // namespace cellguard::perception
