// Step 7, per change region: where it lies, whether it is still, whether it can be an object
// put down. The decision (perception/decision.cpp) reads the facts this fills.

#include <algorithm>
#include <cmath>

#include "perception/monitor_stages.hpp"

namespace cellguard::perception {

RegionStage::RegionStage(const MonitorSetup& s, const geometry::WorkspaceGrid& g)
    : setup_(s),
      grid_(g),
      still_ref_(static_cast<size_t>(g.size()), 0.0f),
      still_since_(static_cast<size_t>(g.size()), NAN),
      background_run_(static_cast<size_t>(g.size()), 0),
      human_changes_(static_cast<size_t>(g.size()), 0),
      unfit_(static_cast<size_t>(g.size()), 0) {}

void RegionStage::assess(double t, const ChangeClusters& clusters,
                         const std::vector<std::uint8_t>& changed, const HeightRaster& current,
                         const BackgroundModel& model, const RobotStage& robot,
                         const SceneStage& scene, const std::vector<std::uint8_t>& is_press,
                         FrameResult& r, FrameFacts& facts) {
  for (const int c : human_cells_) human_changes_[static_cast<size_t>(c)] = 0;
  human_cells_.clear();
  resetStillness(clusters, changed, current);
  summarise(clusters, current, model, robot, scene, r);
  for (int k = 0; k < clusters.count; ++k) {
    r.clusters[static_cast<size_t>(k)].press = is_press[static_cast<size_t>(k)] != 0;
  }
  updateStillness(t, clusters, current, robot.zones(), r);
  facts.regions.assign(r.clusters.size(), {});
  for (size_t k = 0; k < r.clusters.size(); ++k) {
    const ClusterSummary& s = r.clusters[k];
    RegionFacts& f = facts.regions[k];
    f.in_danger = s.in_danger;
    f.robot_zone_only = s.robot_zone_only;
    f.runs_into_unseen_danger = s.unseen_danger;
    f.press = s.press;
    f.still = s.still;
    f.explained_by_robot = s.robot_explained;
  }
  markObjectLike(clusters, model, r, facts);
}

void RegionStage::summarise(const ChangeClusters& clusters, const HeightRaster& current,
                            const BackgroundModel& model, const RobotStage& robot,
                            const SceneStage& scene, FrameResult& r) {
  const geometry::Zones& zones = robot.zones();
  const geometry::Mask& footprints = robot.footprintCells();
  r.clusters.assign(static_cast<size_t>(clusters.count), {});
  for (int k = 0; k < clusters.count; ++k) {
    ClusterSummary& s = r.clusters[static_cast<size_t>(k)];
    s.size = clusters.size(k);
    s.robot_zone_only = true;
    s.top = -INFINITY;
    s.max_rise = -INFINITY;
    double sx = 0.0, sy = 0.0;
    bool touches_footprint = false;
    s.robot_explained = true;
    for (int i = clusters.start[static_cast<size_t>(k)];
         i < clusters.start[static_cast<size_t>(k) + 1]; ++i) {
      const int c = clusters.cells[static_cast<size_t>(i)];
      const bool danger = zones.danger.at(c);
      s.in_danger |= danger;
      s.danger_cells += danger ? 1 : 0;
      s.robot_zone_only &= zones.robot.at(c);
      touches_footprint |= footprints.at(c);
      const float height = current.height[static_cast<size_t>(c)];
      s.top = std::max(s.top, height);
      const float under = model.heights()[static_cast<size_t>(c)];
      s.max_rise = std::max(s.max_rise, height - under);
      s.robot_explained =
          s.robot_explained &&
          robot.explains(c, height, under, model.observed()[static_cast<size_t>(c)]);
      const Eigen::Vector2d centre = grid_.center(grid_.cellAt(c));
      sx += centre.x();
      sy += centre.y();
      if (!s.unseen_danger && scene.anyUnseenDanger()) s.unseen_danger = scene.nearUnseenDanger(c);
    }
    // Reaching into a footprint from outside Z_r is reaching where the robot just worked.
    s.in_danger |= !s.robot_zone_only && touches_footprint;
    s.centroid_x = static_cast<float>(sx / s.size);
    s.centroid_y = static_cast<float>(sy / s.size);
  }
}

void RegionStage::markObjectLike(const ChangeClusters& clusters, const BackgroundModel& model,
                                 const FrameResult& r, FrameFacts& facts) {
  // An object put down lies on the table (not the floor), inside the workspace (not at its
  // border, where a body comes in from outside), no higher than max_object_height. A region
  // near one that fails these (a hand over a box, the body the hand belongs to) is not offered
  // either: confirming it could write a person into the background.
  const auto& confirm = setup_.monitor.confirm;
  const float floor = static_cast<float>(setup_.table_height - setup_.detection.change_threshold);
  const float ceiling = static_cast<float>(setup_.table_height + confirm.max_object_height);
  const int w = grid_.width(), h = grid_.height();
  std::vector<std::uint8_t> fits(r.clusters.size(), 1);
  bool any_unfit = false;
  for (int k = 0; k < clusters.count; ++k) {
    bool fit = r.clusters[static_cast<size_t>(k)].top <= ceiling;
    for (int i = clusters.start[static_cast<size_t>(k)];
         fit && i < clusters.start[static_cast<size_t>(k) + 1]; ++i) {
      const int c = clusters.cells[static_cast<size_t>(i)], x = c % w, y = c / w;
      const float under = model.heights()[static_cast<size_t>(c)];
      fit = x > 0 && y > 0 && x < w - 1 && y < h - 1 && !(under < floor);
    }
    fits[static_cast<size_t>(k)] = fit ? 1 : 0;
    any_unfit |= !fit;
  }
  auto markUnfit = [&](std::uint8_t value) {
    for (int k = 0; k < clusters.count; ++k) {
      if (fits[static_cast<size_t>(k)]) continue;
      for (int i = clusters.start[static_cast<size_t>(k)];
           i < clusters.start[static_cast<size_t>(k) + 1]; ++i) {
        unfit_[static_cast<size_t>(clusters.cells[static_cast<size_t>(i)])] = value;
      }
    }
  };
  if (any_unfit) markUnfit(1);
  for (int k = 0; k < clusters.count; ++k) {
    RegionFacts& f = facts.regions[static_cast<size_t>(k)];
    // Only still regions can be offered; the neighbourhood search is only needed for them.
    f.object_like =
        fits[static_cast<size_t>(k)] && (!f.still || !any_unfit || !nearAny(clusters, k, unfit_));
  }
  if (any_unfit) markUnfit(0);  // leave the scratch clear for the next frame
}

bool RegionStage::nearAny(const ChangeClusters& clusters, int k,
                          const std::vector<std::uint8_t>& marks) const {
  // "Near": within twice the cluster tolerance in the grid, across cells a hand can hide.
  const int reach =
      static_cast<int>(std::ceil(2.0 * setup_.detection.cluster_tolerance / grid_.cellSize()));
  const int w = grid_.width(), h = grid_.height();
  for (int i = clusters.start[static_cast<size_t>(k)];
       i < clusters.start[static_cast<size_t>(k) + 1]; ++i) {
    const int c = clusters.cells[static_cast<size_t>(i)], x = c % w, y = c / w;
    for (int ny = std::max(0, y - reach); ny <= std::min(h - 1, y + reach); ++ny) {
      for (int nx = std::max(0, x - reach); nx <= std::min(w - 1, x + reach); ++nx) {
        if (marks[static_cast<size_t>(ny * w + nx)]) return true;
      }
    }
  }
  return false;
}

std::vector<ConfirmRequest> RegionStage::confirmRequests(const Judgement& j,
                                                         const ChangeClusters& clusters,
                                                         const HeightRaster& current) const {
  std::vector<ConfirmRequest> requests;
  for (int k = 0; k < clusters.count; ++k) {
    if (j.outcomes[static_cast<size_t>(k)] != RegionOutcome::kConfirmable) continue;
    ConfirmRequest q;
    q.cluster = k;
    for (int i = clusters.start[static_cast<size_t>(k)];
         i < clusters.start[static_cast<size_t>(k) + 1]; ++i) {
      const int c = clusters.cells[static_cast<size_t>(i)];
      if (current.known(c)) q.cells.push_back(c);
    }
    requests.push_back(std::move(q));
  }
  return requests;
}

}  // namespace cellguard::perception
