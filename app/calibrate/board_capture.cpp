#include "app/calibrate/board_capture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cellguard::app::calibrate {

namespace {

constexpr double kPi = 3.14159265358979323846;

double largestMotion(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  if (a.size() != b.size() || a.empty()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

bool jointsStill(const perception::RobotState& a, const perception::RobotState& b, double limit) {
  if (!a.valid || !b.valid) return !a.valid && !b.valid;  // unknown robot: the board decides
  for (size_t j = 0; j < a.q.size(); ++j) {
    if (std::abs(a.q[j] - b.q[j]) > limit) return false;
  }
  return true;
}

Eigen::Vector2d centre(const std::vector<Eigen::Vector2d>& c) {
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  for (const auto& p : c) s += p;
  return s / static_cast<double>(c.size());
}

// The board's image outline as the directions and lengths of its first row and column: a turn
// changes the directions, a tilt the ratio of their lengths.
struct Shape {
  double row_angle, column_angle, ratio;
};

Shape shapeOf(const std::vector<Eigen::Vector2d>& c, int cols, int rows) {
  const Eigen::Vector2d row = c[static_cast<size_t>(cols - 1)] - c[0];
  const Eigen::Vector2d column = c[static_cast<size_t>((rows - 1) * cols)] - c[0];
  return {std::atan2(row.y(), row.x()), std::atan2(column.y(), column.x()),
          row.norm() / std::max(column.norm(), 1e-9)};
}

double angleDiffDeg(double a, double b) {
  double d = std::fmod(std::abs(a - b), 2 * kPi);
  if (d > kPi) d = 2 * kPi - d;
  return d * 180.0 / kPi;
}

}  // namespace

int BoardCapture::similarView(const std::vector<Eigen::Vector2d>& corners) const {
  const int cols = options_.board.cols, rows = options_.board.rows;
  const Eigen::Vector2d c = centre(corners);
  const Shape s = shapeOf(corners, cols, rows);
  for (size_t k = 0; k < views_.size(); ++k) {
    const auto& v = views_[k].corners;
    if ((centre(v) - c).norm() >= options_.new_place_px) continue;
    const Shape t = shapeOf(v, cols, rows);
    // The tilt shows as a changed row-to-column length ratio (about 1 - cos(tilt)).
    const double tilt_deg =
        std::acos(std::clamp(std::min(s.ratio, t.ratio) / std::max(s.ratio, t.ratio), 0.0, 1.0)) *
        180.0 / kPi;
    if (angleDiffDeg(s.row_angle, t.row_angle) < options_.new_turn_deg &&
        angleDiffDeg(s.column_angle, t.column_angle) < options_.new_turn_deg &&
        tilt_deg < options_.new_turn_deg) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

std::optional<CapturedView> BoardCapture::offer(const cv::Mat& image, double time,
                                                const perception::RobotState& joints,
                                                std::string& status) {
  // A moving robot cannot give a view: no need to look for the board (detection is the costly
  // part of a frame).
  if (joints.valid && last_joints_.valid &&
      !jointsStill(joints, last_joints_, options_.still_rad)) {
    last_joints_ = joints;
    last_corners_.clear();
    still_since_ = -1.0;
    captured_this_stay_ = false;
    status = "robot moving";
    return std::nullopt;
  }
  const calib::Detection d = calib::detectChessboard(image, options_.board);
  const bool still = d.found && largestMotion(d.corners, last_corners_) <= options_.still_px &&
                     jointsStill(joints, last_joints_, options_.still_rad);
  last_corners_ = d.found ? d.corners : std::vector<Eigen::Vector2d>{};
  last_joints_ = joints;
  if (!d.found) {
    status = d.reason;
    still_since_ = -1.0;
    captured_this_stay_ = false;
    return std::nullopt;
  }
  if (!still) {
    still_since_ = time;
    captured_this_stay_ = false;
    status = "board moving";
    return std::nullopt;
  }
  if (still_since_ < 0.0) still_since_ = time;
  char buf[96];
  if (time - still_since_ < options_.still_time) {
    std::snprintf(buf, sizeof buf, "board still for %.1f s", time - still_since_);
    status = buf;
    return std::nullopt;
  }
  if (captured_this_stay_) {
    status = "captured; move the board";
    return std::nullopt;
  }
  if (const int k = similarView(d.corners); k >= 0) {
    std::snprintf(buf, sizeof buf, "like view %d: move or turn the board", k + 1);
    status = buf;
    return std::nullopt;
  }
  if (full()) {
    status = "enough views";
    return std::nullopt;
  }
  captured_this_stay_ = true;
  CapturedView v{image.clone(), d.corners, joints, time};
  views_.push_back(v);
  std::snprintf(buf, sizeof buf, "captured view %zu", views_.size());
  status = buf;
  return v;
}

cv::Mat amplitudePicture(const std::vector<std::uint16_t>& amplitude, int width, int height) {
  cv::Mat out(height, width, CV_8UC1, cv::Scalar(0));
  if (amplitude.size() != static_cast<size_t>(width) * height || amplitude.empty()) return out;
  std::vector<std::uint16_t> sorted = amplitude;
  const size_t k = sorted.size() * 995 / 1000;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
  const double top = std::max<double>(1.0, sorted[k]);
  const cv::Mat ir(height, width, CV_16UC1, const_cast<std::uint16_t*>(amplitude.data()));
  ir.convertTo(out, CV_8UC1, 255.0 / top);
  return out;
}

}  // namespace cellguard::app::calibrate
