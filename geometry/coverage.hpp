#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "geometry/camera_config.hpp"
#include "geometry/grid.hpp"
#include "geometry/mask.hpp"
#include "geometry/robot_body.hpp"

namespace cellguard::geometry {

/// Which cameras see which workspace cells, alone and fused, with and without the robot in the
/// way. Every mask has the grid's size; cells are the grid's (index = iy * width + ix). A cell's
/// surface point is its centre at the surface height given to computeCoverage.
struct CoverageResult {
  /// seen[k]: camera k sees the cell's surface point when nothing is in the way: it projects
  /// inside the image (within the image's undistorted field of view) at a depth (camera z) in
  /// [min_range, max_range].
  std::vector<Mask> seen;
  /// shadowed[k]: seen[k], and at one or more of the poses the segment from camera k's centre
  /// to the surface point passes through the robot (a link capsule or the carried object).
  std::vector<Mask> shadowed;
  Mask seen_any;  ///< some camera sees the cell (the union of seen)
  Mask seen_all;  ///< every camera sees it (the intersection of seen)
  /// seen_any, and at one or more poses every camera that sees the cell has the robot in the
  /// way at that same pose: the fused view has no surface for it then.
  Mask fused_shadowed;
  Mask never_seen;  ///< no camera sees it, even without the robot
  int poses = 0;    ///< number of robot bodies tested
};

/// seen[k] of CoverageResult for one camera: cells whose surface point at height surface_z [m]
/// lies in the camera's view and depth range. Throws std::invalid_argument for unusable
/// intrinsics (geometry::validate).
Mask visibleCells(const WorkspaceGrid& grid, const CameraConfig& camera, double surface_z);

/// Cells whose surface point at height surface_z [m] the body hides from a point camera at
/// `camera_center` (robot frame, m): the segment from the centre to the point passes through a
/// capsule or the carried object. Each capsule is tested only over the cells of its shadow's
/// bounding box on the surface plane (the whole grid when the camera is not above it). Parts of
/// the body below the surface hide nothing.
Mask shadowCells(const WorkspaceGrid& grid, const Eigen::Vector3d& camera_center,
                 const RobotBody& body, double surface_z);

/// The coverage of the cameras over the grid's surface at height surface_z [m] (the table plane)
/// with the robot at each of `bodies` (e.g. RobotModel::bodyAt of sampled poses; empty: no
/// robot). Throws std::invalid_argument for no camera or unusable intrinsics.
CoverageResult computeCoverage(const WorkspaceGrid& grid, const std::vector<CameraConfig>& cameras,
                               const std::vector<RobotBody>& bodies, double surface_z);

/// Shares [0, 1] of the cells of a region (a mask of the grid's size) in each class.
struct CoverageShares {
  int cells = 0;                 ///< cells in the region
  std::vector<double> seen;      ///< per camera
  std::vector<double> shadowed;  ///< per camera: robot-shadowed at some pose for that camera
  double seen_any = 0.0;         ///< fused view
  double seen_all = 0.0;         ///< every camera
  double fused_shadowed = 0.0;   ///< robot-shadowed at some pose in the fused view
  double never_seen = 0.0;       ///< no camera
};

/// The shares of `region`'s cells. An empty region gives zero shares. Throws
/// std::invalid_argument when the region's size is not the result's.
CoverageShares coverageShares(const CoverageResult& result, const Mask& region);

}  // namespace cellguard::geometry
