#pragma once

// Checks of a projector image against the zone it should border, for images written by a run
// of `cellguard monitor --projector png:DIR` (the command test, the dashboard's combined test).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <opencv2/core/mat.hpp>

#include "app/ui/projector/projector_calibration.hpp"
#include "app/ui/projector/table_contours.hpp"
#include "geometry/grid_config.hpp"
#include "geometry/mask.hpp"
#include "tests/ui/projector/projector_fixture.hpp"

namespace cellguard::ui::projector::testing {

/// Distance [m] from a table point to the nearest marked cell's square of a grid mask, looking
/// `reach` cells around it (1e9 when none is that near).
inline double distanceToMask(const geometry::Mask& m, const geometry::GridConfig& g,
                             const Eigen::Vector2d& p, int reach = 8) {
  double best = 1e9;
  const int cx = int(std::floor((p.x() - g.origin_x) / g.cell_size));
  const int cy = int(std::floor((p.y() - g.origin_y) / g.cell_size));
  for (int y = std::max(0, cy - reach); y <= std::min(g.height - 1, cy + reach); ++y)
    for (int x = std::max(0, cx - reach); x <= std::min(g.width - 1, cx + reach); ++x) {
      if (!m.get(x, y)) continue;
      const double x0 = g.origin_x + x * g.cell_size, y0 = g.origin_y + y * g.cell_size;
      const double dx = std::max({x0 - p.x(), 0.0, p.x() - x0 - g.cell_size});
      const double dy = std::max({y0 - p.y(), 0.0, p.y() - y0 - g.cell_size});
      best = std::min(best, std::hypot(dx, dy));
    }
  return best;
}

/// A pixel of the danger border's red (not the amber robot zone, not a blend with white).
inline bool isRed(const cv::Vec3b& p) { return p[2] > 100 && p[1] < 30 && p[0] < 30; }

/// The border's red light at a sub-pixel position (bilinear; a pixel with green or blue in it
/// is another colour, or red blended with one, and counts as none).
inline double redLight(const cv::Mat& img, const Eigen::Vector2d& px) {
  const int u = int(std::floor(px.x())), v = int(std::floor(px.y()));
  if (u < 0 || v < 0 || u + 1 >= img.cols || v + 1 >= img.rows) return 0;
  const auto at = [&](int uu, int vv) {
    const cv::Vec3b c = img.at<cv::Vec3b>(vv, uu);
    return (c[1] < 30 && c[0] < 30) ? double(c[2]) : 0.0;
  };
  const double a = px.x() - u, b = px.y() - v;
  return (1 - a) * (1 - b) * at(u, v) + a * (1 - b) * at(u + 1, v) + (1 - a) * b * at(u, v + 1) +
         a * b * at(u + 1, v + 1);
}

/// Every red pixel of `img`, its centre mapped back to the table (the pixel's ray, through
/// the calibration's pose and intrinsics), against `zone`.
struct RedPixels {
  int red = 0;            ///< red pixels
  double nearest = 1e9;   ///< [m] the least distance of one to the zone (inside: 0)
  double farthest = 0.0;  ///< [m] the greatest
  cv::Point worst_near{-1, -1}, worst_far{-1, -1};
};
inline RedPixels redPixels(const cv::Mat& img, const calib::ProjectorResult& cal,
                           const geometry::Mask& zone, const geometry::GridConfig& g,
                           double table_height = 0.0) {
  RedPixels r;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) {
      if (!isRed(img.at<cv::Vec3b>(v, u))) continue;
      ++r.red;
      const auto xy = tableOfPixel(cal, u, v, table_height);
      const double d = xy ? distanceToMask(zone, g, *xy) : 1e9;
      if (d < r.nearest) r.nearest = d, r.worst_near = {u, v};
      if (d > r.farthest) r.farthest = d, r.worst_far = {u, v};
    }
  return r;
}

/// Where the red border lies across its line against where the calibration puts it: at points
/// of the curve `centre` [m] outside `zone` (the contour's points, kept only where the mask's
/// own distance confirms them within the contour's slack and away from the curve's corners),
/// projected with the full projection, the centre of the red across the line [px] from that
/// pixel. `worst_px` the largest offset, `missing` points with no red nearby.
struct BorderFit {
  int checked = 0;
  int missing = 0;
  double worst_px = 0.0;
  Eigen::Vector2d worst_at{0, 0};  ///< [m] the table point of the worst offset
};
inline BorderFit borderFit(const cv::Mat& img, const ProjectorModel& model,
                           const geometry::Mask& zone, const geometry::GridConfig& g, double centre,
                           double table_height = 0.0) {
  std::vector<std::uint8_t> mask(size_t(zone.size()));
  for (int i = 0; i < zone.size(); ++i) mask[size_t(i)] = zone.at(i);
  const double slack = interpolationSlack(g, centre);
  const auto dist = [&](const Eigen::Vector2d& p) { return distanceToMask(zone, g, p); };
  BorderFit fit;
  const std::vector<Segment> segs = offsetContour(mask, g, centre);
  for (size_t i = 0; i < segs.size(); i += 2) {
    const Eigen::Vector2d p = (segs[i].a + segs[i].b) / 2;
    if (std::abs(dist(p) - centre) > slack + 1e-3) continue;  // not on the true curve
    const double h = 1e-3;
    const Eigen::Vector2d grad((dist(p + Eigen::Vector2d(h, 0)) - dist(p - Eigen::Vector2d(h, 0))),
                               (dist(p + Eigen::Vector2d(0, h)) - dist(p - Eigen::Vector2d(0, h))));
    // |∇d| < 1 where two parts of the zone are equally near: the curve's corner, not a line.
    if (grad.norm() / (2 * h) < 0.95) continue;
    const Eigen::Vector2d normal = grad.normalized();
    const auto px = model.point({p.x(), p.y(), table_height});
    const auto out = model.point({p.x() + h * normal.x(), p.y() + h * normal.y(), table_height});
    if (!px || !out || px->x() < 20 || px->y() < 20 || px->x() > img.cols - 20 ||
        px->y() > img.rows - 20)
      continue;
    const Eigen::Vector2d n = (*out - *px).normalized();
    double sum = 0, moment = 0;
    for (double t = -10; t <= 10; t += 0.25) {
      const double w = redLight(img, *px + t * n);
      sum += w;
      moment += w * t;
    }
    ++fit.checked;
    if (sum <= 0) {
      ++fit.missing;
      continue;
    }
    const double off = std::abs(moment / sum);
    if (off > fit.worst_px) fit.worst_px = off, fit.worst_at = p;
  }
  return fit;
}

}  // namespace cellguard::ui::projector::testing
