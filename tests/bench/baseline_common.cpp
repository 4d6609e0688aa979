#include "tests/bench/baseline_common.hpp"

#include <pcl/common/transforms.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "perception/monitor_config.hpp"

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
      deprojector_(camera_),
      filter_(grid_, perception::selfFilterPadding(set.setup.monitor.self_filter,
                                                   set.setup.monitor.fail_safe)),
      robot_from_camera_(set.setup.camera.T_robot_camera.cast<float>()),
      camera_origin_(camera_.origin().cast<float>()) {
  const geometry::GridConfig& g = grid_.config();
  box_min_ =
      Eigen::Vector3f(static_cast<float>(g.origin_x), static_cast<float>(g.origin_y),
                      static_cast<float>(set.setup.table_height - perception::kBelowTableMargin));
  box_max_ = Eigen::Vector3f(static_cast<float>(g.origin_x + g.width * g.cell_size),
                             static_cast<float>(g.origin_y + g.height * g.cell_size),
                             static_cast<float>(set.setup.table_height + set.setup.max_height));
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

void BaselineScene::cropAndFilter(const Cloud& robot_frame, Cloud& out) const {
  out.clear();
  out.reserve(robot_frame.size());
  for (const pcl::PointXYZ& p : robot_frame.points) {
    if (!std::isfinite(p.z) || p.z < box_min_.z() || p.z > box_max_.z()) continue;
    const auto cell = grid_.cellOf(p.x, p.y);
    if (!cell) continue;
    if (filter_.isRobot(grid_.index(*cell), p.getVector3fMap())) continue;
    out.push_back(p);
  }
}

bool BaselineScene::inDanger(const pcl::PointXYZ& p) const {
  const auto cell = grid_.cellOf(p.x, p.y);
  return cell && zones_.danger.at(grid_.index(*cell));
}

Cloud BaselineScene::backgroundPoints() {
  Cloud all, robot_frame, kept;
  std::vector<int> seen(static_cast<size_t>(grid_.size()), 0);
  std::vector<int> last(static_cast<size_t>(grid_.size()), -1);
  for (size_t f = 0; f < set_.background.size(); ++f) {
    const BenchFrame& frame = set_.background[f];
    setPose(frame.robot);
    deprojector_.deproject(frame.depth, robot_frame);
    cropAndFilter(robot_frame, kept);
    for (const pcl::PointXYZ& p : kept.points) {
      const size_t c = static_cast<size_t>(grid_.index(*grid_.cellOf(p.x, p.y)));
      if (last[c] != static_cast<int>(f)) ++seen[c];
      last[c] = static_cast<int>(f);
    }
    all += kept;
  }
  const double needed =
      set_.setup.monitor.background.min_valid_share * static_cast<double>(set_.background.size());
  const float table = static_cast<float>(set_.setup.table_height);
  const float tau = static_cast<float>(set_.setup.detection.change_threshold);
  for (int c = 0; c < grid_.size(); ++c) {
    if (seen[static_cast<size_t>(c)] >= needed) continue;
    const Eigen::Vector2d xy = grid_.center(grid_.cellAt(c));
    for (float z = table - 0.004f; z < table + tau; z += 0.005f)
      all.push_back(pcl::PointXYZ(static_cast<float>(xy.x()), static_cast<float>(xy.y()), z));
  }
  return all;
}

void zoneTest(const BaselineScene& scene, const Cloud& cloud, const std::vector<int>& indices,
              BaselineResult& r) {
  ++r.clusters;
  bool danger = false;
  for (const int i : indices) {
    if (!scene.inDanger(cloud[static_cast<size_t>(i)])) continue;
    danger = true;
    break;
  }
  if (!danger) return;
  if (++r.danger_clusters > 3) return;
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  float top = -INFINITY;
  for (const int i : indices) {
    sum += cloud[static_cast<size_t>(i)].getVector3fMap();
    top = std::max(top, cloud[static_cast<size_t>(i)].z);
  }
  const Eigen::Vector3f c = sum / static_cast<float>(indices.size());
  char buf[96];
  std::snprintf(buf, sizeof buf, " (%.2f, %.2f) n=%zu top=%.2f", c.x(), c.y(), indices.size(), top);
  r.where += buf;
}

int minClusterVoxels(const perception::MonitorSetup& setup, double voxel) {
  const double cell = setup.grid.cell_size;
  return std::max(1, static_cast<int>(std::ceil(
                         setup.detection.min_cluster_size * cell * cell / (voxel * voxel) - 1e-9)));
}

}  // namespace cellguard::bench
