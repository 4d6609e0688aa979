#include "geometry/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/camera.hpp"

namespace cellguard::geometry {
namespace {

// A pixel whose undistortion does not return to the point's normalised coordinates within this
// is a fold-back of the distortion polynomial far outside the lens's field of view.
constexpr double kRoundTripTolerance = 1e-6;

// Squared distance between the segments p0-p1 and a-b: the closest points minimise
// |p0 + s d1 - a - t d2|² over s, t in [0, 1].
double segmentSegmentDistance2(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                               const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d1 = p1 - p0;
  const Eigen::Vector3d d2 = b - a;
  const Eigen::Vector3d r = p0 - a;
  const double aa = d1.squaredNorm();
  const double ee = d2.squaredNorm();
  const double ff = d2.dot(r);
  constexpr double kTiny = 1e-18;
  double s = 0.0;
  double t = 0.0;
  if (ee <= kTiny) {  // a-b is a point (a sphere)
    s = aa <= kTiny ? 0.0 : std::clamp(-d1.dot(r) / aa, 0.0, 1.0);
  } else {
    const double bb = d1.dot(d2);
    const double cc = d1.dot(r);
    const double denom = aa * ee - bb * bb;
    // Parallel segments: any s works; 0 is then corrected by the clamps below.
    s = denom > kTiny * aa * ee ? std::clamp((bb * ff - cc * ee) / denom, 0.0, 1.0) : 0.0;
    t = (bb * s + ff) / ee;
    if (t < 0.0) {
      t = 0.0;
      s = aa <= kTiny ? 0.0 : std::clamp(-cc / aa, 0.0, 1.0);
    } else if (t > 1.0) {
      t = 1.0;
      s = aa <= kTiny ? 0.0 : std::clamp((bb - cc) / aa, 0.0, 1.0);
    }
  }
  return (p0 + s * d1 - a - t * d2).squaredNorm();
}

// Does the segment p0-p1 meet the box? Slab test in the box's frame.
bool segmentHitsBox(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const OrientedBox& box) {
  const Eigen::Isometry3d inv = box.pose.inverse(Eigen::Isometry);
  const Eigen::Vector3d q0 = inv * p0;
  const Eigen::Vector3d d = inv * p1 - q0;
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double h = box.half_extents[i];
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(q0[i]) > h) return false;
      continue;
    }
    double t0 = (-h - q0[i]) / d[i];
    double t1 = (h - q0[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

// The cells of the shadow's bounding box, on the plane z = surface_z, of the axis-aligned box
// [lo, hi] lit from `c`; the whole grid when c is not above the box. Empty when the box lies
// below the plane.
CellBox shadowBounds(const WorkspaceGrid& grid, const Eigen::Vector3d& c, Eigen::Vector3d lo,
                     const Eigen::Vector3d& hi, double surface_z) {
  const CellBox all{0, 0, grid.width(), grid.height()};
  if (hi.z() <= surface_z) return {};
  lo.z() = std::max(lo.z(), surface_z);  // the segments to the surface stay above it
  if (!(c.z() > hi.z() + 1e-9)) return all;
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                                 (k & 4) ? hi.z() : lo.z());
    const double s = (c.z() - surface_z) / (c.z() - corner.z());
    const Eigen::Vector3d q = c + (corner - c) * s;
    const Eigen::Vector2d g = grid.toGrid(q.x(), q.y());
    x0 = std::min(x0, g.x());
    y0 = std::min(y0, g.y());
    x1 = std::max(x1, g.x());
    y1 = std::max(y1, g.y());
  }
  // One cell of slack for rounding; the exact test decides inside the box.
  const auto clampTo = [](double v, int n) {
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(n)));
  };
  return {clampTo(std::floor(x0) - 1.0, grid.width()), clampTo(std::floor(y0) - 1.0, grid.height()),
          clampTo(std::floor(x1) + 2.0, grid.width()),
          clampTo(std::floor(y1) + 2.0, grid.height())};
}

template <typename Hit>
void markShadow(const WorkspaceGrid& grid, const CellBox& box, double surface_z, Mask& out,
                const Hit& hit) {
  for (int iy = box.y0; iy < box.y1; ++iy) {
    for (int ix = box.x0; ix < box.x1; ++ix) {
      if (out.get(ix, iy)) continue;
      const Eigen::Vector2d xy = grid.center({ix, iy});
      if (hit(Eigen::Vector3d(xy.x(), xy.y(), surface_z))) out.set(ix, iy);
    }
  }
}

void requireSameSize(const Mask& a, const Mask& b) {
  if (a.width() != b.width() || a.height() != b.height()) {
    throw std::invalid_argument("coverage: region mask size differs from the grid's");
  }
}

double share(const Mask& m, const Mask& region, int cells) {
  if (cells == 0) return 0.0;
  return static_cast<double>((m & region).count()) / cells;
}

}  // namespace

