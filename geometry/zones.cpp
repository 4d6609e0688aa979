#include "geometry/zones.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "geometry/convex_hull.hpp"

namespace cellguard::geometry {

namespace {

using Polygon = std::vector<Eigen::Vector2d>;

/// Disks on the grid, in cell units.
struct Disks {
  std::vector<Eigen::Vector2d> centers;
  std::vector<double> radii;

  void add(const Eigen::Vector2d& c, double r) {
    centers.push_back(c);
    radii.push_back(r);
  }
  size_t size() const { return centers.size(); }
};

// True when disk i lies in the hull of disks j and k: inside the disk interpolated between them
// at the foot of c_i on segment j-k. Sufficient, not necessary, so pruning never changes a hull.
bool inPairHull(const Disks& d, size_t i, size_t j, size_t k) {
  const Eigen::Vector2d jk = d.centers[k] - d.centers[j];
  const double len2 = jk.squaredNorm();
  const double t =
      len2 > 0.0 ? std::clamp((d.centers[i] - d.centers[j]).dot(jk) / len2, 0.0, 1.0) : 0.0;
  const double r = d.radii[j] + t * (d.radii[k] - d.radii[j]);
  return (d.centers[i] - (d.centers[j] + t * jk)).norm() + d.radii[i] <= r;
}

// With equal radii the hull of the disks is the hull of the centres grown by the radius, so only
// the disks centred on a vertex of that hull matter.
Disks pruneEqualRadii(const Disks& d) {
  Disks kept;
  for (const auto& c : convexHull(d.centers)) kept.add(c, d.radii.front());
  return kept;
}

// Drops the disks that lie within the hull of two others (along a capsule, or repeated at a
// joint): the hull's cost grows with the number of disks.
Disks pruneCovered(const Disks& d) {
  if (d.size() > 0 && std::all_of(d.radii.begin(), d.radii.end(),
                                  [&d](double r) { return r == d.radii.front(); })) {
    return pruneEqualRadii(d);
  }
  const size_t n = d.size();
  std::vector<bool> gone(n, false);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n && !gone[i]; ++j) {
      if (j == i || gone[j]) continue;
      for (size_t k = j; k < n && !gone[i]; ++k) {
        if (k != i && !gone[k] && inPairHull(d, i, j, k)) gone[i] = true;
      }
    }
  }
  Disks kept;
  for (size_t i = 0; i < n; ++i) {
    if (!gone[i]) kept.add(d.centers[i], d.radii[i]);
  }
  return kept;
}

Disks grown(const Disks& d, double by) {
  Disks out = d;
  for (double& r : out.radii) r += by;
  return out;
}

// True when the counter-clockwise convex polygon contains every disk.
bool containsDisks(const Polygon& polygon, const Disks& d) {
  if (polygon.size() < 3) return false;
  for (size_t e = 0; e < polygon.size(); ++e) {
    const Eigen::Vector2d& a = polygon[e];
    const Eigen::Vector2d edge = polygon[(e + 1) % polygon.size()] - a;
    const double len = edge.norm();
    for (size_t i = 0; i < d.size(); ++i) {
      const Eigen::Vector2d v = d.centers[i] - a;
      if ((edge.x() * v.y() - edge.y() * v.x()) / len < d.radii[i] * (1.0 - 1e-9) - 1e-9) {
        return false;
      }
    }
  }
  return true;
}

// The hull of the disks grown by `by`, given the hull of the disks themselves. Growing every
// radius alike keeps the same disks on the hull, so only those that gave `hull` a vertex are
// needed; if the result does not hold all grown disks, it falls back to all of them.
Polygon grownHull(const Disks& d, const Polygon& hull, double by, int segments) {
  const double pi = std::acos(-1.0);
  const double vertex_scale = 1.0 / std::cos(pi / std::max(segments, 3));
  Disks active;
  for (size_t i = 0; i < d.size(); ++i) {
    const double reach = d.radii[i] * vertex_scale;
    const bool on_hull = std::any_of(hull.begin(), hull.end(), [&](const Eigen::Vector2d& v) {
      return std::abs((v - d.centers[i]).norm() - reach) <= 1e-6 * (1.0 + reach);
    });
    if (on_hull) active.add(d.centers[i], d.radii[i] + by);
  }
  const Disks all = grown(d, by);
  Polygon out = convexHullOfDisks(active.centers, active.radii, segments);
  if (!containsDisks(out, all)) out = convexHullOfDisks(all.centers, all.radii, segments);
  return out;
}

