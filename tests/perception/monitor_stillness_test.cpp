// Monitor-level behaviour of the stillness clock behind confirm requests (docs/monitor.md, "The
// decision"): a still object is offered after still_time, and frames in which its cells are
// unseen or drop out of their cluster do not restart the clock. Exact synthetic renders of the
// engine-assembly cell; each test states what it guarantees.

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
    const Eigen::Vector3d p = test::pointOf(h, i, mm);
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
// (This failed once: scanCells restarted the clock of every known cell not in `changed`, which
// keepWideChanges had already thinned, and the request came 8 frames late: frame 24, not 16.)
TEST(Stillness, AFrameInWhichTheThinFilterDropsTheCellsDoesNotRestartTheClock) {
  const int base = baseFrame();
  EditedFrame e;
  const int k = firstConfirmFrame(keeping(-4, 4, -1, 1), &e);
  EXPECT_EQ(e.clusters, 0u);
  EXPECT_EQ(e.raised, 16);
  EXPECT_EQ(e.changed, 0);  // all 16 removed by the thin filter
  EXPECT_EQ(k, base);
}

/// As firstConfirmFrame, but in the frames listed the box is gone (its cells show the table).
int firstConfirmFrameWithGaps(const std::vector<int>& gone) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.confirm.still_time = 0.5;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  const Eigen::Vector2d spot = h.dangerSpot();
  Scene box;
  box.boxes.push_back(test::handBox(spot.x(), spot.y() - 0.02, 0.1, 0.1));
  for (int k = 0; k < 50; ++k) {
    const bool absent = std::find(gone.begin(), gone.end(), k) != gone.end();
    const FrameResult r = h.step(absent ? Scene{} : box, kHome);
    if (absent) {
      EXPECT_TRUE(r.clusters.empty()) << "frame " << k;
    }
    if (!r.confirm_requests.empty()) return k;
  }
  return -1;
}

// The rim of a still object flickers between it and the table behind (depth edges), so a cell's
// clock restarts only when it has shown the background for kBackgroundFrames (3) frames in a
// row: one or two frames in which the whole box reads as table change nothing, three restart
// every clock, and the request comes a still_time after the box is back. (The static_object
// scenario halted on one corner cell of a confirm-requested box: its clock had restarted after
// a single frame of table.)
TEST(Stillness, TheClockRestartsOnlyAfterThreeFramesOfBackground) {
  const int base = baseFrame();
  EXPECT_EQ(firstConfirmFrameWithGaps({kPerturbed}), base);
  EXPECT_EQ(firstConfirmFrameWithGaps({kPerturbed, kPerturbed + 1}), base);
  EXPECT_GE(firstConfirmFrameWithGaps({kPerturbed, kPerturbed + 1, kPerturbed + 2}),
            kPerturbed + 3 + 15);
}

}  // namespace
}  // namespace cellguard::perception
