#include "geometry/zones.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "geometry/convex_hull.hpp"

namespace cellguard::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 2.4 m x 2.4 m at 1 cm, centred on the robot base so that quarter turns map cells onto cells.
WorkspaceGrid centredGrid() {
  GridConfig g;
  g.origin_x = -1.2;
  g.origin_y = -1.2;
  g.cell_size = 0.01;
  g.width = 240;
  g.height = 240;
  return WorkspaceGrid(g);
}

JointVector randomJoints(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  JointVector q;
  for (auto& v : q) v = angle(rng);
  return q;
}

// A carried part of the given size [m], at `offset` [m] in the tool frame, turned by `turn`.
ObjectConfig carriedPart(const Eigen::Vector3d& size, const Eigen::Vector3d& offset,
                         const Eigen::AngleAxisd& turn = Eigen::AngleAxisd::Identity()) {
  ObjectConfig part;
  part.size = size;
  part.T_tool_object = Eigen::Translation3d(offset) * turn;
  return part;
}

RobotBody singleCapsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  RobotBody body;
  body.links.push_back({a, b, radius});
  return body;
}

double distanceToSegment2d(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// True when the vertical line through (x, y) meets the body: inside the top view of a capsule.
bool underBody(const RobotBody& body, const Eigen::Vector2d& xy) {
  for (const auto& c : body.links) {
    if (distanceToSegment2d(xy, c.a.head<2>(), c.b.head<2>()) <= c.radius) return true;
  }
  return false;
}

void expectPartition(const Zones& z, int cells) {
  EXPECT_FALSE(z.robot.intersects(z.danger));
  EXPECT_FALSE(z.robot.intersects(z.human));
  EXPECT_FALSE(z.danger.intersects(z.human));
  EXPECT_EQ((z.robot | z.danger | z.human).count(), cells);
}

TEST(ZonesTest, VerticalCapsuleGivesDiskAndRing) {
  const WorkspaceGrid grid = centredGrid();
  const double r = 0.06;
  ZoneConfig config;  // ω = 0.10, Δω = 0.25
  const RobotBody body =
      singleCapsule(Eigen::Vector3d(0.203, -0.117, 0.0), Eigen::Vector3d(0.203, -0.117, 0.6), r);
  const Zones z = computeZones(grid, body, config);
  const double cell2 = 0.01 * 0.01;
  const double inner = r + config.robot_margin;
  const double outer = inner + config.danger_margin;
  EXPECT_NEAR(z.robot.count(), kPi * inner * inner / cell2, 0.02 * kPi * inner * inner / cell2);
  const double ring = kPi * (outer * outer - inner * inner) / cell2;
  EXPECT_NEAR(z.danger.count(), ring, 0.02 * ring);
  expectPartition(z, grid.size());
}

TEST(ZonesTest, HorizontalCapsuleGivesStadium) {
  const WorkspaceGrid grid = centredGrid();
  const double r = 0.05;
  const double length = 0.6;
  const Eigen::Vector3d a(-0.3, 0.1, 0.4);
  const Eigen::Vector3d b = a + length * Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0.0);
  const RobotBody body = singleCapsule(a, b, r);
  for (double margin : {0.05, 0.1, 0.3}) {
    const double big_r = r + margin;
    const double stadium = (kPi * big_r * big_r + 2.0 * big_r * length) / (0.01 * 0.01);
    EXPECT_NEAR(robotMask(grid, body, margin).count(), stadium, 0.02 * stadium) << margin;
  }
}

TEST(ZonesTest, ZonesPartitionTheGrid) {
  std::mt19937 rng(17);
  const WorkspaceGrid grid = centredGrid();
  const RobotModel model(RobotConfig{});
  const ObjectConfig part = carriedPart({0.4, 0.1, 0.1}, {0, 0, 0.2});
  for (int trial = 0; trial < 50; ++trial) {
    const RobotBody body = model.bodyAt(randomJoints(rng), trial % 2 ? &part : nullptr);
    const Zones z = computeZones(grid, body, ZoneConfig{});
    EXPECT_TRUE(z.robot.any());
    EXPECT_TRUE(z.danger.any());
    EXPECT_TRUE(z.human.any());
    expectPartition(z, grid.size());
  }
}

