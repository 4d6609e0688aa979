#pragma once

// What the baseline pipelines (PCL, OctoMap) share with cellguard, so that they answer the same
// question on the same data: the workspace (the grid's area and height band), the robot's
// self-filter (perception::SelfFilter with the monitor's padding), the zones from the same
// joint reading, and a background taken from the same empty-cell frames the monitor learns from.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "geometry/grid.hpp"
#include "geometry/robot_body.hpp"
#include "geometry/zones.hpp"
#include "perception/deprojection.hpp"
#include "perception/lap_timer.hpp"
#include "perception/self_filter.hpp"
#include "tests/bench/bench_frames.hpp"

namespace cellguard::bench {

using perception::Cloud;

using Lap = perception::LapTimer;

/// What a baseline concluded from one frame, with its step times.
struct BaselineResult {
  bool halt = false;
  int points = 0;           ///< points kept after the crop and the self-filter
  int voxels = 0;           ///< voxels of the frame (VoxelGrid output, or occupied OctoMap voxels)
  int changed = 0;          ///< voxels not in the background
  int clusters = 0;         ///< change clusters that passed the size filter
  int danger_clusters = 0;  ///< of which with a point over Z_d
  std::string where;        ///< the first danger clusters: "(x, y) n=.. top=.." [m]
  std::vector<std::pair<const char*, double>> steps_us;
};

/// The shared part of every baseline for one frame set.
class BaselineScene {
 public:
  explicit BaselineScene(const FrameSet& set);

  /// The organized camera-frame cloud a camera driver publishes (metres, NaN = no depth): the
  /// baselines' input, made outside the timed part.
  void driverCloud(const perception::DepthFrame& frame, Cloud& out) const;
  /// Body, zones and self-filter for a joint reading (as the monitor: Z_r, Z_d from the body).
  void setPose(const perception::RobotState& robot);
  /// The points of `robot_frame` inside the workspace that are not the robot (dense).
  void cropAndFilter(const Cloud& robot_frame, Cloud& out) const;
  /// True when p lies over a cell of Z_d.
  bool inDanger(const pcl::PointXYZ& p) const;
  /// The empty cell: every kept point of every background frame, plus, in each cell those frames
  /// saw too rarely (under the resting robot), a column of points from 4 mm (about 2σ of the
  /// depth noise) below the table to just under τ above it, every 5 mm. cellguard models such a
  /// cell as the table and lets it change only at τ or more above it; this is the same rule.
  Cloud backgroundPoints();

  const FrameSet& set() const { return set_; }
  const geometry::WorkspaceGrid& grid() const { return grid_; }
  const Eigen::Affine3f& robotFromCamera() const { return robot_from_camera_; }
  const Eigen::Vector3f& cameraOrigin() const { return camera_origin_; }
  /// The workspace box: the grid's area, from kBelowTableMargin below the table to max_height
  /// above it (what cellguard's rasteriser keeps).
  const Eigen::Vector3f& boxMin() const { return box_min_; }
  const Eigen::Vector3f& boxMax() const { return box_max_; }

 private:
  const FrameSet& set_;
  geometry::PinholeCamera camera_;
  geometry::WorkspaceGrid grid_;
  geometry::RobotModel robot_;
  perception::Deprojector deprojector_;
  perception::SelfFilter filter_;
  geometry::Zones zones_;
  Eigen::Affine3f robot_from_camera_;
  Eigen::Vector3f camera_origin_;
  Eigen::Vector3f box_min_;
  Eigen::Vector3f box_max_;
};

/// A baseline pipeline: driver cloud and joint reading in, HALT decision out.
class Baseline {
 public:
  virtual ~Baseline() = default;
  virtual BaselineResult process(const Cloud& driver_cloud,
                                 const perception::RobotState& robot) = 0;
  virtual const BaselineScene& scene() const = 0;
};

/// The zone test of one change cluster (points `indices` of `cloud`): counts it, and when one of
/// its points lies over Z_d, counts it as a danger cluster and notes where it is.
void zoneTest(const BaselineScene& scene, const Cloud& cloud, const std::vector<int>& indices,
              BaselineResult& r);

/// Min cluster size for voxels of edge `voxel` [m], from cellguard's size in cells: the same
/// footprint area, rounded up.
int minClusterVoxels(const perception::MonitorSetup& setup, double voxel);

}  // namespace cellguard::bench
