#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>

namespace cellguard::config {

/// How a calibrated transform was obtained and how well it fits; negative figures are unknown.
struct ExtrinsicsMetadata {
  std::string method;               ///< e.g. "eye_to_hand park + refinement", "touch points"
  int views = 0;                    ///< number of views or poses used
  double rms_reprojection_px = -1;  ///< RMS reprojection error over all views [px]
  double max_residual_mm = -1;      ///< worst per-pose translation disagreement [mm]
  double max_residual_deg = -1;     ///< worst per-pose rotation disagreement [deg]
  /// The camera it calibrates, as its cell names it (key `camera`); empty: not recorded (files
  /// from other tools). A cell refuses a file that names another of its cameras.
  std::string camera;
};

/// A rigid transform with its metadata, as stored in an extrinsics file.
struct ExtrinsicsFile {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  ///< metres
  ExtrinsicsMetadata metadata;
  /// Optional 3×3 homography (key H_projector_table) from table-plane robot (x, y) [m] to
  /// projector pixels, written by the projector calibration.
  std::optional<Eigen::Matrix3d> table_homography;
  /// Optional table plane (key table_plane, 1×4: n·p + d = 0 in the robot frame [m], n.z > 0)
  /// that table_homography maps, written with it by the projector calibration.
  std::optional<Eigen::Vector4d> table_plane;
};

/// Loads the transform stored under `key` (default T_robot_camera, which maps camera coordinates
/// to robot coordinates) from an OpenCV FileStorage YAML file: a 4×4 !!opencv-matrix whose
/// upper-left block is a rotation (orthonormal to 1e-6, det +1) and whose last row is 0 0 0 1.
/// Unknown keys are errors. Throws ConfigError naming the file, key and line.
ExtrinsicsFile loadExtrinsicsFile(const std::filesystem::path& path,
                                  const std::string& key = "T_robot_camera");

/// Shorthand for loadExtrinsicsFile(path).transform: the one call a cell config needs.
Eigen::Isometry3d loadExtrinsics(const std::filesystem::path& path);

/// Writes `transform` under `key` with the metadata (and the homography when given) as OpenCV
/// FileStorage YAML, readable by cv::FileStorage and by loadExtrinsicsFile. Throws ConfigError
/// when the file cannot be written.
void saveExtrinsics(const std::filesystem::path& path, const Eigen::Isometry3d& transform,
                    const ExtrinsicsMetadata& metadata, const std::string& key = "T_robot_camera",
                    const std::optional<Eigen::Matrix3d>& table_homography = std::nullopt,
                    const std::optional<Eigen::Vector4d>& table_plane = std::nullopt);

}  // namespace cellguard::config
