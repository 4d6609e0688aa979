// Step 7's stillness clock and confirm requests (docs/monitor.md, "The decision"): which regions
// of changes have stayed still long enough to be offered for ENABLE+CONFIRM.

#include <cmath>

#include "perception/monitor_impl.hpp"

namespace cellguard::perception {

void Monitor::Impl::resetStillness() {
  // A cell's stillness clock stops only when it shows the background again, for
  // kBackgroundFrames frames in a row: a frame in which it is unseen or drops out of its cluster
  // (the thin-change filter) does not restart it, and neither does the rim of a still object
  // that flickers between it and the table behind. `changed` is the compare before the thin
  // filter. Only cells with a running clock (still_cells) can stop.
  size_t kept = 0;
  for (const int c : still_cells) {
    const size_t i = static_cast<size_t>(c);
    const bool background = clusters.label[i] < 0 && current.known(c) && !changed[i];
    background_run[i] = background ? static_cast<std::uint8_t>(background_run[i] + 1) : 0;
    if (background_run[i] >= kBackgroundFrames) {
      still_since[i] = NAN;
      background_run[i] = 0;
    } else {
      still_cells[kept++] = c;
    }
  }
  still_cells.resize(kept);
}

bool Monitor::Impl::interior(int cell, int label) const {
  const int w = grid.width(), h = grid.height(), x = cell % w, y = cell / w;
  if (x == 0 || y == 0 || x == w - 1 || y == h - 1) return false;
  const int* l = clusters.label.data();
  return l[cell - 1] == label && l[cell + 1] == label && l[cell - w] == label &&
         l[cell + w] == label;
}

void Monitor::Impl::updateStillness(double t, FrameResult& r) {
  const float tol = static_cast<float>(setup.monitor.confirm.still_tolerance);
  const double still_time = setup.monitor.confirm.still_time;
  for (int k = 0; k < clusters.count; ++k) {
    ClusterSummary& s = r.clusters[static_cast<size_t>(k)];
    // The rim of a still object flickers between it and what lies behind (depth edges), so
    // stillness is judged on the interior cells, or on all cells of a region without any.
    bool all_still = true, inner_still = true, any_inner = false;
    for (int i = clusters.start[static_cast<size_t>(k)];
         i < clusters.start[static_cast<size_t>(k) + 1]; ++i) {
      const int cell = clusters.cells[static_cast<size_t>(i)];
      const size_t c = static_cast<size_t>(cell);
      const float height = current.height[c];
      if (std::isnan(still_since[c]) || std::abs(height - still_ref[c]) > tol) {
        if (std::isnan(still_since[c]) && !std::isnan(t)) still_cells.push_back(cell);
        still_ref[c] = height;
        still_since[c] = t;
      }
      const bool still = t - still_since[c] >= still_time;
      all_still &= still;
      if (interior(cell, k)) {
        any_inner = true;
        inner_still &= still;
      }
      if (!s.press && zones.human.at(cell)) {
        human_changes[c] = 1;
        human_cells.push_back(cell);
      }
    }
    s.still = any_inner ? inner_still : all_still;
  }
}

void Monitor::Impl::findConfirmRequests(FrameResult& r) {
  r.confirm_requests.clear();
  for (int k = 0; k < clusters.count; ++k) {
    const ClusterSummary& s = r.clusters[static_cast<size_t>(k)];
    if (!s.still || s.press || s.robot_zone_only || !(s.in_danger || s.unseen_danger)) continue;
    ConfirmRequest q;
    q.cluster = k;
    for (int i = clusters.start[static_cast<size_t>(k)];
         i < clusters.start[static_cast<size_t>(k) + 1]; ++i) {
      const int c = clusters.cells[static_cast<size_t>(i)];
      if (current.known(c)) q.cells.push_back(c);
    }
    r.confirm_requests.push_back(std::move(q));
  }
}

}  // namespace cellguard::perception
