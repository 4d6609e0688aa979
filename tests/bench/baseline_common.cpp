#include "tests/bench/baseline_common.hpp"

#include <pcl/common/transforms.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "perception/monitor_config.hpp"
#include "perception/unseen_flood.hpp"

namespace cellguard::bench {
namespace {

const geometry::ObjectConfig* findObject(const perception::MonitorSetup& s,
                                         const std::string& name) {
  for (const auto& o : s.objects)
    if (o.name == name) return &o;
  return nullptr;
}

}  // namespace

BaselineScene::BaselineScene(const FrameSet& set)
    : set_(set),
      camera_(set.setup.camera),
      grid_(set.setup.grid),
      robot_(set.setup.robot),
      deprojector_(camera_, {set.setup.monitor.depth.mixed_pixel_gap, {}}),
      filter_(grid_, perception::selfFilterPadding(set.setup.monitor.self_filter,
                                                   set.setup.monitor.fail_safe)),
      robot_from_camera_(set.setup.camera.T_robot_camera.cast<float>()),
      camera_origin_(camera_.origin().cast<float>()),
      wide_square_(static_cast<int>(
          std::lround(set.setup.detection.min_change_width / set.setup.grid.cell_size))) {
  std::uint64_t next = 0;
  observed_ = learnedMonitor(set, next)->background().observed();
  const geometry::GridConfig& g = grid_.config();
  box_min_ =
      Eigen::Vector3f(static_cast<float>(g.origin_x), static_cast<float>(g.origin_y),
                      static_cast<float>(set.setup.table_height - perception::kBelowTableMargin));
  box_max_ = Eigen::Vector3f(static_cast<float>(g.origin_x + g.width * g.cell_size),
                             static_cast<float>(g.origin_y + g.height * g.cell_size),
                             static_cast<float>(set.setup.table_height + set.setup.max_height));
  upward_from_ = static_cast<float>(set.setup.table_height + set.setup.detection.change_threshold);
  // A point is origin + depth · ray with depth <= max_range and the ray's z = 1, so the longest
  // ray (an image corner's) bounds how far from the camera it can lie.
  float longest = 1.0f;
  for (const Eigen::Vector3f& ray : camera_.robotRays()) longest = std::max(longest, ray.norm());
  const float reach = static_cast<float>(camera_.config().max_range) * longest;
  range_min_ = camera_origin_ - Eigen::Vector3f::Constant(reach);
  range_max_ = camera_origin_ + Eigen::Vector3f::Constant(reach);
}

void BaselineScene::driverCloud(const perception::DepthFrame& frame, Cloud& out) const {
  Cloud robot_frame;
  deprojector_.deproject(frame, robot_frame);
  pcl::transformPointCloud(robot_frame, out, robot_from_camera_.inverse());
}

void BaselineScene::setPose(const perception::RobotState& robot) {
  const geometry::ObjectConfig* object =
      robot.carried_object.empty() ? nullptr : findObject(set_.setup, robot.carried_object);
  const geometry::RobotBody body = robot_.bodyAt(robot.q, object);
  zones_ = geometry::computeZones(grid_, body, set_.setup.zones);
  filter_.setBody(body, zones_.robot);
}

void BaselineScene::filterPoints(const Cloud& robot_frame, Extent extent, Cloud& out) {
  out.clear();
  out.reserve(robot_frame.size());
  top_.assign(static_cast<size_t>(grid_.size()), std::numeric_limits<float>::quiet_NaN());
  for (const pcl::PointXYZ& p : robot_frame.points) {
    if (!std::isfinite(p.z)) continue;
    const auto cell = workspaceCell(p);
    if (!cell) {
      if (extent == Extent::kWholeFrame) out.push_back(p);
      continue;
    }
    const int c = grid_.index(*cell);
    if (filter_.isRobot(c, p.getVector3fMap())) continue;
    float& top = top_[static_cast<size_t>(c)];
    top = std::isnan(top) ? p.z : std::max(top, p.z);
    out.push_back(p);
  }
}

std::optional<geometry::Cell> BaselineScene::workspaceCell(const pcl::PointXYZ& p) const {
  if (!(p.z >= box_min_.z() && p.z <= box_max_.z())) return std::nullopt;
  return grid_.cellOf(p.x, p.y);
}

void BaselineScene::findUnseenDanger() {
  // The monitor's own flood (perception/unseen_flood), from the Z_d cells without a kept point,
  // through cells without one that the empty-cell frames saw.
  unseen_danger_.assign(static_cast<size_t>(grid_.size()), 0);
  seeds_.clear();
  for (int c = 0; c < grid_.size(); ++c) {
    if (!zones_.danger.at(c) || !std::isnan(top_[static_cast<size_t>(c)])) continue;
    unseen_danger_[static_cast<size_t>(c)] = 1;
    seeds_.push_back(c);
  }
  perception::floodUnseen(grid_.width(), grid_.height(), top_.data(), observed_.data(), seeds_,
                          unseen_danger_.data(), flooded_, runs_);
}

bool BaselineScene::nextToUnseenDanger(const pcl::PointXYZ& p) const {
  const auto cell = grid_.cellOf(p.x, p.y);
  if (!cell) return false;
  for (int y = std::max(0, cell->iy - 1); y <= std::min(grid_.height() - 1, cell->iy + 1); ++y)
    for (int x = std::max(0, cell->ix - 1); x <= std::min(grid_.width() - 1, cell->ix + 1); ++x)
      if (unseen_danger_[static_cast<size_t>(y * grid_.width() + x)]) return true;
  return false;
}

bool BaselineScene::inRobotZone(const pcl::PointXYZ& p) const {
  const auto cell = grid_.cellOf(p.x, p.y);
  return cell && zones_.robot.at(grid_.index(*cell));
}

bool BaselineScene::inDanger(const pcl::PointXYZ& p) const {
  const auto cell = grid_.cellOf(p.x, p.y);
  return cell && zones_.danger.at(grid_.index(*cell));
}

bool BaselineScene::isChange(const pcl::PointXYZ& p) const {
  const auto cell = workspaceCell(p);
  return cell && (observed_[static_cast<size_t>(grid_.index(*cell))] || p.z >= upward_from_);
}

void BaselineScene::keepWide(const Cloud& cloud, std::vector<int>& indices) {
  wide_.assign(static_cast<size_t>(grid_.size()), 0);
  for (const int i : indices)
    wide_[static_cast<size_t>(cellIndex(cloud[static_cast<size_t>(i)]))] = 1;
  perception::keepWideChanges(wide_, grid_.width(), grid_.height(), wide_square_, scratch_);
  indices.erase(
      std::remove_if(indices.begin(), indices.end(),
                     [&](int i) {
                       return !wide_[static_cast<size_t>(cellIndex(cloud[static_cast<size_t>(i)]))];
                     }),
      indices.end());
}

int BaselineScene::cellIndex(const pcl::PointXYZ& p) const {
  const auto cell = grid_.cellOf(p.x, p.y);
  return cell ? grid_.index(*cell) : -1;
}

Cloud BaselineScene::backgroundPoints(Extent extent) {
  Cloud all, robot_frame, kept;
  for (const BenchFrame& frame : set_.background) {
    setPose(frame.robot);
    deprojector_.deproject(frame.depth, robot_frame);
    filterPoints(robot_frame, extent, kept);
    all += kept;
  }
  return all;
}

void zoneTest(const BaselineScene& scene, const Cloud& cloud, const std::vector<int>& indices,
              BaselineResult& r) {
  ++r.clusters;
  bool danger = false, unseen = false, robot_zone_only = true;
  for (const int i : indices) {
    const pcl::PointXYZ& p = cloud[static_cast<size_t>(i)];
    danger = danger || scene.inDanger(p);
    unseen = unseen || scene.nextToUnseenDanger(p);
    robot_zone_only = robot_zone_only && scene.inRobotZone(p);
  }
  if (danger) {
    ++r.danger_clusters;
  } else if (unseen && !robot_zone_only) {
    ++r.unseen_clusters;
  } else {
    return;
  }
  if (r.danger_clusters + r.unseen_clusters > 3) return;
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  float top = -INFINITY;
  for (const int i : indices) {
    sum += cloud[static_cast<size_t>(i)].getVector3fMap();
    top = std::max(top, cloud[static_cast<size_t>(i)].z);
  }
  const Eigen::Vector3f c = sum / static_cast<float>(indices.size());
  char buf[112];
  std::snprintf(buf, sizeof buf, " %s(%.2f, %.2f) n=%zu top=%.2f", danger ? "" : "unseen ", c.x(),
                c.y(), indices.size(), top);
  r.where += buf;
}

void euclideanClusters(const Cloud::Ptr& cloud, double tolerance, int min_size,
                       std::vector<pcl::PointIndices>& clusters) {
  clusters.clear();
  if (cloud->empty()) return;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(tolerance);
  ec.setMinClusterSize(min_size);
  ec.setMaxClusterSize(std::numeric_limits<int>::max());
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  ec.extract(clusters);
}

int minClusterVoxels(const perception::MonitorSetup& setup, double voxel) {
  const double cell = setup.grid.cell_size;
  return std::max(1, static_cast<int>(std::ceil(
                         setup.detection.min_cluster_size * cell * cell / (voxel * voxel) - 1e-9)));
}

}  // namespace cellguard::bench
