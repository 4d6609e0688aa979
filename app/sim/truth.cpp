#include "app/sim/truth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/convex_hull.hpp"

namespace cellguard::sim {
namespace {

using Vec2 = Eigen::Vector2d;

double pointSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double segmentSegment(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segmentsCross(a, b, c, d)) return 0.0;
  return std::min(
      {pointSegment(a, c, d), pointSegment(b, c, d), pointSegment(c, a, b), pointSegment(d, a, b)});
}

bool insideConvex(const Vec2& p, const std::vector<Vec2>& poly) {
  if (poly.size() < 3) return false;
  for (size_t i = 0; i < poly.size(); ++i)
    if (cross(poly[(i + 1) % poly.size()] - poly[i], p - poly[i]) < 0) return false;
  return true;
}

std::vector<Vec2> footprint(const geometry::OrientedBox& box) {
  std::vector<Vec2> pts;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
    pts.push_back((box.pose * s.cwiseProduct(box.half_extents)).head<2>());
  }
  return geometry::convexHull(pts);
}

double segmentPolygon(const Vec2& a, const Vec2& b, const std::vector<Vec2>& poly) {
  if (insideConvex(a, poly) || insideConvex(b, poly)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i)
    best = std::min(best, segmentSegment(a, b, poly[i], poly[(i + 1) % poly.size()]));
  return best;
}

// Squared distance between the segment a-b and the vertical half-line {(p, z) : z >= min_z}.
// Along the segment (parameter s) it is |p - xy(s)|² + max(0, min_z - z(s))²: a convex quadratic
// on the piece where z(s) >= min_z and another on the piece below, so each piece's vertex,
// clamped to the piece, is its minimum.
double squaredDistanceToUpRay(const Vec2& p, double min_z, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b) {
  const Vec2 d = p - a.head<2>(), w = (b - a).head<2>();
  const double dz = b.z() - a.z(), below = min_z - a.z();  // depth below min_z: below - s·dz
  double best = std::numeric_limits<double>::infinity();
  const auto piece = [&](double lo, double hi, double num, double den, bool under) {
    if (lo > hi) return;
    const double s = std::clamp(den > 0.0 ? num / den : lo, lo, hi);
    const double v = under ? below - s * dz : 0.0;
    best = std::min(best, (d - s * w).squaredNorm() + v * v);
  };
  double above_lo = 0.0, above_hi = 1.0, under_lo = 2.0, under_hi = -1.0;  // under: empty
  if (dz == 0.0) {
    if (below > 0.0) std::swap(above_lo, under_lo), std::swap(above_hi, under_hi);
  } else {
    const double s0 = below / dz;  // where the segment crosses min_z
    if (dz > 0.0) {
      above_lo = std::max(0.0, s0), under_lo = 0.0, under_hi = std::min(1.0, s0);
    } else {
      above_hi = std::min(1.0, s0), under_lo = std::max(0.0, s0), under_hi = 1.0;
    }
  }
  piece(above_lo, above_hi, d.dot(w), w.squaredNorm(), false);
  piece(under_lo, under_hi, d.dot(w) + below * dz, w.squaredNorm() + dz * dz, true);
  return best;
}

double pointSegment3(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double pointBox(const Eigen::Vector3d& p, const geometry::OrientedBox& box) {
  const Eigen::Vector3d q = box.pose.inverse() * p;
  return (q.cwiseAbs() - box.half_extents).cwiseMax(0.0).norm();
}

// Minimum over the segment a-b of a convex function of the point (the distance to a convex set
// is convex along a line): golden-section search, to 1e-12 of the segment's length.
template <typename F>
double minAlong(const Eigen::Vector3d& a, const Eigen::Vector3d& b, F f) {
  constexpr double kInvPhi = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(a + x1 * (b - a)), f2 = f(a + x2 * (b - a));
  for (int i = 0; i < 60; ++i) {
    if (f1 <= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = f(a + x1 * (b - a));
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = f(a + x2 * (b - a));
    }
  }
  return std::min({f1, f2, f(a), f(b)});
}

}  // namespace

