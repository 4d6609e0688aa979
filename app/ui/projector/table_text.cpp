#include "app/ui/projector/table_text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace cellguard::ui::projector {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kBaseScale = 1;  // the patch is drawn at scale 1 and then sized by the warp
constexpr int kThickness = 2;

struct Glyphs {
  cv::Size size;
  int baseline = 0;
};

Glyphs measure(const std::string& text, double scale) {
  Glyphs g;
  g.size = cv::getTextSize(text, kFont, scale, kThickness, &g.baseline);
  return g;
}

// A projector adds light: each pixel becomes max(pixel, colour * coverage).
void addLight(cv::Mat& target, const cv::Mat& alpha, const cv::Scalar& colour) {
  for (int r = 0; r < alpha.rows; ++r) {
    const std::uint8_t* a = alpha.ptr<std::uint8_t>(r);
    cv::Vec3b* t = target.ptr<cv::Vec3b>(r);
    for (int c = 0; c < alpha.cols; ++c) {
      if (!a[c]) continue;
      for (int k = 0; k < 3; ++k)
        t[c][k] = std::max(t[c][k], cv::saturate_cast<std::uint8_t>(colour[k] * a[c] / 255.0));
    }
  }
}

}  // namespace

Eigen::Vector2d textBox(const std::string& text, double letter_height) {
  const Glyphs g = measure(text, kBaseScale);
  // The box holds the letters plus a descender and a small margin on each side.
  const double h = g.size.height + g.baseline + 2 * kThickness;
  const double w = g.size.width + 2 * kThickness;
  return {letter_height * w / g.size.height, letter_height * h / g.size.height};
}

double drawTableText(cv::Mat& image, const ProjectorModel& model, const std::string& text,
                     const TextPlacement& p, const cv::Scalar& colour) {
  if (text.empty()) return 0;
  const Eigen::Vector2d box = textBox(text, p.height);
  const Eigen::Vector2d right = p.right.normalized();
  const Eigen::Vector2d up(-right.y(), right.x());
  // Patch corners top-left, top-right, bottom-right, bottom-left, on the table.
  std::array<cv::Point2f, 4> dst;
  const std::array<Eigen::Vector2d, 4> sign = {Eigen::Vector2d(-1, 1), Eigen::Vector2d(1, 1),
                                               Eigen::Vector2d(1, -1), Eigen::Vector2d(-1, -1)};
  for (size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d xy =
        p.centre.head<2>() + 0.5 * (sign[i].x() * box.x() * right + sign[i].y() * box.y() * up);
    Eigen::Vector2d px;
    if (p.on_table) {
      px = model.table(xy);
    } else {
      const auto q = model.point(Eigen::Vector3d(xy.x(), xy.y(), p.centre.z()));
      if (!q) return 0;
      px = *q;
    }
    dst[i] = cv::Point2f(float(px.x()), float(px.y()));
  }
  const cv::Rect bounds = cv::boundingRect(std::vector<cv::Point2f>(dst.begin(), dst.end()));
  const cv::Rect roi = bounds & cv::Rect(0, 0, image.cols, image.rows);
  if (roi.area() == 0) return 0;
  // Draw the glyphs at about the size they get on the projector (at least the base size), so
  // the warp neither blurs nor aliases them much.
  const double target_h = std::max(8.0, double(bounds.height + bounds.width) / 2.0);
  const Glyphs base = measure(text, kBaseScale);
  const double scale = std::clamp(target_h / (base.size.height + base.baseline) * 0.5, 0.4, 6.0);
  const Glyphs g = measure(text, scale);
  const int pad = int(std::ceil(kThickness * scale));
  cv::Mat patch(g.size.height + g.baseline + 2 * pad, g.size.width + 2 * pad, CV_8U, cv::Scalar(0));
  cv::putText(patch, text, cv::Point(pad, pad + g.size.height), kFont, scale, cv::Scalar(255),
              std::max(1, int(std::lround(kThickness * scale))), cv::LINE_AA);
  const std::array<cv::Point2f, 4> src = {cv::Point2f(0, 0), cv::Point2f(float(patch.cols), 0),
                                          cv::Point2f(float(patch.cols), float(patch.rows)),
                                          cv::Point2f(0, float(patch.rows))};
  std::array<cv::Point2f, 4> local = dst;
  for (auto& q : local) q -= cv::Point2f(float(roi.x), float(roi.y));
  const cv::Mat h = cv::getPerspectiveTransform(src.data(), local.data());
  cv::Mat alpha;
  cv::warpPerspective(patch, alpha, h, roi.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::Mat target = image(roi);
  addLight(target, alpha, colour);
  return bounds.width;
}

}  // namespace cellguard::ui::projector
