#pragma once

// Baseline B: OctoMap as the per-frame model, as MoveIt's occupancy map uses it. Each frame the
// tree is cleared and the frame's self-filtered points (the whole frame, or for
// Extent::kWorkspace only those in the workspace) are inserted with
// insertPointCloud from the camera origin (ray casting: the free space along every ray, the end
// point occupied). Occupied voxels that are not background voxels are new; cellguard's change
// rules then run on the kept points in them (on its 1 cm zone grid: a 2 cm voxel's centre lies on
// a corner of four cells), the voxels keeping a change point are clustered
// (EuclideanClusterExtraction, cellguard's tolerance, its min size in cells converted to 2 cm
// voxels) and the zone test runs on each cluster's change points. Clearing the tree every frame
// keeps the decision free of OctoMap's slow forgetting (one hit marks a voxel, about nine misses
// clear it); a persistent map would cost about the same per insert and halt on ghosts. `discretize`
// is insertPointCloud's option that casts one ray per end voxel instead of one per point.

#include <octomap/OcTree.h>

#include <vector>

#include "tests/bench/baseline_common.hpp"

namespace cellguard::bench {

class OctomapBaseline : public Baseline {
 public:
  /// Collects the background voxels (keys of the empty-cell frames' points, over `extent`).
  OctomapBaseline(const FrameSet& set, bool discretize, Extent extent);

  BaselineResult process(const Cloud& driver_cloud, const perception::RobotState& robot) override;
  const BaselineScene& scene() const override { return scene_; }

  static constexpr double kResolution = 0.02;  ///< [m], the usual MoveIt/OctoMap resolution

 private:
  /// Centres (and keys) of the occupied voxels that are not background voxels, pruned nodes
  /// expanded; returns the number of occupied voxels.
  int newVoxels(Cloud& out, std::vector<octomap::OcTreeKey>& keys) const;
  /// cellguard's change rules (BaselineScene::isChange, keepWide) on the kept points that fell
  /// in the new voxels `fresh`: `changed` gets the voxels with a point left, `points_of` those
  /// points per voxel of `changed`.
  void changeRules(const Cloud& kept, const Cloud& fresh,
                   const std::vector<octomap::OcTreeKey>& keys, Cloud& changed,
                   std::vector<std::vector<int>>& points_of);

  BaselineScene scene_;
  bool discretize_;
  Extent extent_;
  octomap::OcTree tree_;
  octomap::KeySet background_;
  int min_size_;
  double tolerance_;
};

}  // namespace cellguard::bench