// The straight construction: every capsule end point's disk, one hull, one fill.
Mask referenceRobotMask(const WorkspaceGrid& grid, const RobotBody& body, double margin, int n) {
  std::vector<Eigen::Vector2d> centers;
  std::vector<double> radii;
  for (const auto& c : body.links) {
    for (const Eigen::Vector3d& p : {c.a, c.b}) {
      centers.push_back(grid.toGrid(p.x(), p.y()));
      radii.push_back((c.radius + margin) / grid.cellSize());
    }
  }
  Mask mask(grid.width(), grid.height());
  fillConvexPolygon(convexHullOfDisks(centers, radii, n), mask);
  return mask;
}

TEST(ZonesTest, PrunedDisksGiveTheSameMask) {
  std::mt19937 rng(37);
  const WorkspaceGrid grid = centredGrid();
  for (const auto& name : urModelNames()) {
    RobotConfig config;
    config.model = name;
    const RobotModel model(config);
    for (int trial = 0; trial < 20; ++trial) {
      const RobotBody body = model.bodyAt(randomJoints(rng));
      for (double margin : {0.05, 0.35}) {
        const Mask expected = referenceRobotMask(grid, body, margin, 32);
        const Mask actual = robotMask(grid, body, margin);
        EXPECT_LE((expected - actual).count() + (actual - expected).count(), 2) << name;
        EXPECT_EQ((expected - actual).count(), 0) << name;
      }
    }
  }
}

// computeZones shortcuts (pruned disks, one fused pass) must give the paper's mask algebra.
TEST(ZonesTest, ZonesEqualThePapersMaskAlgebra) {
  std::mt19937 rng(31);
  const WorkspaceGrid grid = centredGrid();
  const RobotModel model(RobotConfig{});
  const ObjectConfig part =
      carriedPart({0.25, 0.15, 0.3}, {0.05, 0, 0.2},
                  Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()));
  ZoneConfig config;
  config.robot_margin = 0.08;
  config.danger_margin = 0.3;
  config.disk_segments = 24;
  const double w = config.robot_margin;
  const double wd = config.robot_margin + config.danger_margin;
  const int n = config.disk_segments;
  for (int trial = 0; trial < 40; ++trial) {
    const RobotBody body = model.bodyAt(randomJoints(rng), trial % 2 ? &part : nullptr);
    const Zones z = computeZones(grid, body, config);
    const Mask zr = robotMask(grid, body, w, n) | objectMask(grid, body, w, n);
    const Mask zd = (robotMask(grid, body, wd, n) | objectMask(grid, body, wd, n)) - zr;
    EXPECT_TRUE(z.robot == zr) << trial;
    EXPECT_TRUE(z.danger == zd) << trial;
    EXPECT_TRUE(z.human == ~(zr | zd)) << trial;
  }
}

TEST(ZonesTest, RobotZoneCoversTheBodysTopView) {
  std::mt19937 rng(23);
  const WorkspaceGrid grid = centredGrid();
  const RobotModel model(RobotConfig{});
  ZoneConfig config;
  config.robot_margin = 0.02;  // small, so that a capsule left out would show
  for (int trial = 0; trial < 30; ++trial) {
    const RobotBody body = model.bodyAt(randomJoints(rng));
    const Mask zr = computeZones(grid, body, config).robot;
    int under = 0;
    for (int i = 0; i < grid.size(); ++i) {
      const Cell cell = grid.cellAt(i);
      if (!underBody(body, grid.center(cell))) continue;
      ++under;
      EXPECT_TRUE(zr.at(i)) << "cell " << cell.ix << "," << cell.iy << " trial " << trial;
    }
    EXPECT_GT(under, 100);
  }
}

