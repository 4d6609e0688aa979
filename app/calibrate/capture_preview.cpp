#include "app/calibrate/capture_preview.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "calib/coverage.hpp"

namespace cellguard::app::calibrate {
namespace {

const cv::Scalar kFound(0, 220, 0), kCaptured(255, 160, 0), kSparse(0, 0, 160),
    kText(255, 255, 255);

// The captured views' corners and the 3×3 regions that still need views (all nine before the
// first view).
struct Covered {
  std::vector<std::vector<Eigen::Vector2d>> corners;
  std::vector<std::string> sparse;
};

Covered covered(const BoardCapture& capture, int w, int h) {
  Covered c;
  for (const auto& v : capture.views()) c.corners.push_back(v.corners);
  if (c.corners.empty()) {
    c.sparse.assign(calib::regionNames().begin(), calib::regionNames().end());
  } else {
    c.sparse = calib::computeCoverage(c.corners, w, h).sparse_regions;
  }
  return c;
}

// Shades the regions that still need views, draws the grid and the captured corners.
void drawCoverage(cv::Mat& img, const Covered& c, double scale, int w, int h) {
  const auto& names = calib::regionNames();
  for (int r = 0; r < 9; ++r) {
    if (c.corners.empty() || std::find(c.sparse.begin(), c.sparse.end(),
                                       names[static_cast<size_t>(r)]) == c.sparse.end())
      continue;
    const cv::Rect box(static_cast<int>(r % 3 * w * scale / 3),
                       static_cast<int>(r / 3 * h * scale / 3), static_cast<int>(w * scale / 3),
                       static_cast<int>(h * scale / 3));
    cv::Mat roi = img(box & cv::Rect(0, 0, img.cols, img.rows));
    roi = 0.7 * roi + 0.3 * cv::Mat(roi.size(), roi.type(), kSparse);
  }
  for (int i = 1; i < 3; ++i) {
    cv::line(img, {static_cast<int>(i * w * scale / 3), 0},
             {static_cast<int>(i * w * scale / 3), static_cast<int>(h * scale)}, {90, 90, 90}, 1);
    cv::line(img, {0, static_cast<int>(i * h * scale / 3)},
             {static_cast<int>(w * scale), static_cast<int>(i * h * scale / 3)}, {90, 90, 90}, 1);
  }
  for (const auto& v : c.corners)
    for (const auto& p : v)
      cv::circle(img, cv::Point2d(p.x() * scale, p.y() * scale), 2, kCaptured, cv::FILLED,
                 cv::LINE_AA);
}

std::string missing(const Covered& c) {
  if (c.corners.empty()) return "every region";
  if (c.sparse.empty()) return "nothing (the whole image is covered)";
  std::string out;
  for (const auto& s : c.sparse) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

CapturePreview::CapturePreview(const std::string& spec) : period_(1.0) {
  if (spec == "window") {
    period_ = 0.1;
    if (!std::getenv("DISPLAY"))
      throw std::runtime_error("--preview window: no display ($DISPLAY is not set)");
    window_ = "cellguard calibrate wizard";
    cv::namedWindow(window_, cv::WINDOW_AUTOSIZE);
  } else if (spec.rfind("png:", 0) == 0 && spec.size() > 4) {
    dir_ = spec.substr(4);
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) throw std::runtime_error("--preview " + spec + ": cannot create the folder");
  } else {
    throw std::invalid_argument("--preview takes window or png:DIR, not '" + spec + "'");
  }
}

CapturePreview::~CapturePreview() {
  if (!window_.empty()) cv::destroyWindow(window_);
}

cv::Mat CapturePreview::render(const cv::Mat& picture, const BoardCapture& capture,
                               const std::string& status, int placements) const {
  const int w = picture.cols, h = picture.rows;
  const double scale = std::max(1.0, std::ceil(1000.0 / std::max(w, 1)));
  cv::Mat grey, img;
  cv::resize(picture, grey, cv::Size(), scale, scale, cv::INTER_NEAREST);
  cv::cvtColor(grey, img, cv::COLOR_GRAY2BGR);
  const Covered c = covered(capture, w, h);
  drawCoverage(img, c, scale, w, h);
  for (const auto& p : capture.lastCorners())
    cv::circle(img, cv::Point2d(p.x() * scale, p.y() * scale), 5, kFound, 2, cv::LINE_AA);
  cv::Mat strip(84, img.cols, CV_8UC3, cv::Scalar(30, 30, 30));
  char line[160];
  std::snprintf(line, sizeof line, "%zu views, %d projector placements   %s",
                capture.views().size(), placements, status.c_str());
  cv::putText(strip, line, {10, 32}, cv::FONT_HERSHEY_SIMPLEX, 0.8, kText, 2, cv::LINE_AA);
  cv::putText(strip, "still needs views: " + missing(c), {10, 68}, cv::FONT_HERSHEY_SIMPLEX, 0.7,
              kText, 1, cv::LINE_AA);
  cv::Mat out;
  cv::vconcat(img, strip, out);
  return out;
}

void CapturePreview::show(double time, const cv::Mat& picture, const BoardCapture& capture,
                          const std::string& status, int placements) {
  if (time - last_ < period_) return;
  last_ = time;
  const cv::Mat img = render(picture, capture, status, placements);
  if (!window_.empty()) {
    cv::imshow(window_, img);
    cv::waitKey(1);
    return;
  }
  char name[32];
  std::snprintf(name, sizeof name, "preview_%04d.png", written_++);
  cv::imwrite((std::filesystem::path(dir_) / name).string(), img);
}

}  // namespace cellguard::app::calibrate
