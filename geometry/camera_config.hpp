#pragma once

// A camera's configuration, plain data (cellguard_config_types): geometry/camera.hpp holds the
// camera model built from it.

#include <Eigen/Geometry>
#include <array>
#include <string>

namespace cellguard::geometry {

/// Pinhole intrinsics of a depth camera, with OpenCV's plumb-bob (Brown–Conrady) distortion.
struct Intrinsics {
  int width = 512;    ///< image width [px]
  int height = 424;   ///< image height [px]
  double fx = 366.0;  ///< focal length in x [px]
  double fy = 366.0;  ///< focal length in y [px]
  double cx = 256.0;  ///< principal point x [px]
  double cy = 212.0;  ///< principal point y [px]
  /// Distortion (k1, k2, p1, p2, k3), OpenCV order; all zero means an ideal pinhole.
  std::array<double, 5> distortion{};
};

/// Where a camera is and what it sees: intrinsics plus the pose T_robot_camera, which maps
/// camera coordinates (x right, y down, z forward along the optical axis) to the robot base frame.
struct CameraConfig {
  std::string name = "camera";  ///< label used in messages and events
  Intrinsics intrinsics;
  Eigen::Isometry3d T_robot_camera = Eigen::Isometry3d::Identity();  ///< metres, robot frame
  double min_range = 0.5;                                            ///< nearest valid depth [m]
  double max_range = 4.5;                                            ///< farthest valid depth [m]
  double rate_hz = 30.0;                                             ///< nominal frame rate [Hz]
};

}  // namespace cellguard::geometry