TEST(ZonesTest, RobotZoneContainsSampledSurfacePoints) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const WorkspaceGrid grid = centredGrid();
  const RobotModel model(RobotConfig{});
  for (int trial = 0; trial < 20; ++trial) {
    const RobotBody body = model.bodyAt(randomJoints(rng));
    const Mask zr = computeZones(grid, body, ZoneConfig{}).robot;
    for (const auto& c : body.links) {
      for (int i = 0; i < 200; ++i) {
        const Eigen::Vector3d dir =
            Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
        const Eigen::Vector3d p = c.a + unit(rng) * (c.b - c.a) + c.radius * dir;
        const auto cell = grid.cellOf(p.x(), p.y());
        if (cell) {
          EXPECT_TRUE(zr.get(cell->ix, cell->iy)) << p.transpose();
        }
      }
    }
  }
}

TEST(ZonesTest, CarriedObjectEnlargesTheRobotZone) {
  const WorkspaceGrid grid = centredGrid();
  const RobotModel model(RobotConfig{});
  const JointVector q = {0.4, -0.8, 1.2, -1.9, -1.5707963, 0.0};  // flange pointing down
  ObjectConfig panel;
  panel.size = Eigen::Vector3d(0.7, 0.05, 0.02);  // a long panel, wider than the gripper
  panel.T_tool_object = Eigen::Translation3d(0, 0, 0.16) * Eigen::AngleAxisd::Identity();
  const RobotBody bare = model.bodyAt(q);
  const RobotBody loaded = model.bodyAt(q, &panel);
  ZoneConfig config;
  const Zones without = computeZones(grid, bare, config);
  const Zones with = computeZones(grid, loaded, config);
  EXPECT_GT(with.robot.count(), without.robot.count());
  EXPECT_EQ((without.robot - with.robot).count(), 0);  // only ever grows
  bool some_corner_was_outside = false;
  for (const auto& corner : loaded.objectControlPoints()) {
    const auto cell = grid.cellOf(corner.x(), corner.y());
    ASSERT_TRUE(cell.has_value());
    EXPECT_TRUE(with.robot.get(cell->ix, cell->iy));
    some_corner_was_outside |= !without.robot.get(cell->ix, cell->iy);
  }
  EXPECT_TRUE(some_corner_was_outside);
  const Mask obj = objectMask(grid, loaded, config.robot_margin);
  EXPECT_TRUE(obj.any());
  EXPECT_EQ((obj - with.robot).count(), 0);
  EXPECT_FALSE(objectMask(grid, bare, config.robot_margin).any());
  expectPartition(with, grid.size());
}

// A quarter turn of the base joint turns the zones by a quarter turn about the base axis. The grid
// is centred on the base and the disks' polygons have 32 sides, so cells map onto cells.
TEST(ZonesTest, ZonesMoveWithTheRobot) {
  const WorkspaceGrid grid = centredGrid();
  const RobotModel model(RobotConfig{});
  const JointVector q = {0.1, -0.9, 1.3, -0.6, 0.8, 0.2};
  JointVector turned = q;
  turned[0] += kPi / 2;
  const Zones a = computeZones(grid, model.bodyAt(q), ZoneConfig{});
  const Zones b = computeZones(grid, model.bodyAt(turned), ZoneConfig{});
  const int w = grid.width();
  int mismatched = 0;
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      // (x, y) -> (-y, x) in cells of a grid centred on the origin.
      const int jx = w - 1 - iy;
      const int jy = ix;
      mismatched += a.robot.get(ix, iy) != b.robot.get(jx, jy) ? 1 : 0;
      mismatched += a.danger.get(ix, iy) != b.danger.get(jx, jy) ? 1 : 0;
    }
  }
  EXPECT_LE(mismatched, a.robot.count() / 100);
  EXPECT_FALSE(a.robot == b.robot);
  // And a translated capsule moves its zone by as many cells.
  const RobotBody one = singleCapsule({0.1, 0.1, 0}, {0.1, 0.1, 0.5}, 0.05);
  const RobotBody moved = singleCapsule({0.3, -0.2, 0}, {0.3, -0.2, 0.5}, 0.05);
  const Mask m1 = robotMask(grid, one, 0.1);
  const Mask m2 = robotMask(grid, moved, 0.1);
  EXPECT_EQ(m1.count(), m2.count());
  for (int i = 0; i < grid.size(); ++i) {
    if (!m1.at(i)) continue;
    const Cell c = grid.cellAt(i);
    EXPECT_TRUE(m2.get(c.ix + 20, c.iy - 30));
  }
}

