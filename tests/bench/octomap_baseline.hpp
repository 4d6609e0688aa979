#pragma once

// Baseline B: OctoMap as the per-frame model, as MoveIt's occupancy map uses it. Each frame the
// tree is cleared and the frame's kept points (cropped, self-filtered) are inserted with
// insertPointCloud from the camera origin (ray casting: the free space along every ray, the end
// point occupied). Occupied voxels that are not background voxels are the changes; they are
// clustered (EuclideanClusterExtraction, cellguard's tolerance, its min size in cells converted
// to 2 cm voxels) and a cluster over Z_d halts. Clearing the tree every frame keeps the decision
// free of OctoMap's slow forgetting (DESIGN "OctoMap's slow forgetting"); a persistent map would
// cost about the same per insert and halt on ghosts. `discretize` is insertPointCloud's option
// that casts one ray per end voxel instead of one per point.

#include <octomap/OcTree.h>

#include "tests/bench/baseline_common.hpp"

namespace cellguard::bench {

class OctomapBaseline : public Baseline {
 public:
  /// Collects the background voxels (keys of the empty-cell frames' points).
  OctomapBaseline(const FrameSet& set, bool discretize);

  BaselineResult process(const Cloud& driver_cloud, const perception::RobotState& robot) override;
  const BaselineScene& scene() const override { return scene_; }

  static constexpr double kResolution = 0.02;  ///< [m], the usual MoveIt/OctoMap resolution

 private:
  /// Centres of the occupied voxels that are not background (pruned nodes expanded); returns
  /// the number of occupied voxels.
  int changedVoxels(Cloud& out) const;

  BaselineScene scene_;
  bool discretize_;
  octomap::OcTree tree_;
  octomap::KeySet background_;
  int min_size_;
  double tolerance_;
};

}  // namespace cellguard::bench
