#include "tests/bench/pcl_baseline.hpp"

#include <pcl/common/io.h>
#include <pcl/common/transforms.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/octree/octree_pointcloud.h>
#include <pcl/octree/octree_pointcloud_changedetector.h>

#include <cmath>
#include <stdexcept>

namespace cellguard::bench {
namespace {

/// Gives the octree a cube whose edge is a power of two times its resolution, with its min
/// corner `lo` on a multiple of the resolution, so that PCL keeps that corner and the octree's
/// voxels are VoxelGrid's voxels (both start at multiples of the leaf size).
template <class Octree>
void defineBox(Octree& octree, const Eigen::Vector3f& lo, double side) {
  octree.defineBoundingBox(lo.x(), lo.y(), lo.z(), lo.x() + side, lo.y() + side, lo.z() + side);
  double x0, y0, z0, x1, y1, z1;
  octree.getBoundingBox(x0, y0, z0, x1, y1, z1);
  if (std::abs(x0 - lo.x()) > 1e-6 || std::abs(y0 - lo.y()) > 1e-6 || std::abs(z0 - lo.z()) > 1e-6)
    throw std::logic_error("bench: PCL moved the octree's corner; voxels would not align");
}

/// The octree's min corner: the workspace's (a multiple of 1 cm), or for the whole frame the
/// corner of the camera's range, moved down to a multiple of the voxel.
Eigen::Vector3f cubeCorner(const BaselineScene& scene, Extent extent, double voxel) {
  if (extent == Extent::kWorkspace) return scene.boxMin();
  const Eigen::Vector3f lo = scene.rangeMin();
  const auto snap = [voxel](float x) { return static_cast<float>(std::floor(x / voxel) * voxel); };
  return {snap(lo.x()), snap(lo.y()), snap(lo.z())};
}

double cubeSide(const BaselineScene& scene, Extent extent, double voxel) {
  const Eigen::Vector3f hi = extent == Extent::kWorkspace ? scene.boxMax() : scene.rangeMax();
  const Eigen::Vector3f span = hi - cubeCorner(scene, extent, voxel);
  const double cells = std::ceil(span.maxCoeff() / voxel - 1e-6);
  return voxel * std::exp2(std::ceil(std::log2(cells)));
}

}  // namespace

PclBaseline::PclBaseline(const FrameSet& set, Clustering clustering, Extent extent)
    : scene_(set),
      clustering_(clustering),
      extent_(extent),
      background_(new Cloud),
      corner_(cubeCorner(scene_, extent, kVoxel)),
      side_(cubeSide(scene_, extent, kVoxel)),
      min_size_(set.setup.detection.min_cluster_size),
      tolerance_(set.setup.detection.cluster_tolerance) {
  Cloud::Ptr all(new Cloud(scene_.backgroundPoints(extent_)));
  pcl::octree::OctreePointCloud<pcl::PointXYZ> octree(kVoxel);
  defineBox(octree, corner_, side_);
  octree.setInputCloud(all);
  octree.addPointsFromInputCloud();
  pcl::octree::OctreePointCloud<pcl::PointXYZ>::AlignedPointTVector centres;
  octree.getOccupiedVoxelCenters(centres);
  background_->points.assign(centres.begin(), centres.end());
  background_->width = static_cast<std::uint32_t>(centres.size());
  background_->height = 1;
}

BaselineResult PclBaseline::process(const Cloud& driver_cloud,
                                    const perception::RobotState& robot) {
  BaselineResult r;
  Lap lap;
  scene_.setPose(robot);
  r.steps_us.push_back({"zones", lap()});
  Cloud robot_frame;
  pcl::transformPointCloud(driver_cloud, robot_frame, scene_.robotFromCamera());
  r.steps_us.push_back({"transform", lap()});
  Cloud::Ptr kept(new Cloud);
  scene_.filterPoints(robot_frame, extent_, *kept);
  r.points = static_cast<int>(kept->size());
  r.steps_us.push_back({"self_filter", lap()});
  scene_.findUnseenDanger();
  r.steps_us.push_back({"unseen_danger", lap()});
  Cloud::Ptr voxels(new Cloud);
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setLeafSize(kVoxel, kVoxel, kVoxel);
  grid.setInputCloud(kept);
  grid.filter(*voxels);
  r.voxels = static_cast<int>(voxels->size());
  r.steps_us.push_back({"voxel_grid", lap()});
  // The detector compares its two buffers: the background goes into the first, the frame into
  // the second. switchBuffers() makes the frame the reference, so the background is inserted
  // again every frame (deleteCurrentBuffer() does not restore it: tried, it loses the reference).
  pcl::octree::OctreePointCloudChangeDetector<pcl::PointXYZ> octree(kVoxel);
  defineBox(octree, corner_, side_);
  octree.setInputCloud(background_);
  octree.addPointsFromInputCloud();
  octree.switchBuffers();
  octree.setInputCloud(voxels);
  octree.addPointsFromInputCloud();
  std::vector<int> fresh, changed;
  octree.getPointIndicesFromNewVoxels(fresh);
  r.steps_us.push_back({"change_detect", lap()});
  // isChange is false outside the workspace: no zone lies there.
  for (const int i : fresh)
    if (scene_.isChange((*voxels)[static_cast<size_t>(i)])) changed.push_back(i);
  scene_.keepWide(*voxels, changed);
  r.changed = static_cast<int>(changed.size());
  r.steps_us.push_back({"change_rules", lap()});
  if (clustering_ == Clustering::kAllPoints)
    clusterAll(voxels, changed, r);
  else
    clusterChanged(voxels, changed, r);
  r.halt = r.danger_clusters + r.unseen_clusters > 0;
  return r;
}

void PclBaseline::clusterAll(const Cloud::Ptr& voxels, const std::vector<int>& changed,
                             BaselineResult& r) {
  Lap lap;
  std::vector<pcl::PointIndices> segments;
  euclideanClusters(voxels, tolerance_, 1, segments);
  r.steps_us.push_back({"segment_all", lap()});
  // A segment changed when at least min_size of its voxels are new; its new voxels are then
  // split into parts with the same tolerance, as a segment may have only partly changed (the
  // table with a hand on it, or with flying pixels of the robot's silhouette scattered over it).
  std::vector<std::uint8_t> is_new(voxels->size(), 0);
  for (const int i : changed) is_new[static_cast<size_t>(i)] = 1;
  std::vector<int> fresh, in_changed_segments;
  for (const pcl::PointIndices& s : segments) {
    fresh.clear();
    for (const int i : s.indices)
      if (is_new[static_cast<size_t>(i)]) fresh.push_back(i);
    if (static_cast<int>(fresh.size()) >= min_size_)
      in_changed_segments.insert(in_changed_segments.end(), fresh.begin(), fresh.end());
  }
  clusterChanged(voxels, in_changed_segments, r);
}

void PclBaseline::clusterChanged(const Cloud::Ptr& voxels, const std::vector<int>& changed,
                                 BaselineResult& r) {
  Lap lap;
  Cloud::Ptr cloud(new Cloud);
  pcl::copyPointCloud(*voxels, changed, *cloud);
  std::vector<pcl::PointIndices> clusters;
  euclideanClusters(cloud, tolerance_, min_size_, clusters);
  r.steps_us.push_back({"cluster", lap()});
  for (const pcl::PointIndices& c : clusters) zoneTest(scene_, *cloud, c.indices, r);
  r.steps_us.push_back({"zone_test", lap()});
}

}  // namespace cellguard::bench
