#include "tests/bench/octomap_baseline.hpp"

#include <pcl/common/transforms.h>

#include <unordered_map>

namespace cellguard::bench {

OctomapBaseline::OctomapBaseline(const FrameSet& set, bool discretize, Extent extent)
    : scene_(set),
      discretize_(discretize),
      extent_(extent),
      tree_(kResolution),
      min_size_(minClusterVoxels(set.setup, kResolution)),
      tolerance_(set.setup.detection.cluster_tolerance) {
  for (const pcl::PointXYZ& p : scene_.backgroundPoints(extent_).points)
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
  scene_.filterPoints(robot_frame, extent_, kept);
  r.points = static_cast<int>(kept.size());
  r.steps_us.push_back({"self_filter", lap()});
  scene_.findUnseenDanger();
  r.steps_us.push_back({"unseen_danger", lap()});
  octomap::Pointcloud scan;
  scan.reserve(kept.size());
  for (const pcl::PointXYZ& p : kept.points) scan.push_back(p.x, p.y, p.z);
  const Eigen::Vector3f& o = scene_.cameraOrigin();
  tree_.clear();
  tree_.insertPointCloud(scan, octomap::point3d(o.x(), o.y(), o.z()), -1.0, false, discretize_);
  r.steps_us.push_back({"insert_point_cloud", lap()});
  Cloud::Ptr fresh(new Cloud), changed(new Cloud);
  std::vector<octomap::OcTreeKey> keys;
  r.voxels = newVoxels(*fresh, keys);
  r.steps_us.push_back({"changed_voxels", lap()});
  std::vector<std::vector<int>> points_of;
  changeRules(kept, *fresh, keys, *changed, points_of);
  r.changed = static_cast<int>(changed->size());
  r.steps_us.push_back({"change_rules", lap()});
  std::vector<pcl::PointIndices> clusters;
  euclideanClusters(changed, tolerance_, min_size_, clusters);
  r.steps_us.push_back({"cluster", lap()});
  std::vector<int> members;
  for (const pcl::PointIndices& c : clusters) {
    members.clear();
    for (const int v : c.indices) {
      const std::vector<int>& p = points_of[static_cast<size_t>(v)];
      members.insert(members.end(), p.begin(), p.end());
    }
    zoneTest(scene_, kept, members, r);
  }
  r.halt = r.danger_clusters + r.unseen_clusters > 0;
  r.steps_us.push_back({"zone_test", lap()});
  return r;
}

void OctomapBaseline::changeRules(const Cloud& kept, const Cloud& fresh,
                                  const std::vector<octomap::OcTreeKey>& keys, Cloud& changed,
                                  std::vector<std::vector<int>>& points_of) {
  // The rules are cellguard's, on its 1 cm zone grid, so they look at the measured points in the
  // new voxels: a 2 cm voxel's centre lies on a corner of four cells.
  std::unordered_map<octomap::OcTreeKey, int, octomap::OcTreeKey::KeyHash> voxel_of;
  for (size_t v = 0; v < keys.size(); ++v) voxel_of.emplace(keys[v], static_cast<int>(v));
  std::vector<int> points, voxel(kept.size(), -1);
  for (size_t i = 0; i < kept.size(); ++i) {
    const pcl::PointXYZ& p = kept[i];
    // isChange is false outside the workspace: no zone lies there.
    if (!scene_.isChange(p)) continue;
    const auto it = voxel_of.find(tree_.coordToKey(p.x, p.y, p.z));
    if (it == voxel_of.end()) continue;
    points.push_back(static_cast<int>(i));
    voxel[i] = it->second;
  }
  scene_.keepWide(kept, points);
  std::vector<std::vector<int>> of_fresh(fresh.size());
  for (const int i : points)
    of_fresh[static_cast<size_t>(voxel[static_cast<size_t>(i)])].push_back(i);
  changed.clear();
  points_of.clear();
  for (size_t v = 0; v < fresh.size(); ++v) {
    if (of_fresh[v].empty()) continue;
    changed.push_back(fresh[v]);
    points_of.push_back(std::move(of_fresh[v]));
  }
}

int OctomapBaseline::newVoxels(Cloud& out, std::vector<octomap::OcTreeKey>& keys) const {
  out.clear();
  keys.clear();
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
          keys.push_back(key);
        }
      }
    }
  }
  return occupied;
}

}  // namespace cellguard::bench
