// Monitor-level behaviour of unseen danger-zone cells (docs/monitor.md, "Unseen is not empty"):
// which unseen Z_d cells count as blind, and where the unseen-danger flood may travel. Exact
// synthetic renders of the engine-assembly cell, 1 mm noise; each test states what it
// guarantees.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "geometry/zones.hpp"
#include "perception/unseen_flood.hpp"
#include "tests/perception/monitor_fixture.hpp"

namespace cellguard::perception {
namespace {

using test::MonitorHarness;
using test::Scene;

const geometry::JointVector kHome = test::reachPose(1.6);  // the arm reaches toward -y

// The right-hand strip of Z_d at kHome (x in [0.40, 0.60]): a patch of it, 16 x 46 cells
// (~9 % of Z_d, above invalid_share = 5 %).
constexpr double kPatchX0 = 0.42, kPatchX1 = 0.58, kPatchY0 = -0.5, kPatchY1 = -0.05;
bool inPatch(double x, double y) {
  return x >= kPatchX0 && x <= kPatchX1 && y >= kPatchY0 && y <= kPatchY1;
}

// Z_d cells the camera never saw while learning (a patch of pixels that read no depth then and
// still does) are not blind: the monitor runs on, blind_cells stays ~0, no kBlindDangerZone.
TEST(BlindShare, CellsNeverSeenWhileLearningAreNotBlind) {
  MonitorHarness h(test::fastLearningSetup(), Scene{}, /*learn=*/true);
  const auto patch = test::pixelsOverTable(h, inPatch);
  for (int i = 0; i < 10; ++i) h.step({}, kHome, "", 0.0, test::noDepth(patch));
  ASSERT_FALSE(h.monitor().learning());
  const geometry::Mask area =
      test::cellsIn(h.grid(), kPatchX0 + 0.01, kPatchX1 - 0.01, kPatchY0 + 0.01, kPatchY1 - 0.01);
  int unobserved = 0;
  for (int c = 0; c < h.grid().size(); ++c)
    unobserved += area.at(c) && !h.monitor().background().observed()[static_cast<size_t>(c)];
  ASSERT_EQ(unobserved, area.count());
  h.step({}, kHome, "", 0.0, test::noDepth(patch));  // the first evaluated frame; then resume
  h.monitor().command({CommandKind::kResume, "test"}, h.time());
  for (int i = 0; i < 10; ++i) {
    const FrameResult r = h.step({}, kHome, "", 0.0, test::noDepth(patch));
    ASSERT_TRUE(r.evaluated);
    EXPECT_EQ(r.state, SafetyState::kRun) << "frame " << i;
    EXPECT_FALSE(test::hasReason(r, Reason::kBlindDangerZone)) << "frame " << i;
    EXPECT_LT(r.blind_cells, 20) << "frame " << i;  // of the patch's ~700 Z_d cells
  }
}

// A dropout burst inside Z_d (the same patch, seen while learning, reads 0 afterwards, kept 3
// cells off Z_d's edges so that the local rule does not fire) is blind: blind_cells counts it,
// and the monitor halts with kBlindDangerZone on the invalid_frames-th frame, not before.
TEST(BlindShare, ADropoutBurstInTheDangerZoneHaltsAfterInvalidFrames) {
  MonitorHarness h(test::fastLearningSetup(), Scene{}, /*learn=*/true);
  for (int i = 0; i < 10; ++i) h.step({}, kHome);
  ASSERT_FALSE(h.monitor().learning());
  h.startRunning(kHome);
  const geometry::Mask inside = ~(~h.monitor().zones().danger).dilated(3.0);
  const auto patch = test::pixelsOverTable(h, [&](double x, double y) {
    const auto c = h.grid().cellOf(x, y);
    return inPatch(x, y) && c && inside.at(h.grid().index(*c));
  });
  const int frames = h.setup().monitor.fail_safe.invalid_frames;
  ASSERT_GE(frames, 2);
  for (int i = 1; i <= frames; ++i) {
    const FrameResult r = h.step({}, kHome, "", 0.0, test::noDepth(patch));
    EXPECT_GT(r.blind_cells, 400) << "frame " << i;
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
  MonitorHarness h(test::fastLearningSetup(), Scene{}, /*learn=*/true);
  const auto strip = test::pixelsOverTable(h, inStrip);
  for (int i = 0; i < 10; ++i) h.step({}, kHome, "", 0.0, test::noDepth(strip));
  ASSERT_FALSE(h.monitor().learning());
  h.step({}, kHome, "", 0.0, test::noDepth(strip));
  h.monitor().command({CommandKind::kResume, "test"}, h.time());
  ASSERT_EQ(h.step({}, kHome, "", 0.0, test::noDepth(strip)).state, SafetyState::kRun);
  for (int i = 0; i < 5; ++i) {
    const FrameResult r = h.step(handAtStripEnd(), kHome, "", 0.0, test::noDepth(strip));
    ASSERT_EQ(r.clusters.size(), 1u);
    EXPECT_FALSE(r.clusters[0].in_danger);
    EXPECT_FALSE(r.clusters[0].unseen_danger) << "frame " << i;
    EXPECT_EQ(r.state, SafetyState::kRun) << "frame " << i;
  }
}

// ... but it does travel through cells observed while learning and unseen now: the same strip
// going dead after learning joins the hand to the unseen part of Z_d (kUnseenIntrusion). The
// dead strip alone halts already: it is a blind patch at Z_d's edge (a black sleeve).
TEST(UnseenDanger, TheFloodTravelsThroughCellsUnseenNow) {
  MonitorHarness h(test::fastLearningSetup(), Scene{}, /*learn=*/true);
  for (int i = 0; i < 10; ++i) h.step({}, kHome);
  ASSERT_FALSE(h.monitor().learning());
  h.startRunning(kHome);
  const auto strip = test::pixelsOverTable(h, inStrip);
  const FrameResult alone = h.step({}, kHome, "", 0.0, test::noDepth(strip));
  EXPECT_TRUE(test::hasTransition(alone, SafetyState::kHalt, Reason::kBlindDangerZone));
  const FrameResult r = h.step(handAtStripEnd(), kHome, "", 0.0, test::noDepth(strip));
  ASSERT_EQ(r.clusters.size(), 1u);
  EXPECT_FALSE(r.clusters[0].in_danger);
  EXPECT_TRUE(r.clusters[0].unseen_danger);
  EXPECT_TRUE(test::hasReason(r, Reason::kUnseenIntrusion));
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
  // The unseen cells joined to unseen Z_d cells, as the monitor floods them.
  std::vector<std::uint8_t> flood(static_cast<size_t>(g.size()), 0);
  std::vector<int> seeds, flooded;
  std::vector<std::pair<int, int>> runs;
  for (int c = 0; c < g.size(); ++c) {
    if (zones.danger.at(c) && std::isnan(height[static_cast<size_t>(c)])) {
      flood[static_cast<size_t>(c)] = 1;
      seeds.push_back(c);
    }
  }
  floodUnseen(g.width(), g.height(), height.data(), h.monitor().background().observed().data(),
              seeds, flood.data(), flooded, runs);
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

}  // namespace
}  // namespace cellguard::perception
