#include "calib/board.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace cellguard::calib {

bool parseBoardSize(const std::string& text, BoardSpec& board) {
  int c = 0, r = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &c, &x, &r, &extra) != 3) return false;
  if ((x != 'x' && x != 'X') || c < 2 || r < 2) return false;
  board.cols = c;
  board.rows = r;
  return true;
}

std::vector<Eigen::Vector3d> boardPoints(const BoardSpec& board) {
  std::vector<Eigen::Vector3d> pts;
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.cols; ++c) pts.emplace_back(c * board.square, r * board.square, 0);
  return pts;
}

double laplacianVariance(const cv::Mat& image) {
  cv::Mat lap;
  cv::Laplacian(image, lap, CV_64F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(lap, mean, stddev);
  return stddev[0] * stddev[0];
}

int subpixHalfWindow(const std::vector<cv::Point2f>& corners, const cv::Size& pattern,
                     int largest) {
  // The neighbouring corners must stay well outside the search window, or the refinement is
  // drawn to them: boards seen small (a depth camera's IR image) need a small one. Boards seen
  // large keep `largest` (OpenCV's sample calibration is reproduced with its window of 11).
  double spacing = std::numeric_limits<double>::infinity();
  for (int r = 0; r < pattern.height; ++r) {
    for (int c = 0; c < pattern.width; ++c) {
      const cv::Point2f& p = corners[static_cast<size_t>(r * pattern.width + c)];
      if (c + 1 < pattern.width)
        spacing = std::min(spacing,
                           cv::norm(p - corners[static_cast<size_t>(r * pattern.width + c + 1)]));
      if (r + 1 < pattern.height)
        spacing = std::min(spacing,
                           cv::norm(p - corners[static_cast<size_t>((r + 1) * pattern.width + c)]));
    }
  }
  const int fit = static_cast<int>(std::floor(0.75 * spacing)) - 1;
  return std::clamp(fit, 2, std::max(2, largest));
}

namespace {

// Grey level at p (nearest pixel), or -1 outside the image.
double greyAt(const cv::Mat& grey, const cv::Point2f& p) {
  const int u = static_cast<int>(std::lround(p.x)), v = static_cast<int>(std::lround(p.y));
  if (u < 0 || v < 0 || u >= grey.cols || v >= grey.rows) return -1.0;
  return grey.at<std::uint8_t>(v, u);
}

}  // namespace

void orientCorners(const cv::Mat& grey, const cv::Size& pattern,
                   std::vector<cv::Point2f>& corners) {
  const int cols = pattern.width, rows = pattern.height;
  if (cols < 2 || rows < 2 || corners.size() != static_cast<size_t>(cols * rows)) return;
  const auto at = [&](int c, int r) { return corners[static_cast<size_t>(r * cols + c)]; };
  // A row-major order whose rows run against its columns' turn is the board seen from behind
  // (a mirror of the print): reverse each row, so that x along a row, y along a column and z
  // into the print form a right-handed frame, as solvePnP's board points assume.
  const cv::Point2f x = at(1, 0) - at(0, 0), y = at(0, 1) - at(0, 0);
  if (x.x * y.y - x.y * y.x < 0.0f) {
    for (int r = 0; r < rows; ++r) {
      std::reverse(corners.begin() + r * cols, corners.begin() + (r + 1) * cols);
    }
  }
  // Only boards whose two outer corner squares differ in colour can be told apart by 180°.
  if ((cols + rows) % 2 == 0 || grey.type() != CV_8UC1) return;
  // The centre of the outer square diagonally beyond corner (c, r), away from the board.
  const auto outer = [&](int c, int r, int dc, int dr) {
    const cv::Point2f p = at(c, r);
    return p - 0.5f * (at(c + dc, r) - p) - 0.5f * (at(c, r + dr) - p);
  };
  const double first = greyAt(grey, outer(0, 0, 1, 1));
  const double last = greyAt(grey, outer(cols - 1, rows - 1, -1, -1));
  if (first < 0.0 || last < 0.0 || first <= last) return;
  std::reverse(corners.begin(), corners.end());  // the board seen turned by 180 degrees
}

Detection detectChessboard(const cv::Mat& image, const BoardSpec& board,
                           const DetectOptions& options) {
  Detection d;
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  d.laplacian_variance = laplacianVariance(grey);
  const cv::Size pattern(board.cols, board.rows);
  std::vector<cv::Point2f> corners;
  const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
  if (!cv::findChessboardCorners(grey, pattern, corners, flags)) {
    char buf[160];
    if (d.laplacian_variance < options.min_laplacian_variance) {
      std::snprintf(buf, sizeof buf,
                    "no board found; image blurred or blank (variance of Laplacian %.1f < %.1f)",
                    d.laplacian_variance, options.min_laplacian_variance);
    } else {
      std::snprintf(buf, sizeof buf, "no %dx%d board found", board.cols, board.rows);
    }
    d.reason = buf;
    return d;
  }
  const int w = subpixHalfWindow(corners, pattern, options.subpix_half_window);
  cv::cornerSubPix(grey, corners, cv::Size(w, w), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
  d.edge_width_px = cv::estimateChessboardSharpness(grey, pattern, corners)[0];
  if (d.edge_width_px > options.max_edge_width_px) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "blurred (edge width %.2f px > %.2f px)", d.edge_width_px,
                  options.max_edge_width_px);
    d.reason = buf;
    return d;
  }
  orientCorners(grey, pattern, corners);
  for (const auto& p : corners) d.corners.emplace_back(p.x, p.y);
  d.found = true;
  return d;
}

}  // namespace cellguard::calib
