#include "tests/bench/octomap_baseline.hpp"

#include <pcl/common/transforms.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <limits>

namespace cellguard::bench {

OctomapBaseline::OctomapBaseline(const FrameSet& set, bool discretize)
    : scene_(set),
      discretize_(discretize),
      tree_(kResolution),
      min_size_(minClusterVoxels(set.setup, kResolution)),
      tolerance_(set.setup.detection.cluster_tolerance) {
  for (const pcl::PointXYZ& p : scene_.backgroundPoints().points)
    background_.insert(tree_.coordToKey(p.x, p.y, p.z));
}

BaselineResult OctomapBaseline::process(const Cloud& driver_cloud,
                                        const perception::RobotState& robot) {
  BaselineResult r;
  Lap lap;
  scene_.setPose(robot);
  r.steps_us.push_back({"zones", lap()});
  Cloud robot_frame, kept;
  pcl::transformPointCloud(driver_cloud, robot_frame, scene_.robotFromCamera());
  r.steps_us.push_back({"transform", lap()});
  scene_.cropAndFilter(robot_frame, kept);
  r.points = static_cast<int>(kept.size());
  r.steps_us.push_back({"crop_self_filter", lap()});
  octomap::Pointcloud scan;
  scan.reserve(kept.size());
  for (const pcl::PointXYZ& p : kept.points) scan.push_back(p.x, p.y, p.z);
  const Eigen::Vector3f& o = scene_.cameraOrigin();
  tree_.clear();
  tree_.insertPointCloud(scan, octomap::point3d(o.x(), o.y(), o.z()), -1.0, false, discretize_);
  r.steps_us.push_back({"insert_point_cloud", lap()});
  Cloud::Ptr changed(new Cloud);
  r.voxels = changedVoxels(*changed);
  r.changed = static_cast<int>(changed->size());
  r.steps_us.push_back({"changed_voxels", lap()});
  std::vector<pcl::PointIndices> clusters;
  if (!changed->empty()) {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr search(new pcl::search::KdTree<pcl::PointXYZ>);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(tolerance_);
    ec.setMinClusterSize(min_size_);
    ec.setMaxClusterSize(std::numeric_limits<int>::max());
    ec.setSearchMethod(search);
    ec.setInputCloud(changed);
    ec.extract(clusters);
  }
  r.steps_us.push_back({"cluster", lap()});
  for (const pcl::PointIndices& c : clusters) zoneTest(scene_, *changed, c.indices, r);
  r.halt = r.danger_clusters > 0;
  r.steps_us.push_back({"zone_test", lap()});
  return r;
}

int OctomapBaseline::changedVoxels(Cloud& out) const {
  out.clear();
  int occupied = 0;
  const unsigned max_depth = tree_.getTreeDepth();
  for (auto it = tree_.begin_leafs(), end = tree_.end_leafs(); it != end; ++it) {
    if (!tree_.isNodeOccupied(*it)) continue;
    // A pruned node stands for 2^k voxels per axis with the same occupancy.
    const int span = 1 << (max_depth - it.getDepth());
    occupied += span * span * span;
    const octomap::OcTreeKey base = it.getIndexKey();
    for (int dz = 0; dz < span; ++dz) {
      for (int dy = 0; dy < span; ++dy) {
        for (int dx = 0; dx < span; ++dx) {
          const octomap::OcTreeKey key(static_cast<octomap::key_type>(base[0] + dx),
                                       static_cast<octomap::key_type>(base[1] + dy),
                                       static_cast<octomap::key_type>(base[2] + dz));
          if (background_.count(key)) continue;
          const octomap::point3d c = tree_.keyToCoord(key);
          out.push_back(pcl::PointXYZ(c.x(), c.y(), c.z()));
        }
      }
    }
  }
  return occupied;
}

}  // namespace cellguard::bench