Disks robotDisks(const WorkspaceGrid& grid, const RobotBody& body, double margin) {
  Disks d;
  // A capsule's top view is exactly the hull of the disks at its two projected end points.
  for (const auto& c : body.links) {
    const double r = (c.radius + margin) / grid.cellSize();
    d.add(grid.toGrid(c.a.x(), c.a.y()), r);
    d.add(grid.toGrid(c.b.x(), c.b.y()), r);
  }
  return d;
}

Disks objectDisks(const WorkspaceGrid& grid, const RobotBody& body, double margin) {
  Disks d;
  for (const auto& p : body.objectControlPoints()) {
    d.add(grid.toGrid(p.x(), p.y()), margin / grid.cellSize());
  }
  return d;
}

// Leftmost and rightmost boundary crossings of the rows row_first + i (centre y = row + 0.5),
// into lo[i], hi[i]: fillConvexPolygon's row spans, with the same test and interpolation per
// edge, but each edge visits only the rows it crosses instead of every row visiting every edge.
void rowExtents(const Polygon& polygon, int row_first, std::vector<double>& lo,
                std::vector<double>& hi) {
  const int row_last = row_first + static_cast<int>(lo.size()) - 1;
  for (size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    // One row of slack either side: widenByEdge decides.
    const double first = std::ceil(std::min(a.y(), b.y()) - 0.5) - 1.0;
    const double last = std::floor(std::max(a.y(), b.y()) - 0.5) + 1.0;
    const int y0 = static_cast<int>(std::clamp<double>(first, row_first, row_last + 1));
    const int y1 = static_cast<int>(std::clamp<double>(last, row_first - 1, row_last));
    for (int y = y0; y <= y1; ++y) {
      widenByEdge(a, b, y + 0.5, lo[static_cast<size_t>(y - row_first)],
                  hi[static_cast<size_t>(y - row_first)]);
    }
  }
}

// fillConvexPolygon, cell for cell, in time proportional to the rows the polygon covers. Grows
// `box` by the cells it sets.
void fillPolygon(const Polygon& polygon, Mask& mask, CellBox& box) {
  int row_first = 0, row_last = -1;
  if (mask.size() == 0 || !polygonRows(polygon, mask.height(), row_first, row_last)) return;
  const double w = mask.width();
  std::vector<double> lo(static_cast<size_t>(row_last - row_first + 1),
                         std::numeric_limits<double>::infinity());
  std::vector<double> hi(lo.size(), -std::numeric_limits<double>::infinity());
  rowExtents(polygon, row_first, lo, hi);
  std::uint8_t* data = mask.data().data();
  for (int y = row_first; y <= row_last; ++y) {
    const double l = lo[static_cast<size_t>(y - row_first)];
    const double r = hi[static_cast<size_t>(y - row_first)];
    if (!(l <= r)) continue;
    const double first = std::max(0.0, std::ceil(l - 0.5));
    const double last = std::min(w - 1.0, std::floor(r - 0.5));
    if (first > last) continue;
    std::uint8_t* row = data + static_cast<size_t>(y) * static_cast<size_t>(mask.width());
    std::fill(row + static_cast<int>(first), row + static_cast<int>(last) + 1, std::uint8_t{1});
    box.extend({static_cast<int>(first), y, static_cast<int>(last) + 1, y + 1});
  }
}