void rasteriseCapsulesXY(const geometry::WorkspaceGrid& grid,
                         const std::vector<geometry::Capsule>& capsules, geometry::Mask& mask,
                         double min_z) {
  for (const auto& c : capsules) {
    if (std::max(c.a.z(), c.b.z()) + c.radius < min_z) continue;  // wholly below
    const Vec2 a = c.a.head<2>(), b = c.b.head<2>();
    const Vec2 lo =
        grid.toGrid(std::min(a.x(), b.x()) - c.radius, std::min(a.y(), b.y()) - c.radius);
    const Vec2 hi =
        grid.toGrid(std::max(a.x(), b.x()) + c.radius, std::max(a.y(), b.y()) + c.radius);
    const int x0 = std::max(0, static_cast<int>(std::floor(lo.x())));
    const int y0 = std::max(0, static_cast<int>(std::floor(lo.y())));
    const int x1 = std::min(grid.width() - 1, static_cast<int>(std::floor(hi.x())));
    const int y1 = std::min(grid.height() - 1, static_cast<int>(std::floor(hi.y())));
    const double r2 = c.radius * c.radius * (1.0 + 1e-12);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix)
        if (squaredDistanceToUpRay(grid.center({ix, iy}), min_z, c.a, c.b) <= r2) mask.set(ix, iy);
  }
}

void rasteriseBoxXY(const geometry::WorkspaceGrid& grid, const geometry::OrientedBox& box,
                    geometry::Mask& mask) {
  std::vector<Vec2> poly;
  for (const Vec2& p : footprint(box)) poly.push_back(grid.toGrid(p.x(), p.y()));
  geometry::fillConvexPolygon(poly, mask);
}

double distanceXY(const std::vector<geometry::Capsule>& person, const geometry::RobotBody& robot) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<Vec2> object;
  if (robot.object) object = footprint(*robot.object);
  for (const auto& p : person) {
    const Vec2 a = p.a.head<2>(), b = p.b.head<2>();
    for (const auto& r : robot.links) {
      const double d = segmentSegment(a, b, r.a.head<2>(), r.b.head<2>()) - p.radius - r.radius;
      best = std::min(best, std::max(d, 0.0));
    }
    if (!object.empty())
      best = std::min(best, std::max(segmentPolygon(a, b, object) - p.radius, 0.0));
  }
  return best;
}

double distance3D(const std::vector<geometry::Capsule>& person, const geometry::RobotBody& robot) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : person) {
    for (const auto& r : robot.links) {
      const double d =
          minAlong(p.a, p.b, [&](const Eigen::Vector3d& x) { return pointSegment3(x, r.a, r.b); });
      best = std::min(best, std::max(d - p.radius - r.radius, 0.0));
    }
    if (robot.object) {
      const double d =
          minAlong(p.a, p.b, [&](const Eigen::Vector3d& x) { return pointBox(x, *robot.object); });
      best = std::min(best, std::max(d - p.radius, 0.0));
    }
  }
  return best;
}

int visibleCells(const geometry::WorkspaceGrid& grid, const geometry::PinholeCamera& camera,
                 const RenderImage& image, const std::vector<bool>& ids) {
  geometry::Mask seen(grid.width(), grid.height());
  markVisibleCells(grid, camera, image, ids, seen);
  return seen.count();
}

void markVisibleCells(const geometry::WorkspaceGrid& grid, const geometry::PinholeCamera& camera,
                      const RenderImage& image, const std::vector<bool>& ids,
                      geometry::Mask& seen) {
  const auto& rays = camera.robotRays();
  for (size_t i = 0; i < image.id.size(); ++i) {
    const auto id = image.id[i];
    if (id == 0 || id >= ids.size() || !ids[id]) continue;
    const Eigen::Vector3d p = camera.origin() + image.depth[i] * rays[i].cast<double>();
    if (const auto cell = grid.cellOf(p.x(), p.y())) seen.set(cell->ix, cell->iy);
  }
}

