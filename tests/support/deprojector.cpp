#include "tests/support/deprojector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "perception/mixed_pixels.hpp"

namespace cellguard::perception {

namespace {

std::uint16_t toMillimetres(double metres) {
  const double mm = std::clamp(metres * 1000.0, 0.0, 65535.0);
  return static_cast<std::uint16_t>(std::lround(mm));
}

}  // namespace

Deprojector::Deprojector(const geometry::PinholeCamera& camera, DeprojectOptions options)
    : width_(camera.width()),
      height_(camera.height()),
      origin_(camera.origin().cast<float>()),
      rays_(camera.robotRays()),
      min_mm_(toMillimetres(camera.config().min_range)),
      max_mm_(toMillimetres(camera.config().max_range)),
      gap_mm_(toMillimetres(options.mixed_pixel_gap)),
      spans_(std::move(options.spans)),
      mixed_(static_cast<size_t>(camera.width()), 0) {
  if (!(options.mixed_pixel_gap >= 0.0)) {
    throw std::invalid_argument("deprojection: mixed-pixel gap must be >= 0");
  }
  if (spans_.empty()) spans_.assign(static_cast<size_t>(height_), {0, width_ - 1});
  if (spans_.size() != static_cast<size_t>(height_)) {
    throw std::invalid_argument("deprojection: one span per image row needed");
  }
  for (const auto& [first, last] : spans_) {
    if (last >= first && (first < 0 || last >= width_)) {
      throw std::invalid_argument("deprojection: a span lies outside the image");
    }
  }
}

void Deprojector::deprojectRow(const std::uint16_t* depth, int v, int first, int last,
                               pcl::PointXYZ* out) const {
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  if (gap_mm_ > 0) flagMixedPixels(depth, width_, height_, v, gap_mm_, mixed_.data());
  const size_t row = static_cast<size_t>(v) * static_cast<size_t>(width_);
  const float ox = origin_.x(), oy = origin_.y(), oz = origin_.z();
  for (int u = first; u <= last; ++u) {
    const size_t i = row + static_cast<size_t>(u);
    const std::uint16_t d = depth[i];
    if (d < min_mm_ || d > max_mm_ || d == 0 || mixed_[static_cast<size_t>(u)]) {
      out[i].x = out[i].y = out[i].z = kNaN;
      continue;
    }
    const float z = static_cast<float>(d) * 0.001f;
    const Eigen::Vector3f& ray = rays_[i];
    out[i].x = ox + z * ray.x();
    out[i].y = oy + z * ray.y();
    out[i].z = oz + z * ray.z();
  }
}

void Deprojector::deproject(const DepthFrame& frame, Cloud& cloud) const {
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  if (cloud.width != static_cast<std::uint32_t>(width_) ||
      cloud.height != static_cast<std::uint32_t>(height_)) {
    cloud.resize(static_cast<std::uint32_t>(width_), static_cast<std::uint32_t>(height_));
  }
  cloud.is_dense = false;
  // Every pixel is written: NaN outside the spans, the row's points inside.
  pcl::PointXYZ* out = cloud.points.data();
  for (int v = 0; v < height_; ++v) {
    const auto [first, last] = spans_[static_cast<size_t>(v)];
    pcl::PointXYZ* row = out + static_cast<size_t>(v) * static_cast<size_t>(width_);
    for (int u = 0; u < width_; ++u) {
      if (u < first || u > last) row[u].x = row[u].y = row[u].z = kNaN;
    }
    if (last >= first) deprojectRow(frame.depth_mm.data(), v, first, last, out);
  }
}

}  // namespace cellguard::perception
