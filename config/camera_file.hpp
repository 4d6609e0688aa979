#pragma once

#include <filesystem>
#include <string>

#include "geometry/camera.hpp"

namespace cellguard::config {

/// Camera intrinsics read from a calibration file.
struct CameraFile {
  geometry::Intrinsics intrinsics;
  bool has_image_size = false;  ///< false when the file gives no width/height (e.g. iai_kinect2)
  std::string format;           ///< "opencv" or "ros"
  /// The camera it calibrates, as its cell names it (key `camera`, which cellguard's calibration
  /// writes); empty: not recorded (files from other tools; a ROS file's `camera_name` is the
  /// driver's name and is not this).
  std::string camera;
};

/// Loads intrinsics from either layout, recognised by its keys:
/// - OpenCV FileStorage YAML: cameraMatrix / camera_matrix (!!opencv-matrix, 3×3) and
///   distortionCoefficients / distortion_coefficients (1×4, 1×5 or more; extra terms must be 0),
///   optionally image_width / image_height;
/// - ROS camera_info YAML: image_width, image_height, camera_matrix {rows, cols, data},
///   distortion_model plumb_bob (or rational_polynomial with zero extra terms) and
///   distortion_coefficients.
/// Throws ConfigError naming the file and key for a missing file, an unknown layout, a wrong
/// matrix size or unusable values.
CameraFile loadCameraFile(const std::filesystem::path& path);

/// Writes intrinsics as ROS camera_info YAML (the layout camera_calibration_parsers reads).
void saveCameraInfoRos(const std::filesystem::path& path, const geometry::Intrinsics& intrinsics,
                       const std::string& camera_name);
/// Writes intrinsics as OpenCV FileStorage YAML (camera_matrix, distortion_coefficients,
/// image_width, image_height, and `camera` when `camera` is not empty: the name of the camera in
/// its cell, so that a cell refuses the file for another of its cameras), readable by
/// cv::FileStorage and by loadCameraFile.
void saveCameraOpenCv(const std::filesystem::path& path, const geometry::Intrinsics& intrinsics,
                      const std::string& camera = "");

}  // namespace cellguard::config
