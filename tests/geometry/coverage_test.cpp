#include "geometry/coverage.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cellguard::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

WorkspaceGrid squareGrid(double half, double cell) {
  GridConfig g;
  g.origin_x = -half;
  g.origin_y = -half;
  g.cell_size = cell;
  g.width = static_cast<int>(std::lround(2 * half / cell));
  g.height = g.width;
  return WorkspaceGrid(g);
}

// An ideal pinhole at `xyz` looking straight down (camera x = robot x, camera y = robot -y).
CameraConfig downCamera(const Eigen::Vector3d& xyz, int width = 200, int height = 100) {
  CameraConfig c;
  c.intrinsics.width = width;
  c.intrinsics.height = height;
  c.intrinsics.fx = c.intrinsics.fy = 100.0;
  c.intrinsics.cx = width / 2.0;
  c.intrinsics.cy = height / 2.0;
  c.T_robot_camera = Eigen::Translation3d(xyz) * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX());
  c.min_range = 0.5;
  c.max_range = 4.5;
  return c;
}

bool cellAt(const WorkspaceGrid& grid, const Mask& m, double x, double y) {
  const auto c = grid.cellOf(x, y);
  return c && m.at(grid.index(*c));
}

double pointSegmentDistance(const Eigen::Vector3d& p, const Capsule& c) {
  const Eigen::Vector3d d = c.b - c.a;
  const double t = std::clamp((p - c.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - c.a - t * d).norm();
}

// Independent of the library's closed form: the distance from the capsule's axis to a point
// moving along the camera ray is convex in the ray parameter, so a ternary search finds its
// minimum. Does the ray come within `radius` of the axis?
bool searchedHit(const Eigen::Vector3d& cam, const Eigen::Vector3d& p, const Capsule& c,
                 double radius) {
  const auto at = [&](double t) { return pointSegmentDistance(cam + (p - cam) * t, c); };
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < 100; ++i) {
    const double m1 = lo + (hi - lo) / 3.0;
    const double m2 = hi - (hi - lo) / 3.0;
    if (at(m1) < at(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min({at(lo), at(0.0), at(1.0)}) <= radius;
}

TEST(Coverage, ACameraStraightAboveSeesExactlyTheCellsInItsFrustum) {
  const WorkspaceGrid grid = squareGrid(3.0, 0.1);
  const CameraConfig cam = downCamera({0.0, 0.0, 2.0});
  const Mask seen = visibleCells(grid, cam, 0.0);
  int count = 0;
  for (int i = 0; i < grid.size(); ++i) {
    const Eigen::Vector2d xy = grid.center(grid.cellAt(i));
    // At depth 2 m: u = 100 x / 2 + 100, v = -100 y / 2 + 50; pixel centres at integers.
    const double u = 50.0 * xy.x() + 100.0;
    const double v = -50.0 * xy.y() + 50.0;
    const bool inside = u >= -0.5 && u < 199.5 && v >= -0.5 && v < 99.5;
    EXPECT_EQ(seen.at(i), inside) << "cell at " << xy.transpose();
    count += inside;
  }
  EXPECT_EQ(seen.count(), count);
  EXPECT_GT(count, 0);
  EXPECT_TRUE(cellAt(grid, seen, 0.05, 0.05));
  EXPECT_TRUE(cellAt(grid, seen, 1.95, 0.95));
  EXPECT_FALSE(cellAt(grid, seen, 2.15, 0.05));
  EXPECT_FALSE(cellAt(grid, seen, 0.05, 1.15));
}

TEST(Coverage, TheDepthRangeLimitsWhatACameraSees) {
  const WorkspaceGrid grid = squareGrid(3.0, 0.1);
  CameraConfig cam = downCamera({0.0, 0.0, 2.0});
  cam.max_range = 1.5;
  EXPECT_EQ(visibleCells(grid, cam, 0.0).count(), 0);
  // The table plane raised to 0.6 m lies 1.4 m from the camera: in range again.
  EXPECT_GT(visibleCells(grid, cam, 0.6).count(), 0);
  cam.min_range = 1.9;
  cam.max_range = 4.5;
  EXPECT_GT(visibleCells(grid, cam, 0.0).count(), 0);
  EXPECT_EQ(visibleCells(grid, cam, 0.2).count(), 0);
}

const Capsule kBar{{-0.2, 0.0, 1.0}, {0.2, 0.05, 1.0}, 0.05};

// The capsule's shadow, cell by cell, against a search along each camera ray (it decides only
// cells clearly inside or outside: 2 % of the radius either way). Returns the cells inside.
int expectExactShadow(const Eigen::Vector3d& cam_pos, const Capsule& capsule = kBar) {
  const WorkspaceGrid grid = squareGrid(1.0, 0.02);
  RobotBody body;
  body.links.push_back(capsule);
  const Mask shadow = shadowCells(grid, cam_pos, body, 0.0);
  int clear = 0;
  for (int i = 0; i < grid.size(); ++i) {
    const Eigen::Vector2d xy = grid.center(grid.cellAt(i));
    const Eigen::Vector3d p(xy.x(), xy.y(), 0.0);
    if (searchedHit(cam_pos, p, capsule, capsule.radius * 0.98)) {
      EXPECT_TRUE(shadow.at(i)) << "cell at " << xy.transpose();
      ++clear;
    } else if (!searchedHit(cam_pos, p, capsule, capsule.radius * 1.02)) {
      EXPECT_FALSE(shadow.at(i)) << "cell at " << xy.transpose();
    }
  }
  return clear;
}

TEST(Coverage, ACapsuleShadowsExactlyTheCellsItsShadowCovers) {
  const Eigen::Vector3d above(0.0, 0.0, 2.0);
  EXPECT_GT(expectExactShadow(above), 50);
  // From straight above at twice the capsule's height, the shadow is the capsule scaled by 2.
  const WorkspaceGrid grid = squareGrid(1.0, 0.02);
  RobotBody body;
  body.links.push_back(kBar);
  const Mask shadow = shadowCells(grid, above, body, 0.0);
  EXPECT_TRUE(cellAt(grid, shadow, 0.01, 0.05));   // under the capsule
  EXPECT_TRUE(cellAt(grid, shadow, -0.37, 0.01));  // its end, scaled by 2
  EXPECT_FALSE(cellAt(grid, shadow, 0.01, 0.35));  // clearly beside it
  EXPECT_FALSE(cellAt(grid, shadow, 0.61, 0.05));  // beyond its end
  // An oblique camera, and one lower than the capsule (no bounding box: the whole grid).
  EXPECT_GT(expectExactShadow({0.9, -0.6, 2.2}), 50);
  // A pillar reaching higher than a camera beside it: its shadow stretches to the grid's edge.
  EXPECT_GT(expectExactShadow({-0.5, 0.1, 1.2}, {{0.3, 0.0, 0.1}, {0.3, 0.0, 1.5}, 0.05}), 50);
}

TEST(Coverage, PartsBelowTheSurfaceAndTheCarriedObjectAreHandled) {
  const WorkspaceGrid grid = squareGrid(1.0, 0.02);
  const Eigen::Vector3d cam(0.0, 0.0, 2.0);
  RobotBody below;
  below.links.push_back({{-0.2, 0.0, -0.3}, {0.2, 0.0, -0.3}, 0.05});
  EXPECT_EQ(shadowCells(grid, cam, below, 0.0).count(), 0);

  RobotBody held;
  OrientedBox box;
  box.pose = Eigen::Translation3d(0.3, 0.3, 1.0) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
  box.half_extents = {0.1, 0.05, 0.02};
  held.object = box;
  const Mask shadow = shadowCells(grid, cam, held, 0.0);
  EXPECT_TRUE(cellAt(grid, shadow, 0.61, 0.61));   // under its centre (scaled by ~2)
  EXPECT_FALSE(cellAt(grid, shadow, 0.31, 0.31));  // where it would be without perspective
  EXPECT_FALSE(cellAt(grid, shadow, -0.5, 0.5));
}

TEST(Coverage, ACellHiddenFromOneOfTwoOppositeCamerasIsNotFusedShadowed) {
  const WorkspaceGrid grid = squareGrid(1.0, 0.02);
  const std::vector<CameraConfig> cams = {downCamera({-1.0, 0.0, 2.0}, 400, 400),
                                          downCamera({1.0, 0.0, 2.0}, 400, 400)};
  RobotBody body;
  body.links.push_back({{-0.3, 0.0, 0.2}, {0.3, 0.0, 0.2}, 0.05});
  const CoverageResult r = computeCoverage(grid, cams, {body}, 0.0);
  ASSERT_EQ(r.seen.size(), 2u);
  EXPECT_EQ(r.poses, 1);
  EXPECT_EQ(r.seen_all.count(), grid.size());  // both cameras see the whole 2 m x 2 m grid
  EXPECT_EQ(r.never_seen.count(), 0);
  // (0.45, 0): the camera at x = -1 looks at it past the capsule's +x end; the one at x = +1
  // looks down from the other side, clear of it.
  EXPECT_TRUE(cellAt(grid, r.shadowed[0], 0.45, 0.01));
  EXPECT_FALSE(cellAt(grid, r.shadowed[1], 0.45, 0.01));
  EXPECT_FALSE(cellAt(grid, r.fused_shadowed, 0.45, 0.01));
  EXPECT_TRUE(cellAt(grid, r.shadowed[1], -0.45, 0.01));
  EXPECT_FALSE(cellAt(grid, r.fused_shadowed, -0.45, 0.01));
  // Straight under the capsule both cameras are blocked.
  EXPECT_TRUE(cellAt(grid, r.fused_shadowed, 0.01, 0.01));
  // Fused-shadowed is exactly "shadowed in both", since both see every cell.
  EXPECT_EQ(r.fused_shadowed, r.shadowed[0] & r.shadowed[1]);
  EXPECT_LT(r.fused_shadowed.count(), r.shadowed[0].count());
}

TEST(Coverage, SharesCountTheRegionsCells) {
  const WorkspaceGrid grid = squareGrid(3.0, 0.1);
  const CoverageResult r = computeCoverage(grid, {downCamera({0.0, 0.0, 2.0})}, {}, 0.0);
  const CoverageShares all = coverageShares(r, Mask(grid.width(), grid.height(), true));
  EXPECT_EQ(all.cells, grid.size());
  EXPECT_NEAR(all.seen[0], double(r.seen[0].count()) / grid.size(), 1e-12);
  EXPECT_NEAR(all.seen_any + all.never_seen, 1.0, 1e-12);
  EXPECT_EQ(all.fused_shadowed, 0.0);
  EXPECT_EQ(coverageShares(r, Mask(grid.width(), grid.height())).seen_any, 0.0);
  EXPECT_THROW(coverageShares(r, Mask(3, 3)), std::invalid_argument);
  EXPECT_THROW(computeCoverage(grid, {}, {}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace cellguard::geometry
