#pragma once

// What the baseline pipelines (PCL, OctoMap) share with cellguard, so that they answer the same
// question on the same data: the input cloud (with the monitor's mixed-pixel filter, as a
// time-of-flight driver's flying-pixel filter gives it), the workspace (the grid's area and
// height band), the robot's self-filter (perception::SelfFilter with the monitor's padding), the
// zones from the same joint reading, a background taken from the same empty-cell frames the
// monitor learns from, and cellguard's rules on its zone grid: which new points are changes
// (cells never seen while learning change only upwards; thin lines of changes are none) and which
// clusters halt (over Z_d, or running into the unseen part of Z_d).

#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/grid.hpp"
#include "geometry/robot_body.hpp"
#include "geometry/zones.hpp"
#include "perception/change_detection.hpp"
#include "perception/lap_timer.hpp"
#include "perception/self_filter.hpp"
#include "tests/bench/bench_frames.hpp"
#include "tests/support/deprojector.hpp"

namespace cellguard::bench {

using perception::Cloud;

using Lap = perception::LapTimer;

/// Which points a baseline feeds to its costly steps (VoxelGrid, change detection, ray casting):
///   kWholeFrame: every valid point that is not the robot, as the targets name the
///                plain pipelines (and as MoveIt's occupancy map takes a cloud); changes outside
///                the workspace are dropped after change detection, since no zone lies there;
///   kWorkspace:  only the points in the workspace box (a crop first): the stronger baseline,
///                bench names ending in "_cropped".
/// Both reach the same decisions: what lies outside the workspace never reaches a zone test.
enum class Extent { kWholeFrame, kWorkspace };

/// What a baseline concluded from one frame, with its step times.
struct BaselineResult {
  bool halt = false;
  int points = 0;           ///< points kept after the crop and the self-filter
  int voxels = 0;           ///< voxels of the frame (VoxelGrid output, or occupied OctoMap voxels)
  int changed = 0;          ///< voxels not in the background
  int clusters = 0;         ///< change clusters that passed the size filter
  int danger_clusters = 0;  ///< of which with a point over Z_d
  int unseen_clusters = 0;  ///< of which, not over Z_d, next to the unseen part of Z_d
  std::string where;        ///< the first halting clusters: "(x, y) n=.. top=.." [m]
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
  /// The valid points of `robot_frame` that are not the robot (dense): all of them or only those
  /// in the workspace box (`extent`); notes the cells that got one (seen this frame). The
  /// self-filter works on the grid, so points outside the workspace keep any robot points there
  /// (none in the reference cell, whose grid holds the arm's reach); no zone test sees them.
  void filterPoints(const Cloud& robot_frame, Extent extent, Cloud& out);
  /// After filterPoints: the unseen part of Z_d, as cellguard's rule has it: Z_d cells without
  /// a point, grown through unseen cells that the empty-cell frames did see. A hand there may
  /// reach into Z_d unseen.
  void findUnseenDanger();
  /// cellguard's thin-change rule on the zone grid: keeps the changes `cloud[indices]` whose
  /// cell lies in some k × k square of cells holding a change (k = min_change_width / cell
  /// size), so that lines of one or two cells along a depth edge are no change.
  void keepWide(const Cloud& cloud, std::vector<int>& indices);
  /// True when p lies over a cell of Z_d.
  bool inDanger(const pcl::PointXYZ& p) const;
  /// True when p's cell or one of its 8 neighbours is in the unseen part of Z_d.
  bool nextToUnseenDanger(const pcl::PointXYZ& p) const;
  /// True when p lies over a cell of Z_r.
  bool inRobotZone(const pcl::PointXYZ& p) const;
  /// The empty cell: every point of every background frame that filterPoints keeps for `extent`
  /// (mixed pixels dropped).
  Cloud backgroundPoints(Extent extent);
  /// Whether a point that is not background is a change: never outside the workspace; in a cell the
  /// empty-cell frames saw too rarely to model (under the resting robot, the floor in the table's
  /// shadow) only a point τ or more above the table is. cellguard models such a cell as the table
  /// surface, an upper bound, and lets it change only upwards; the mask is the learnt monitor's
  /// observed().
  bool isChange(const pcl::PointXYZ& p) const;

  const FrameSet& set() const { return set_; }
  const geometry::WorkspaceGrid& grid() const { return grid_; }
  const Eigen::Affine3f& robotFromCamera() const { return robot_from_camera_; }
  const Eigen::Vector3f& cameraOrigin() const { return camera_origin_; }
  /// The workspace box: the grid's area, from kBelowTableMargin below the table to max_height
  /// above it (what cellguard's rasteriser keeps).
  const Eigen::Vector3f& boxMin() const { return box_min_; }
  const Eigen::Vector3f& boxMax() const { return box_max_; }
  /// Where any valid point can lie: the cube about the camera whose half-edge is the farthest a
  /// point can be from it, max_range along the longest ray [m].
  const Eigen::Vector3f& rangeMin() const { return range_min_; }
  const Eigen::Vector3f& rangeMax() const { return range_max_; }

 private:
  /// p's cell when p lies in the workspace box (over the grid, within its height band).
  std::optional<geometry::Cell> workspaceCell(const pcl::PointXYZ& p) const;
  /// Index of p's grid cell; p must lie over the grid (every kept point does).
  int cellIndex(const pcl::PointXYZ& p) const;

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
  Eigen::Vector3f range_min_, range_max_;
  std::vector<std::uint8_t> observed_;  ///< per cell: seen in enough of the empty-cell frames
  float upward_from_ = 0.0f;            ///< table + τ: where an unobserved cell starts to change
  std::vector<float> top_;  ///< per cell: the highest kept point's z this frame [m], NaN = none
  std::vector<std::uint8_t> unseen_danger_;
  std::vector<int> seeds_, flooded_;  ///< scratch of findUnseenDanger
  std::vector<std::pair<int, int>> runs_;
  int wide_square_;
  std::vector<std::uint8_t> wide_, scratch_;
};

/// A baseline pipeline: driver cloud and joint reading in, HALT decision out.
class Baseline {
 public:
  virtual ~Baseline() = default;
  virtual BaselineResult process(const Cloud& driver_cloud,
                                 const perception::RobotState& robot) = 0;
  virtual const BaselineScene& scene() const = 0;
};

/// The zone test of one change cluster (points `indices` of `cloud`), cellguard's: counts it; it
/// halts when one of its points lies over Z_d, or when it is not wholly in Z_r and runs into the
/// unseen part of Z_d (findUnseenDanger); then it is counted as such and where it is is noted.
void zoneTest(const BaselineScene& scene, const Cloud& cloud, const std::vector<int>& indices,
              BaselineResult& r);

/// PCL's EuclideanClusterExtraction (kd-tree search) of `cloud`; clusters of at least min_size.
void euclideanClusters(const Cloud::Ptr& cloud, double tolerance, int min_size,
                       std::vector<pcl::PointIndices>& clusters);

/// Min cluster size for voxels of edge `voxel` [m], from cellguard's size in cells: the same
/// footprint area, rounded up.
int minClusterVoxels(const perception::MonitorSetup& setup, double voxel);

}  // namespace cellguard::bench