TEST(ZonesTest, EmptyBodyLeavesEverythingToTheHuman) {
  const WorkspaceGrid grid = centredGrid();
  const Zones z = computeZones(grid, RobotBody{}, ZoneConfig{});
  EXPECT_FALSE(z.robot.any());
  EXPECT_FALSE(z.danger.any());
  EXPECT_EQ(z.human.count(), grid.size());
}

TEST(ZonesTest, RobotOffTheGridIsClipped) {
  const WorkspaceGrid grid = centredGrid();
  const RobotBody body = singleCapsule({1.25, 0, 0}, {1.25, 0, 0.5}, 0.05);
  const Zones z = computeZones(grid, body, ZoneConfig{});
  EXPECT_TRUE(z.robot.any());  // 10 cm of the 15 cm zone radius reach into the grid
  expectPartition(z, grid.size());
}

TEST(ZonesTest, RejectsBadConfig) {
  const WorkspaceGrid grid = centredGrid();
  const RobotBody body = singleCapsule({0, 0, 0}, {0, 0, 0.5}, 0.05);
  ZoneConfig zero_margin;
  zero_margin.robot_margin = 0.0;
  EXPECT_THROW(computeZones(grid, body, zero_margin), std::invalid_argument);
  ZoneConfig negative_danger;
  negative_danger.danger_margin = -0.1;
  EXPECT_THROW(computeZones(grid, body, negative_danger), std::invalid_argument);
  ZoneConfig few_segments;
  few_segments.disk_segments = 6;
  EXPECT_THROW(computeZones(grid, body, few_segments), std::invalid_argument);
}

// One Zones reused frame after frame (the monitor's way, no mask allocations) equals fresh zones,
// starting from masks of another size, and its bounds hold every cell of Z_r and Z_d.
TEST(ZonesTest, ReusedZonesEqualFreshOnesAndTheirBoundsHoldRobotAndDanger) {
  std::mt19937 rng(41);
  const WorkspaceGrid grid = centredGrid();
  const RobotModel model(RobotConfig{});
  const ObjectConfig part = carriedPart({0.3, 0.2, 0.1}, {0, 0, 0.15});
  Zones reused;
  reused.robot = Mask(7, 3, true);
  reused.human = Mask(7, 3);
  for (int trial = 0; trial < 40; ++trial) {
    const RobotBody body =
        trial % 9 == 8 ? RobotBody{} : model.bodyAt(randomJoints(rng), trial % 3 ? &part : nullptr);
    computeZones(grid, body, ZoneConfig{}, reused);
    const Zones fresh = computeZones(grid, body, ZoneConfig{});
    EXPECT_TRUE(reused.robot == fresh.robot) << trial;
    EXPECT_TRUE(reused.danger == fresh.danger) << trial;
    EXPECT_TRUE(reused.human == fresh.human) << trial;
    const CellBox& b = reused.bounds;
    int outside = 0;
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        const bool in_box = x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1;
        if (!in_box && !reused.human.get(x, y)) ++outside;
      }
    }
    EXPECT_EQ(outside, 0) << trial;
    EXPECT_EQ(b.empty(), !reused.robot.any() && !reused.danger.any()) << trial;
  }
}

}  // namespace
}  // namespace cellguard::geometry