void dangerTruth(const geometry::WorkspaceGrid& grid, const geometry::Zones& zones,
                 const std::vector<geometry::Capsule>& person, int capability_cells, double table_z,
                 FrameTruth& truth) {
  truth.person_mask = geometry::Mask(grid.width(), grid.height());
  rasteriseCapsulesXY(grid, person, truth.person_mask, table_z);
  truth.danger_overlap_cells = (truth.person_mask & (zones.danger | zones.robot)).count();
  truth.person_in_danger = truth.danger_overlap_cells >= capability_cells;
}

}  // namespace cellguard::sim

namespace cellguard::sim {

double firstHitZ(const std::vector<geometry::Capsule>& capsules, const Eigen::Vector3d& from,
                 const Eigen::Vector3d& to) {
  const Eigen::Vector3d dir = (to - from).normalized();
  const double length = (to - from).norm();
  // Sphere tracing: each step is the distance to the nearest capsule, so no surface is skipped.
  for (double t = 0.0; t < length;) {
    const Eigen::Vector3d p = from + t * dir;
    double d = std::numeric_limits<double>::infinity();
    for (const auto& c : capsules) {
      const Eigen::Vector3d ab = c.b - c.a;
      const double s = std::clamp((p - c.a).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
      d = std::min(d, (p - c.a - s * ab).norm() - c.radius);
    }
    if (d < 1e-4) return p.z();
    t += d;
  }
  return -std::numeric_limits<double>::infinity();
}

double buttonCoverage(const geometry::WorkspaceGrid& grid, const perception::ButtonConfig& button,
                      double table_z, const Eigen::Vector3d& camera,
                      const std::vector<geometry::Capsule>& capsules) {
  int cells = 0, covered = 0;
  const double r = button.radius;
  const Eigen::Vector2d lo = grid.toGrid(button.x - r, button.y - r);
  const Eigen::Vector2d hi = grid.toGrid(button.x + r, button.y + r);
  for (int iy = static_cast<int>(std::floor(lo.y())); iy <= static_cast<int>(hi.y()); ++iy) {
    for (int ix = static_cast<int>(std::floor(lo.x())); ix <= static_cast<int>(hi.x()); ++ix) {
      const geometry::Cell cell{ix, iy};
      if (!grid.contains(cell)) continue;
      const Eigen::Vector2d c = grid.center(cell);
      if (std::hypot(c.x() - button.x, c.y() - button.y) > r) continue;
      ++cells;
      const double above =
          firstHitZ(capsules, camera, Eigen::Vector3d(c.x(), c.y(), table_z)) - table_z;
      covered += above >= button.min_height && above <= button.max_height;
    }
  }
  return cells > 0 ? static_cast<double>(covered) / cells : 0.0;
}

void buttonTruth(const geometry::WorkspaceGrid& grid,
                 const std::vector<config::NamedButton>& buttons, double table_z,
                 const Eigen::Vector3d& camera, const std::array<Eigen::Vector3d, 2>& hands,
                 const std::vector<geometry::Capsule>& capsules, FrameTruth& truth) {
  for (size_t s = 0; s < 2; ++s) {
    const Eigen::Vector3d& h = hands[s];
    for (const auto& b : buttons) {
      const auto& c = b.button;
      const double height = h.z() - table_z;
      if (std::hypot(h.x() - c.x, h.y() - c.y) <= c.radius && height >= c.min_height &&
          height <= c.max_height &&
          buttonCoverage(grid, c, table_z, camera, capsules) >= c.min_coverage)
        truth.hand_buttons[s] = b.name;
    }
    if (truth.hand_buttons[s].empty()) continue;
    if (!truth.buttons_pressed.empty()) truth.buttons_pressed += ";";
    truth.buttons_pressed += (s == 0 ? "left:" : "right:") + truth.hand_buttons[s];
  }
}

}  // namespace cellguard::sim
