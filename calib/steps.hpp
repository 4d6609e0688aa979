#pragma once

// The calibrate steps as the command line and the wizard run them: files in, files and a
// printed report out. Each throws CalibrationError or config::ConfigError naming the input.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "calib/board.hpp"
#include "calib/charuco.hpp"
#include "calib/intrinsics.hpp"
#include "calib/robot_check.hpp"
#include "calib/table_check.hpp"
#include "geometry/camera.hpp"

namespace cellguard::calib {

/// The printed target as given on the command line: "9x6" (chessboard inner corners) or
/// "charuco:5x7" (ChArUco squares, with marker and dictionary).
struct BoardChoice {
  std::string size = "9x6";
  double square = 0.025;                   ///< [m]
  double marker = 0.03;                    ///< ChArUco marker side [m]
  std::string dictionary = "DICT_4X4_50";  ///< ChArUco dictionary
};

/// The chessboard of a choice; throws CalibrationError for a bad size, a ChArUco choice or a
/// square <= 0.
BoardSpec chessboardSpec(const BoardChoice& choice);
/// The ChArUco board of a choice; throws CalibrationError for anything but "charuco:SXxSY"
/// with 0 < marker < square and a known dictionary.
CharucoSpec charucoSpec(const BoardChoice& choice);

/// Camera intrinsics from an OpenCV or ROS YAML file, or a ViSP .xml file. Throws when the
/// file lacks the image size.
geometry::Intrinsics loadIntrinsics(const std::filesystem::path& path);

/// `out` with its stem extended by suffix: sibling("a/camera.yaml", "_ros.yaml") =
/// a/camera_ros.yaml.
std::filesystem::path sibling(const std::filesystem::path& out, const std::string& suffix);

struct IntrinsicsStep {
  std::string images, out;
  BoardChoice board;
  bool fix_aspect = false, zero_tangent = false, fix_k3 = false;
  double max_tilt = 75, max_edge = 5.0;
  /// Not empty: the camera's name in its cell, written into OUT (key `camera`) so that a cell
  /// refuses the file for another of its cameras.
  std::string camera_name;
};
/// Calibrates, prints the report and writes OUT, OUT_ros.yaml and OUT_coverage.png.
IntrinsicsResult runIntrinsicsStep(const IntrinsicsStep& step, std::ostream& log);

struct ExtrinsicsStep {
  std::string camera, poses, visp, touch, image, out, setup = "eye-to-hand", method = "park";
  BoardChoice board;
  int tag_id = -1;  ///< >= 0: an AprilTag 36h11 instead of the board
  double tag_size = 0.048;
  bool no_refine = false;
  /// Not empty: refine the intrinsics with the hand-eye transforms (HandEyeOptions::
  /// refine_intrinsics) and write them here (OpenCV, and _ros.yaml beside it).
  std::string refine_intrinsics;
  /// Not empty: the camera's name in its cell, written into OUT (key `camera`) so that a cell
  /// refuses the file for another of its cameras.
  std::string camera_name;
};
/// Hand-eye (poses or ViSP folder; camera from the folder's *camera.xml when camera is empty)
/// or touched board; prints the residuals and writes OUT.
void runExtrinsicsStep(const ExtrinsicsStep& step, std::ostream& log);

struct ProjectorStep {
  std::string camera, extrinsics, views, out, write_pattern, pattern = "9x6", size = "1920x1080";
  BoardChoice board;
  double pattern_square = 80;
  /// The table plane (robot frame, n·p + d = 0, n.z > 0), e.g. fitted to a depth frame; when
  /// set, no placement needs to lie flat on the table (ProjectorOptions::table_plane).
  std::optional<Eigen::Vector4d> table_plane;
};
/// Writes the pattern (when write_pattern is set) and, when views is set, calibrates from
/// views/board_<i>.png + pattern_<i>.png and writes OUT and OUT_pose.yaml.
void runProjectorStep(const ProjectorStep& step, std::ostream& log);

struct CheckStep {
  std::string camera, extrinsics, depth;
  std::string cell;  ///< cell config: the robot model, and the camera when not given
  /// The cell camera checked: its ranges, and its intrinsics and pose where `camera` or
  /// `extrinsics` is not given; empty: the cell's first camera.
  std::string camera_name;
  std::vector<double> joints;     ///< the robot's joint state in the depth frame [rad]; 6 or none
  std::vector<double> workspace;  ///< xmin ymin xmax ymax [m], or none
  TableCheckOptions table;
  RobotCheckOptions robot;  ///< min_z is set to table height + 2 cm unless finite already
};
/// Table check, and the robot-surface check when joints are given; prints each summary and
/// returns whether every check passed.
bool runCheckStep(const CheckStep& step, std::ostream& log);

}  // namespace cellguard::calib
