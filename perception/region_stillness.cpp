// Step 7's stillness clock (docs/monitor.md, "The decision"): how long each changed cell has
// kept its height, so that a region may be offered for ENABLE+CONFIRM once it has stayed put.

#include <cmath>

#include "perception/monitor_stages.hpp"

namespace cellguard::perception {

void RegionStage::resetStillness(const ChangeClusters& clusters,
                                 const std::vector<std::uint8_t>& changed,
                                 const HeightRaster& current) {
  // A cell's stillness clock stops only when it shows the background again, for
  // kBackgroundFrames frames in a row: a frame in which it is unseen or drops out of its cluster
  // (the thin-change filter) does not restart it, and neither does the rim of a still object
  // that flickers between it and the table behind. `changed` is the compare before the thin
  // filter. Only cells with a running clock (still_cells_) can stop.
  size_t kept = 0;
  for (const int c : still_cells_) {
    const size_t i = static_cast<size_t>(c);
    const bool background = clusters.label[i] < 0 && current.known(c) && !changed[i];
    background_run_[i] = background ? static_cast<std::uint8_t>(background_run_[i] + 1) : 0;
    if (background_run_[i] >= kBackgroundFrames) {
      still_since_[i] = NAN;
      background_run_[i] = 0;
    } else {
      still_cells_[kept++] = c;
    }
  }
  still_cells_.resize(kept);
}

bool RegionStage::interior(const ChangeClusters& clusters, int cell, int label) const {
  const int w = grid_.width(), h = grid_.height(), x = cell % w, y = cell / w;
  if (x == 0 || y == 0 || x == w - 1 || y == h - 1) return false;
  const int* l = clusters.label.data();
  return l[cell - 1] == label && l[cell + 1] == label && l[cell - w] == label &&
         l[cell + w] == label;
}

void RegionStage::updateStillness(double t, const ChangeClusters& clusters,
                                  const HeightRaster& current, const geometry::Zones& zones,
                                  FrameResult& r) {
  const float tol = static_cast<float>(setup_.monitor.confirm.still_tolerance);
  const double still_time = setup_.monitor.confirm.still_time;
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
      if (std::isnan(still_since_[c]) || std::abs(height - still_ref_[c]) > tol) {
        if (std::isnan(still_since_[c]) && !std::isnan(t)) still_cells_.push_back(cell);
        still_ref_[c] = height;
        still_since_[c] = t;
      }
      const bool still = t - still_since_[c] >= still_time;
      all_still &= still;
      if (interior(clusters, cell, k)) {
        any_inner = true;
        inner_still &= still;
      }
      if (!s.press && zones.human.at(cell)) {
        human_changes_[c] = 1;
        human_cells_.push_back(cell);
      }
    }
    s.still = any_inner ? inner_still : all_still;
  }
}

}  // namespace cellguard::perception
