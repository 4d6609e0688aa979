#include "app/calibrate/projected_pattern.hpp"

#include <algorithm>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "app/sim/projector_light.hpp"
#include "app/ui/projector/projector_sink.hpp"

namespace cellguard::app::calibrate {

PatternScreen::PatternScreen(std::unique_ptr<ui::projector::ProjectorOutput> output,
                             sim::ProjectorLight* sim, int width, int height)
    : output_(std::move(output)), sim_(sim), width_(width), height_(height) {}

PatternScreen::~PatternScreen() {
  if (output_) output_->close();
}

void PatternScreen::show(const cv::Mat& image) {
  if ((image.type() != CV_8UC1 && image.type() != CV_8UC3) || image.cols != width_ ||
      image.rows != height_) {
    throw std::invalid_argument("projector image is not " + std::to_string(width_) + "x" +
                                std::to_string(height_) + " 8-bit grey or BGR");
  }
  cv::Mat grey = image, bgr = image;
  if (image.type() == CV_8UC3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  if (image.type() == CV_8UC1) cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  if (sim_) {
    const cv::Mat c = grey.isContinuous() ? grey : grey.clone();
    sim_->show(width_, height_, std::vector<std::uint8_t>(c.datastart, c.dataend));
  }
  if (output_) {
    if (shown_ == 0) output_->open();
    ui::UiFrame frame;
    frame.frame = shown_;
    std::string detail;
    if (!output_->show(bgr, frame, detail)) throw std::runtime_error("projector: " + detail);
  }
  ++shown_;
}

void PatternScreen::showBlack() { show(cv::Mat(height_, width_, CV_8UC1, cv::Scalar(0))); }

cv::Mat projectedPicture(const std::vector<std::uint16_t>& dark,
                         const std::vector<std::uint16_t>& shown,
                         const std::vector<std::uint16_t>& inverse, int width, int height,
                         double min_light) {
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  if (dark.size() != n || shown.size() != n || inverse.size() != n)
    throw std::invalid_argument("projectedPicture: the three images must be width x height");
  cv::Mat out(height, width, CV_8UC1);
  for (size_t i = 0; i < n; ++i) {
    const double light = double(shown[i]) + double(inverse[i]) - 2.0 * double(dark[i]);
    const double ratio = light < min_light ? 0.0 : (double(shown[i]) - double(inverse[i])) / light;
    out.data[i] =
        static_cast<std::uint8_t>(std::lround(128.0 + 100.0 * std::clamp(ratio, -1.2, 1.2)));
  }
  return out;
}

bool patternOnPrint(const std::vector<Eigen::Vector2d>& board, const calib::BoardSpec& spec,
                    const std::vector<Eigen::Vector2d>& pattern) {
  if (board.size() != static_cast<size_t>(spec.cols * spec.rows) || pattern.empty()) return false;
  std::vector<cv::Point2f> plane, image;
  for (int j = 0; j < spec.rows; ++j) {
    for (int i = 0; i < spec.cols; ++i) {
      plane.emplace_back(static_cast<float>(i), static_cast<float>(j));
      const auto& p = board[static_cast<size_t>(j * spec.cols + i)];
      image.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
    }
  }
  const cv::Mat H = cv::findHomography(plane, image);
  if (H.empty()) return false;
  // The print's outline: one square beyond the outer inner corners, in square units.
  const std::vector<cv::Point2f> corners = {{-1.f, -1.f},
                                            {float(spec.cols), -1.f},
                                            {float(spec.cols), float(spec.rows)},
                                            {-1.f, float(spec.rows)}};
  std::vector<cv::Point2f> outline;
  cv::perspectiveTransform(corners, outline, H);
  for (const auto& p : pattern) {
    if (cv::pointPolygonTest(outline, cv::Point2f(float(p.x()), float(p.y())), false) < 0)
      return false;
  }
  return true;
}

}  // namespace cellguard::app::calibrate
