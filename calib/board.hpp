#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <string>
#include <vector>

namespace cellguard::calib {

/// A chessboard target, counted in inner corners (OpenCV's pattern size).
struct BoardSpec {
  int cols = 9;           ///< inner corners along a row (board x)
  int rows = 6;           ///< inner corners along a column (board y)
  double square = 0.025;  ///< side of one square [m]
};

/// Parses "9x6" (inner corners, cols x rows). Returns false for anything else.
bool parseBoardSize(const std::string& text, BoardSpec& board);

/// Inner corners in the board frame (origin at the first corner, x along a row, z = 0) [m],
/// in OpenCV's row-major order.
std::vector<Eigen::Vector3d> boardPoints(const BoardSpec& board);

/// When a view is usable.
struct DetectOptions {
  /// Largest sub-pixel refinement half-window [px]; the search window is (2w+1)² as in
  /// cornerSubPix. A board seen small gets a smaller one (subpixHalfWindow).
  int subpix_half_window = 11;
  /// Largest acceptable black-to-white edge width (cv::estimateChessboardSharpness) [px];
  /// larger means blurred.
  double max_edge_width_px = 5.0;
  /// Below this variance of the Laplacian a view that shows no board is reported as blurred.
  double min_laplacian_variance = 20.0;
};

/// Corners of one view, or why the view cannot be used.
struct Detection {
  bool found = false;
  std::string reason;                    ///< empty when found, else e.g. "no board found"
  std::vector<Eigen::Vector2d> corners;  ///< image pixels (pixel centres at integers)
  double edge_width_px = 0;              ///< sharpness figure of a found board
  double laplacian_variance = 0;         ///< global sharpness of the image
};

/// Finds the board in an 8-bit grey or BGR image, refines the corners to sub-pixel accuracy
/// and rejects a blurred view with the figure that failed. Never throws for image content.
/// Corners come in OpenCV's row-major order, put in one orientation (orientCorners): every view
/// of a board with cols + rows odd then has the same board frame, as hand-eye calibration needs.
Detection detectChessboard(const cv::Mat& image, const BoardSpec& board,
                           const DetectOptions& options = {});

/// The refinement half-window for corners found `corners` (pattern order): `largest`, or less so
/// that the neighbouring corners stay well outside the window (three quarters of the smallest
/// corner spacing, less one pixel), at least 2.
int subpixHalfWindow(const std::vector<cv::Point2f>& corners, const cv::Size& pattern, int largest);

/// Puts found corners in one order for every view of a board. OpenCV may return them mirrored
/// (rows running against the columns' turn, as if the print were seen from behind) or turned
/// by 180°. This reverses each row of a mirrored order, so that the board frame (x along a row,
/// y down the columns, z into the print) is right-handed in the image; then, on a board with
/// cols + rows odd, whose outer squares at the first and the last corner differ in colour, it
/// reverses the whole order when the first one's is the lighter, so that corner 0 always lies
/// beside the dark one. A board with cols + rows even keeps the 180° ambiguity.
void orientCorners(const cv::Mat& grey, const cv::Size& pattern, std::vector<cv::Point2f>& corners);

/// Variance of the Laplacian of an 8-bit image, a global sharpness figure [grey levels²].
double laplacianVariance(const cv::Mat& image);

}  // namespace cellguard::calib
