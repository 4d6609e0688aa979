#pragma once

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calib/board.hpp"
#include "geometry/camera.hpp"

namespace cellguard::calib {

/// The chessboard the projector shows, in projector pixels.
struct ProjectorPattern {
  int width = 1920;       ///< projector image width [px]
  int height = 1080;      ///< projector image height [px]
  int cols = 9;           ///< inner corners along a row
  int rows = 6;           ///< inner corners along a column
  double square_px = 80;  ///< square side [projector px], rounded to whole pixels
  /// Projector pixel of the first inner corner; the pattern is centred when negative. Corners
  /// lie between pixels (OpenCV's convention: pixel centres at integers), so this is moved down
  /// to the nearest k + 0.5.
  Eigen::Vector2d first_corner_px{-1, -1};
};

/// Projector pixels of the pattern's inner corners in OpenCV's row-major order.
std::vector<Eigen::Vector2d> patternCorners(const ProjectorPattern& pattern);

/// The pattern image to show full screen on the projector (8-bit grey, white border).
cv::Mat drawPattern(const ProjectorPattern& pattern);

/// One placement of the printed board: the camera sees the printed board and, with the
/// projector showing the pattern, the projected corners on the same plane.
struct ProjectorView {
  std::string name;
  std::vector<Eigen::Vector2d> board_pixels;    ///< printed board corners in the camera [px]
  std::vector<Eigen::Vector2d> pattern_pixels;  ///< projected pattern corners in the camera [px]
  /// Where those corners are in the projector's image [px] when this placement's pattern was
  /// shown somewhere else than ProjectorOptions::pattern puts it (aimed at the board); empty:
  /// patternCorners(options.pattern).
  std::vector<Eigen::Vector2d> projector_pixels;
};

/// Options of the projector calibration.
struct ProjectorOptions {
  BoardSpec board;           ///< the printed board
  ProjectorPattern pattern;  ///< what the projector shows
  bool distortion = false;   ///< estimate k1, k2 (projectors rarely need it)
  size_t table_view = 0;     ///< the view whose board lies flat on the table
  /// The table plane n·p + d = 0 in the robot frame (n.z > 0), e.g. fitted to a depth frame;
  /// when given, the homography is for it and no view needs to lie flat on the table.
  std::optional<Eigen::Vector4d> table_plane;
};

/// A projector calibrated as an inverse camera.
struct ProjectorResult {
  geometry::Intrinsics intrinsics;  ///< of the projector, width × height of the pattern image
  Eigen::Isometry3d T_robot_projector = Eigen::Isometry3d::Identity();  ///< [m]
  /// Homography from robot (x, y) on the table plane [m] to projector pixels (no distortion).
  Eigen::Matrix3d H_projector_table = Eigen::Matrix3d::Identity();
  Eigen::Vector4d table_plane = Eigen::Vector4d(0, 0, 1, 0);  ///< n·p + d = 0, robot frame
  double rms_px = 0;                ///< projector reprojection RMS over all views [px]
  std::vector<double> view_rms_px;  ///< per view [px]
};

/// Inverse camera calibration: each printed board gives its plane (PnP with the calibrated
/// camera), the projected corners seen by the camera are intersected with that plane, and the
/// projector is calibrated as a camera from (3-D points, pattern pixels). Needs >= 3 placements
/// with differently tilted planes. Throws CalibrationError naming a view with missing or
/// miscounted corners, or when there are too few views.
ProjectorResult calibrateProjector(const std::vector<ProjectorView>& views,
                                   const geometry::Intrinsics& camera,
                                   const Eigen::Isometry3d& T_robot_camera,
                                   const ProjectorOptions& options);

/// Projector pixel of a table point (robot x, y [m]) through the homography.
Eigen::Vector2d tableToProjector(const Eigen::Matrix3d& H, const Eigen::Vector2d& xy);

}  // namespace cellguard::calib
