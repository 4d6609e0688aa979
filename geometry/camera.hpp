#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "geometry/camera_config.hpp"

namespace cellguard::geometry {

/// Checks that intrinsics are usable; returns an empty string when they are, else the reason.
std::string validate(const Intrinsics& intrinsics);

/// A calibrated depth camera (eq. 1 and 2 of the paper). Depth is the z coordinate along the
/// optical axis in metres, as depth cameras report it (not the distance along the ray).
class PinholeCamera {
 public:
  /// Precomputes one undistorted ray per pixel. Throws std::invalid_argument when
  /// validate(config.intrinsics) reports a problem.
  explicit PinholeCamera(const CameraConfig& config);

  const CameraConfig& config() const { return config_; }
  int width() const { return config_.intrinsics.width; }
  int height() const { return config_.intrinsics.height; }

  /// Robot-frame point of pixel (u, v) (pixel centres at integers) seen at depth z [m].
  /// Applies the inverse distortion exactly as the precomputed rays do.
  Eigen::Vector3d deproject(double u, double v, double depth_m) const;

  /// Pixel (u, v) of a robot-frame point, with distortion applied. nullopt when the point is
  /// not in front of the camera (z <= 0 in the camera frame). The pixel may lie outside the image.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_robot) const;

  /// Fast path: pixel index i = v * width + u maps to robot-frame point origin() + z * ray(i).
  /// The rays are the undistorted camera rays with z = 1, rotated into the robot frame.
  const std::vector<Eigen::Vector3f>& robotRays() const { return robot_rays_; }
  /// Camera centre in the robot frame [m].
  const Eigen::Vector3d& origin() const { return origin_; }

  /// Undistorts a pixel to normalised image coordinates (x/z, y/z) in the camera frame.
  Eigen::Vector2d undistort(double u, double v) const;

 private:
  CameraConfig config_;
  Eigen::Vector3d origin_;
  std::vector<Eigen::Vector3f> robot_rays_;
};

}  // namespace cellguard::geometry
