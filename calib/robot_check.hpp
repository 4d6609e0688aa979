#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "geometry/camera.hpp"
#include "geometry/robot_body.hpp"

namespace cellguard::calib {

/// What "the robot's depth points lie on its model" means.
struct RobotCheckOptions {
  double near_distance = 0.05;  ///< depth points within this of the body count [m]
  /// Points below this robot z are dropped (the table around the base) [m].
  double min_z = -std::numeric_limits<double>::infinity();
  int stride = 1;             ///< use every stride-th pixel in each direction
  int min_points = 200;       ///< fewer supporting points is a FAIL
  double max_median = 0.015;  ///< PASS needs median |signed distance| <= this [m]
  /// PASS needs the translation that best fits the points onto the body to be <= this [m]: it
  /// catches a shift along a link axis, which barely changes the distances.
  double max_offset = 0.015;
};

/// How far the depth points near the robot are from its capsule body.
struct RobotCheckResult {
  bool pass = false;
  int points = 0;            ///< depth points within near_distance of the body (and above min_z)
  double median_m = 0;       ///< median |signed distance| of those points [m]
  double p95_m = 0;          ///< 95th percentile [m]
  double mean_signed_m = 0;  ///< mean signed distance (> 0: the points lie outside the model) [m]
  /// Least-squares translation moving the points onto the body (robot frame) [m]: how far the
  /// camera position appears to be off.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::string summary;  ///< one line with the figures, the limit and PASS/FAIL
};

/// The depth points near a body: every stride-th valid pixel deprojected into the robot frame
/// with `camera`, kept when it lies above options.min_z and within options.near_distance of
/// `body`'s surface. `distance` holds each point's signed distance to the body [m].
struct RobotSurfacePoints {
  std::vector<Eigen::Vector3d> points;  ///< robot frame [m]
  std::vector<double> distance;         ///< signed distance of points[i] (> 0: outside) [m]
};

/// The points checkRobotSurface judges (same selection). Throws std::invalid_argument when
/// depth_mm's size does not match the camera.
RobotSurfacePoints robotSurfacePoints(const std::vector<uint16_t>& depth_mm,
                                      const geometry::CameraConfig& camera,
                                      const geometry::RobotBody& body,
                                      const RobotCheckOptions& options = {});

/// Deprojects every stride-th valid depth pixel into the robot frame with `camera` and
/// compares the points near `body` (the robot at its known joint state) with its surface.
/// The capsules are a coarse model, so the median, not the maximum, is judged, together with
/// the best-fit translation of the points onto the body. depth_mm is
/// row-major width × height of the camera, 0 = no measurement. Throws std::invalid_argument
/// when its size does not match the camera (a caller's error).
RobotCheckResult checkRobotSurface(const std::vector<uint16_t>& depth_mm,
                                   const geometry::CameraConfig& camera,
                                   const geometry::RobotBody& body,
                                   const RobotCheckOptions& options = {});

}  // namespace cellguard::calib
