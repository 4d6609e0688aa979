#pragma once

// Baseline A: the plain PCL pipeline (as the per-frame targets name it): transform, self-filter
// (and, for Extent::kWorkspace, a crop to the workspace), VoxelGrid, OctreePointCloudChangeDetector
// against the background cloud, cellguard's change rules on the new voxels
// (BaselineScene::isChange, keepWide: at a 1 cm leaf a voxel is a cell's column),
// EuclideanClusterExtraction with a kd-tree, zone test. Two variants of the clustering:
//   kAllPoints   (bench name "pcl"): the whole voxelised frame is segmented into Euclidean
//                clusters (PCL's object segmentation); the changes of each segment with at
//                least min_cluster_size of them are then clustered into changed parts;
//   kChangedOnly ("pcl_changed_only", A'): only the changes are clustered.
// Either way a changed part of at least min_cluster_size voxels that the zone test halts on
// halts, so both variants decide alike; "pcl" shows what clustering the whole frame costs.

#include <memory>

#include "tests/bench/baseline_common.hpp"

namespace cellguard::bench {

class PclBaseline : public Baseline {
 public:
  enum class Clustering { kAllPoints, kChangedOnly };

  /// Builds the background cloud (one point per occupied voxel of the empty-cell frames, over
  /// the same extent as the frames).
  PclBaseline(const FrameSet& set, Clustering clustering, Extent extent);

  BaselineResult process(const Cloud& driver_cloud, const perception::RobotState& robot) override;
  const BaselineScene& scene() const override { return scene_; }

  static constexpr double kVoxel = 0.01;  ///< VoxelGrid leaf = octree resolution = cell size [m]

 private:
  void clusterAll(const Cloud::Ptr& voxels, const std::vector<int>& changed, BaselineResult& r);
  void clusterChanged(const Cloud::Ptr& voxels, const std::vector<int>& changed, BaselineResult& r);

  BaselineScene scene_;
  Clustering clustering_;
  Extent extent_;
  Cloud::Ptr background_;
  Eigen::Vector3f corner_;  ///< min corner of the octree's cube [m], a multiple of kVoxel
  double side_ = 0.0;       ///< edge of the octree's cube [m], a power of two times kVoxel
  int min_size_ = 1;
  double tolerance_ = 0.04;
};

}  // namespace cellguard::bench
