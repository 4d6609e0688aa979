#include "geometry/convex_hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cellguard::geometry {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// A function object, not a function: std::sort inlines its calls (through a function pointer
// it did not, and the calls were most of the sort's time).
struct LexLess {
  bool operator()(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  }
};

// Leftmost and rightmost x where the horizontal line at `y` meets the polygon's boundary.
bool rowSpan(const std::vector<Eigen::Vector2d>& polygon, double y, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -std::numeric_limits<double>::infinity();
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) widenByEdge(polygon[i], polygon[(i + 1) % n], y, lo, hi);
  return lo <= hi;
}

}  // namespace

void widenByEdge(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double y, double& lo,
                 double& hi) {
  if ((y < a.y() && y < b.y()) || (y > a.y() && y > b.y())) return;
  if (a.y() == b.y()) {
    lo = std::min({lo, a.x(), b.x()});
    hi = std::max({hi, a.x(), b.x()});
    return;
  }
  const Eigen::Vector2d& p = a.y() < b.y() ? a : b;
  const Eigen::Vector2d& q = a.y() < b.y() ? b : a;
  const double t = (y - p.y()) / (q.y() - p.y());
  const double x = t <= 0.0 ? p.x() : (t >= 1.0 ? q.x() : p.x() + t * (q.x() - p.x()));
  lo = std::min(lo, x);
  hi = std::max(hi, x);
}

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points) {
  // NaN would break the sort's strict weak ordering.
  points.erase(std::remove_if(points.begin(), points.end(),
                              [](const Eigen::Vector2d& p) { return !p.allFinite(); }),
               points.end());
  std::sort(points.begin(), points.end(), LexLess{});
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (const Eigen::Vector2d& p : points) {  // lower chain, left to right
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  const size_t lower_end = k + 1;
  for (auto it = points.rbegin() + 1; it != points.rend(); ++it) {  // upper chain
    while (k >= lower_end && cross(hull[k - 2], hull[k - 1], *it) <= 0.0) --k;
    hull[k++] = *it;
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

std::vector<Eigen::Vector2d> convexHullOfDisks(const std::vector<Eigen::Vector2d>& centers,
                                               const std::vector<double>& radii, int segments) {
  if (centers.size() != radii.size()) {
    throw std::invalid_argument("convexHullOfDisks: " + std::to_string(centers.size()) +
                                " centers but " + std::to_string(radii.size()) + " radii");
  }
  const int n = std::max(segments, 3);
  const double pi = std::acos(-1.0);
  // The circumscribed polygon touches the circle only at edge midpoints; the extra 1e-12 keeps
  // the disk inside after rounding of the vertex coordinates.
  const double scale = (1.0 + 1e-12) / std::cos(pi / n);
  std::vector<Eigen::Vector2d> unit(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * pi * k / n;
    unit[static_cast<size_t>(k)] = scale * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  }
  std::vector<Eigen::Vector2d> points;
  points.reserve(centers.size() * unit.size());
  for (size_t i = 0; i < centers.size(); ++i) {
    const double r = std::max(radii[i], 0.0);
    for (const Eigen::Vector2d& u : unit) points.push_back(centers[i] + r * u);
  }
  return convexHull(std::move(points));
}

bool polygonRows(const std::vector<Eigen::Vector2d>& polygon, int height, int& first, int& last) {
  if (polygon.size() < 3 || height <= 0) return false;
  double y_min = std::numeric_limits<double>::infinity();
  double y_max = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : polygon) {
    if (!p.allFinite()) return false;
    y_min = std::min(y_min, p.y());
    y_max = std::max(y_max, p.y());
  }
  // Clamp in double before converting to int.
  const double h = height;
  first = static_cast<int>(std::clamp(std::ceil(y_min - 0.5), 0.0, h));
  last = static_cast<int>(std::clamp(std::floor(y_max - 0.5), -1.0, h - 1.0));
  return first <= last;
}

void fillConvexPolygon(const std::vector<Eigen::Vector2d>& polygon, Mask& mask) {
  int row_first = 0, row_last = -1;
  if (mask.size() == 0 || !polygonRows(polygon, mask.height(), row_first, row_last)) return;
  const double w = mask.width();
  std::uint8_t* data = mask.data().data();
  for (int y = row_first; y <= row_last; ++y) {
    double lo = 0.0;
    double hi = 0.0;
    if (!rowSpan(polygon, y + 0.5, lo, hi)) continue;
    const double first = std::max(0.0, std::ceil(lo - 0.5));
    const double last = std::min(w - 1.0, std::floor(hi - 0.5));
    if (first > last) continue;
    std::uint8_t* row = data + static_cast<size_t>(y) * static_cast<size_t>(mask.width());
    std::fill(row + static_cast<int>(first), row + static_cast<int>(last) + 1, std::uint8_t{1});
  }
}

}  // namespace cellguard::geometry
