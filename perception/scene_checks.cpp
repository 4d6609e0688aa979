// The scene rules of step 7: blind cells in the danger zone and a camera that moved.

#include <algorithm>
#include <cmath>

#include "perception/monitor_stages.hpp"

namespace cellguard::perception {

int SceneStage::largestExposedBlindPatch(const geometry::Zones& zones,
                                         const ChangeClusters& clusters) {
  // Connected (8-neighbour) patches of blind cells that hold the change filter's square (as a
  // change must: dropouts along depth edges form lines one or two cells wide, an arm does
  // not). A patch is exposed when it touches a change or a cell outside Z_d and Z_r: something
  // dark (a black sleeve) can have come in that way.
  const int min_cells = setup_.detection.min_cluster_size;
  if (static_cast<int>(blind_cells_.size()) < min_cells) return 0;
  const int w = grid_.width(), h = grid_.height();
  // wide_blind_ is all 0 between frames; the blind cells lie in Z_d, so the square filter needs
  // only their box.
  geometry::CellBox box{w, h, 0, 0};
  for (const int c : blind_cells_) {
    wide_blind_[static_cast<size_t>(c)] = 1;
    const int x = c % w, y = c / w;
    box = {std::min(box.x0, x), std::min(box.y0, y), std::max(box.x1, x + 1),
           std::max(box.y1, y + 1)};
  }
  const int square =
      static_cast<int>(std::lround(setup_.detection.min_change_width / grid_.cellSize()));
  const int wide = keepWideChanges(wide_blind_, w, h, square, box, scratch_);
  const int largest = wide < min_cells ? 0 : largestWidePatch(zones, clusters);
  for (const int c : blind_cells_) wide_blind_[static_cast<size_t>(c)] = 0;
  return largest;
}

int SceneStage::largestWidePatch(const geometry::Zones& zones, const ChangeClusters& clusters) {
  const int w = grid_.width(), h = grid_.height();
  int largest = 0;
  for (const int start : blind_cells_) {
    if (visited_[static_cast<size_t>(start)] || !wide_blind_[static_cast<size_t>(start)]) continue;
    int size = 0;
    bool exposed = false;
    stack_.assign(1, start);
    visited_[static_cast<size_t>(start)] = 1;
    while (!stack_.empty()) {
      const int c = stack_.back();
      stack_.pop_back();
      ++size;
      const int x = c % w, y = c / w;
      for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1); ++ny) {
        for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx) {
          const int n = ny * w + nx;
          const size_t i = static_cast<size_t>(n);
          exposed |= clusters.label[i] >= 0 || !(zones.danger.at(n) || zones.robot.at(n));
          if (wide_blind_[i] && !visited_[i]) {
            visited_[i] = 1;
            stack_.push_back(n);
          }
        }
      }
    }
    if (exposed) largest = std::max(largest, size);
  }
  for (const int c : blind_cells_) visited_[static_cast<size_t>(c)] = 0;
  return largest;
}

void SceneStage::judge(const geometry::Zones& zones, const ChangeClusters& clusters,
                       FrameFacts& facts, std::string& detail, FrameResult& r) {
  const auto& fs = setup_.monitor.fail_safe;
  const CellCounts& n = counts_;
  r.danger_cells = n.danger;
  r.blind_cells = n.blind;
  // In bulk: a share of the watchable Z_d cells without depth, for invalid_frames frames. A
  // danger zone lying wholly where the camera never saw counts as blind.
  const double blind_share = n.watchable > 0 ? static_cast<double>(n.blind) / n.watchable
                             : n.danger > 0  ? 1.0
                                             : 0.0;
  if (blind_share_.update(blind_share >= fs.invalid_share)) {
    facts.blind_danger = true;
    detail += std::to_string(n.blind) + " of " + std::to_string(n.danger) +
              " Z_d cells without depth for " + std::to_string(blind_share_.run()) + " frames; ";
  }
  // Locally, at once: a blind patch as large as the smallest change the monitor detects, next
  // to a change or at Z_d's outer edge, may be an arm that returns no depth.
  const int patch = largestExposedBlindPatch(zones, clusters);
  if (patch >= setup_.detection.min_cluster_size) {
    facts.blind_danger = true;
    detail += "a blind patch of " + std::to_string(patch) + " Z_d cells at a change or the edge; ";
  }
  const double moved_share =
      n.static_known > 0 ? static_cast<double>(n.static_changed) / n.static_known : 0.0;
  if (camera_moved_.update(moved_share >= fs.camera_moved_share)) {
    facts.fault = Reason::kCameraMoved;
    facts.fault_detail = std::to_string(n.static_changed) + " of " +
                         std::to_string(n.static_known) +
                         " static cells changed; recalibrate the camera";
  }
}

}  // namespace cellguard::perception
