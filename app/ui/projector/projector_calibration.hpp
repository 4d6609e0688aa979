#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>

#include "app/ui/registration_markers.hpp"
#include "calib/projector.hpp"
#include "geometry/camera.hpp"

namespace cellguard::config {
struct CellConfig;
}

namespace cellguard::ui::projector {

/// A calibrated projector as the projected UI uses it: an inverse camera (intrinsics, pose) and
/// the homography from table (x, y) to projector pixels. Immutable after construction; the
/// project calls are const and may be called from any thread.
class ProjectorModel {
 public:
  /// Throws std::invalid_argument when the intrinsics are unusable (geometry::validate).
  explicit ProjectorModel(const calib::ProjectorResult& calibration);

  const calib::ProjectorResult& calibration() const { return calibration_; }
  int width() const { return calibration_.intrinsics.width; }
  int height() const { return calibration_.intrinsics.height; }

  /// Projector pixel of a point on the table plane, robot (x, y) [m], through the homography.
  Eigen::Vector2d table(const Eigen::Vector2d& xy) const;
  /// Projector pixel of any robot-frame point [m] (a point at a height) through the full
  /// projection (intrinsics with distortion, T_robot_projector); nullopt behind the projector.
  std::optional<Eigen::Vector2d> point(const Eigen::Vector3d& p_robot) const;
  /// Local scale of the homography at a table point: projector pixels per metre along the
  /// direction in which the table is most compressed (the smaller singular value).
  double minPixelsPerMetre(const Eigen::Vector2d& xy) const;

 private:
  calib::ProjectorResult calibration_;
  Eigen::Isometry3d T_projector_robot_;
};

/// The homography robot (x, y) on the horizontal plane z = table_height -> projector pixels of an
/// undistorted projector with `intrinsics` at `T_robot_projector` (normalised so H(2, 2) = 1).
Eigen::Matrix3d tableHomography(const geometry::Intrinsics& intrinsics,
                                const Eigen::Isometry3d& T_robot_projector, double table_height);

/// The image size and table homography of a calibration, as ui::registrationMarkers takes them.
ProjectorImage projectorImage(const calib::ProjectorResult& calibration);

/// Loads what `cellguard calibrate projector --out FILE` writes: FILE (the projector's intrinsics,
/// OpenCV YAML, with image_width / image_height) and its sibling FILE-stem + "_pose.yaml"
/// (T_robot_projector and H_projector_table). Strict: a missing file, a missing image size, a
/// missing T_robot_projector or H_projector_table key or an unknown key is a config::ConfigError
/// naming the file and the key. With `cell`, also checkProjectorForCell on the same files.
calib::ProjectorResult loadProjectorCalibration(const std::filesystem::path& file,
                                                const config::CellConfig* cell = nullptr);

/// Refuses a projector calibration made for another cell. The pose file beside `file` names the
/// camera whose extrinsics put the projector in the robot frame (key `camera`) and the table
/// plane its homography maps (key `table_plane`). A camera the cell does not have, or a plane
/// whose height at the grid's centre differs from the cell's table_height by more than 1 cm or
/// that is tilted by more than 0.5° (the limits `cellguard calibrate check` passes a table
/// with), is a config::ConfigError naming the pose file, the key and both values. A file
/// without these keys (a nominal or another tool's calibration) is taken. Also every error of
/// loadProjectorCalibration.
void checkProjectorForCell(const std::filesystem::path& file, const config::CellConfig& cell);

/// The pose file that belongs to an intrinsics file: "dir/projector.yaml" ->
/// "dir/projector_pose.yaml".
std::filesystem::path projectorPoseFile(const std::filesystem::path& file);

/// Writes a calibration in the layout loadProjectorCalibration reads (tests, synthetic cells).
/// Throws config::ConfigError when a file cannot be written.
void saveProjectorCalibration(const std::filesystem::path& file,
                              const calib::ProjectorResult& calibration);

}  // namespace cellguard::ui::projector