Mask hullMask(const WorkspaceGrid& grid, const Disks& disks, int segments) {
  Mask mask(grid.width(), grid.height());
  if (disks.size() == 0) return mask;
  const Disks kept = pruneCovered(disks);
  CellBox box;
  fillPolygon(convexHullOfDisks(kept.centers, kept.radii, segments), mask, box);
  return mask;
}

// Renders the hull of the disks into `inner` and the hull of the disks grown by `by` into
// `outer`. Filling only sets cells, so several calls build a union; `box` grows by both.
void fillBoth(const Disks& disks, double by, int segments, Mask& inner, Mask& outer, CellBox& box) {
  if (disks.size() == 0) return;
  const Disks kept = pruneCovered(disks);
  const Polygon hull = convexHullOfDisks(kept.centers, kept.radii, segments);
  fillPolygon(hull, inner, box);
  fillPolygon(grownHull(kept, hull, by, segments), outer, box);
}

// An all-false mask of the grid's size, reusing the storage of `mask`.
void clearMask(const WorkspaceGrid& grid, Mask& mask) {
  if (mask.width() != grid.width() || mask.height() != grid.height()) {
    mask = Mask(grid.width(), grid.height());
  } else {
    mask.fill(false);
  }
}

void requireValid(const ZoneConfig& config) {
  if (!(config.robot_margin > 0.0) || !(config.danger_margin > 0.0) || config.disk_segments < 8) {
    std::ostringstream msg;
    msg << "zone config needs robot_margin > 0, danger_margin > 0 and disk_segments >= 8, got "
        << config.robot_margin << ", " << config.danger_margin << ", " << config.disk_segments;
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

Mask robotMask(const WorkspaceGrid& grid, const RobotBody& body, double margin, int segments) {
  return hullMask(grid, robotDisks(grid, body, margin), segments);
}

Mask objectMask(const WorkspaceGrid& grid, const RobotBody& body, double margin, int segments) {
  return hullMask(grid, objectDisks(grid, body, margin), segments);
}

Zones computeZones(const WorkspaceGrid& grid, const RobotBody& body, const ZoneConfig& config) {
  Zones zones;
  computeZones(grid, body, config, zones);
  return zones;
}

void computeZones(const WorkspaceGrid& grid, const RobotBody& body, const ZoneConfig& config,
                  Zones& zones) {
  requireValid(config);
  const int n = config.disk_segments;
  const double ring = config.danger_margin / grid.cellSize();
  clearMask(grid, zones.robot);
  clearMask(grid, zones.danger);  // first M_r(ω+Δω) ∪ M_obj(ω+Δω), then Z_d
  if (zones.human.width() != grid.width() || zones.human.height() != grid.height()) {
    zones.human = Mask(grid.width(), grid.height());
  }
  zones.bounds = CellBox{};
  fillBoth(robotDisks(grid, body, config.robot_margin), ring, n, zones.robot, zones.danger,
           zones.bounds);
  fillBoth(objectDisks(grid, body, config.robot_margin), ring, n, zones.robot, zones.danger,
           zones.bounds);
  // Z_d = reach \ Z_r and Z_h = grid \ (Z_r ∪ Z_d): only the rows of the box hold either.
  const size_t w = static_cast<size_t>(grid.width());
  const size_t begin = zones.bounds.empty() ? 0 : static_cast<size_t>(zones.bounds.y0) * w;
  const size_t end = zones.bounds.empty() ? 0 : static_cast<size_t>(zones.bounds.y1) * w;
  const std::uint8_t* r = zones.robot.data().data();
  std::uint8_t* d = zones.danger.data().data();
  std::uint8_t* h = zones.human.data().data();
  std::fill(h, h + begin, std::uint8_t{1});
  for (size_t i = begin; i < end; ++i) {
    const std::uint8_t in_robot = r[i], in_reach = d[i];
    d[i] = in_reach & (in_robot ^ 1);
    h[i] = (in_reach | in_robot) ^ 1;
  }
  std::fill(h + end, h + zones.human.data().size(), std::uint8_t{1});
}

}  // namespace cellguard::geometry