Mask visibleCells(const WorkspaceGrid& grid, const CameraConfig& config, double surface_z) {
  const PinholeCamera camera(config);
  const Eigen::Isometry3d T_camera_robot = config.T_robot_camera.inverse(Eigen::Isometry);
  const double w = camera.width();
  const double h = camera.height();
  Mask out(grid.width(), grid.height());
  for (int i = 0; i < grid.size(); ++i) {
    const Eigen::Vector2d xy = grid.center(grid.cellAt(i));
    const Eigen::Vector3d p = T_camera_robot * Eigen::Vector3d(xy.x(), xy.y(), surface_z);
    if (!(p.z() >= config.min_range && p.z() <= config.max_range)) continue;
    const Eigen::Vector2d n(p.x() / p.z(), p.y() / p.z());
    const auto uv = camera.project(config.T_robot_camera * p);
    if (!uv || uv->x() < -0.5 || uv->y() < -0.5 || uv->x() >= w - 0.5 || uv->y() >= h - 0.5) {
      continue;
    }
    if ((camera.undistort(uv->x(), uv->y()) - n).norm() > kRoundTripTolerance) continue;
    out.setAt(i);
  }
  return out;
}

Mask shadowCells(const WorkspaceGrid& grid, const Eigen::Vector3d& c, const RobotBody& body,
                 double surface_z) {
  Mask out(grid.width(), grid.height());
  for (const Capsule& cap : body.links) {
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(cap.radius);
    const CellBox box =
        shadowBounds(grid, c, cap.a.cwiseMin(cap.b) - r, cap.a.cwiseMax(cap.b) + r, surface_z);
    const double r2 = cap.radius * cap.radius;
    markShadow(grid, box, surface_z, out, [&](const Eigen::Vector3d& p) {
      return segmentSegmentDistance2(c, p, cap.a, cap.b) <= r2;
    });
  }
  if (body.object) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY);
    Eigen::Vector3d hi = -lo;
    for (const Eigen::Vector3d& corner : body.objectControlPoints()) {
      lo = lo.cwiseMin(corner);
      hi = hi.cwiseMax(corner);
    }
    const CellBox box = shadowBounds(grid, c, lo, hi, surface_z);
    markShadow(grid, box, surface_z, out,
               [&](const Eigen::Vector3d& p) { return segmentHitsBox(c, p, *body.object); });
  }
  return out;
}

CoverageResult computeCoverage(const WorkspaceGrid& grid, const std::vector<CameraConfig>& cameras,
                               const std::vector<RobotBody>& bodies, double surface_z) {
  if (cameras.empty()) throw std::invalid_argument("coverage: no camera");
  CoverageResult out;
  out.seen_any = Mask(grid.width(), grid.height());
  out.seen_all = Mask(grid.width(), grid.height(), true);
  for (const CameraConfig& camera : cameras) {
    out.seen.push_back(visibleCells(grid, camera, surface_z));
    out.shadowed.emplace_back(grid.width(), grid.height());
    out.seen_any |= out.seen.back();
    out.seen_all &= out.seen.back();
  }
  out.never_seen = ~out.seen_any;
  out.fused_shadowed = Mask(grid.width(), grid.height());
  const size_t n = cameras.size();
  std::vector<Mask> blocked(n);
  for (const RobotBody& body : bodies) {
    for (size_t k = 0; k < n; ++k) {
      blocked[k] = shadowCells(grid, cameras[k].T_robot_camera.translation(), body, surface_z);
      out.shadowed[k] |= blocked[k] & out.seen[k];
    }
    for (int i = 0; i < grid.size(); ++i) {
      if (!out.seen_any.at(i) || out.fused_shadowed.at(i)) continue;
      bool hidden_everywhere = true;
      for (size_t k = 0; k < n && hidden_everywhere; ++k) {
        hidden_everywhere = !out.seen[k].at(i) || blocked[k].at(i);
      }
      if (hidden_everywhere) out.fused_shadowed.setAt(i);
    }
    ++out.poses;
  }
  return out;
}

CoverageShares coverageShares(const CoverageResult& result, const Mask& region) {
  requireSameSize(result.seen_any, region);
  CoverageShares out;
  out.cells = region.count();
  for (size_t k = 0; k < result.seen.size(); ++k) {
    out.seen.push_back(share(result.seen[k], region, out.cells));
    out.shadowed.push_back(share(result.shadowed[k], region, out.cells));
  }
  out.seen_any = share(result.seen_any, region, out.cells);
  out.seen_all = share(result.seen_all, region, out.cells);
  out.fused_shadowed = share(result.fused_shadowed, region, out.cells);
  out.never_seen = share(result.never_seen, region, out.cells);
  return out;
}

}  // namespace cellguard::geometry
