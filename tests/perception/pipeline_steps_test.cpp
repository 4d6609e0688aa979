// Steps 1-3 on exact synthetic renders: deprojection, self-filter, height raster.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "geometry/zones.hpp"
#include "perception/height_raster.hpp"
#include "perception/self_filter.hpp"
#include "tests/perception/monitor_fixture.hpp"
#include "tests/support/cloud_raster.hpp"
#include "tests/support/deprojector.hpp"

namespace cellguard::perception {
namespace {

using test::engineSetup;

struct Steps : ::testing::Test {
  MonitorSetup setup = engineSetup();
  geometry::PinholeCamera camera{setup.camera};
  geometry::WorkspaceGrid grid{setup.grid};
  geometry::RobotModel robot{setup.robot};
};

TEST_F(Steps, DeprojectionMatchesTheCameraModelAndMarksInvalidDepthNaN) {
  DepthFrame f;
  f.width = camera.width();
  f.height = camera.height();
  f.depth_mm.assign(static_cast<size_t>(f.width * f.height), 2500);
  f.depth_mm[0] = 0;      // no measurement
  f.depth_mm[1] = 100;    // nearer than min_range
  f.depth_mm[2] = 60000;  // farther than max_range
  Cloud cloud;
  Deprojector(camera).deproject(f, cloud);
  ASSERT_EQ(cloud.width, static_cast<unsigned>(f.width));
  ASSERT_EQ(cloud.height, static_cast<unsigned>(f.height));
  EXPECT_FALSE(cloud.is_dense);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isnan(cloud.points[static_cast<size_t>(i)].x));
  for (const int u : {3, 100, 511}) {
    for (const int v : {0, 212, 423}) {
      const Eigen::Vector3d want = camera.deproject(u, v, 2.5);
      const auto& p = cloud.at(u, v);
      EXPECT_NEAR(p.x, want.x(), 1e-4);
      EXPECT_NEAR(p.y, want.y(), 1e-4);
      EXPECT_NEAR(p.z, want.z(), 1e-4);
    }
  }
}

TEST_F(Steps, SelfFilterRemovesPointsWithinPaddingOnlyInsideTheRobotZone) {
  const geometry::RobotBody body = robot.bodyAt(test::reachPose(0.0));
  const geometry::Zones zones = geometry::computeZones(grid, body, setup.zones);
  const double pad = selfFilterPadding(setup.monitor.self_filter, setup.monitor.fail_safe);
  EXPECT_DOUBLE_EQ(pad, 0.02 + 1.0 * 0.02);
  SelfFilter filter(grid, pad);
  filter.setBody(body, zones.robot);
  const geometry::Capsule& fore = body.links[4];
  const Eigen::Vector3d mid = 0.5 * (fore.a + fore.b);
  const Eigen::Vector3d side = (fore.b - fore.a).cross(Eigen::Vector3d::UnitZ()).normalized();
  auto test = [&](const Eigen::Vector3d& p) {
    const int cell = grid.index(*grid.cellOf(p.x(), p.y()));
    return filter.isRobot(cell, p.cast<float>());
  };
  EXPECT_TRUE(test(mid));
  EXPECT_TRUE(test(mid + side * (fore.radius + pad - 0.005)));
  EXPECT_FALSE(test(mid + side * (fore.radius + pad + 0.005)));
  // Outside Z_r nothing is tested, whatever the point: the body lies inside Z_r.
  geometry::Mask none(grid.width(), grid.height());
  filter.setBody(body, none);
  EXPECT_FALSE(test(mid));
}

// The quick rejections in front of the exact part tests (the padded body's bounding box, each
// column's lowest part) never change the answer: on random points around the body, with and
// without a carried object, isRobot is exactly "inside the body grown by the padding, in Z_r"
// (points within 0.1 mm of that surface are left out: float against double).
TEST_F(Steps, SelfFilterQuickRejectionsNeverChangeTheAnswer) {
  ASSERT_FALSE(setup.objects.empty());
  const double pad = selfFilterPadding(setup.monitor.self_filter, setup.monitor.fail_safe);
  std::mt19937 rng(11);
  for (const bool carrying : {false, true}) {
    const geometry::RobotBody body =
        robot.bodyAt(test::reachPose(0.3), carrying ? &setup.objects.front() : nullptr);
    const geometry::RobotBody grown = body.inflated(pad);
    const geometry::Zones zones = geometry::computeZones(grid, body, setup.zones);
    SelfFilter filter(grid, pad);
    filter.setBody(body, zones.robot);
    std::uniform_real_distribution<double> x(-0.9, 0.9), y(-0.7, 0.9), z(-0.1, 1.2);
    int inside = 0, tested = 0;
    for (int k = 0; k < 200000; ++k) {
      const Eigen::Vector3d p(x(rng), y(rng), z(rng));
      const double d = grown.signedDistance(p);
      if (std::abs(d) < 1e-4) continue;
      const int cell = grid.index(*grid.cellOf(p.x(), p.y()));
      const bool want = d < 0.0 && zones.robot.at(cell);
      ASSERT_EQ(filter.isRobot(cell, p.cast<float>()), want)
          << "carrying " << carrying << " point " << p.transpose() << " distance " << d;
      inside += want ? 1 : 0;
      ++tested;
    }
    EXPECT_GT(inside, 1000) << "carrying " << carrying;
    EXPECT_GT(tested, 190000);
  }
}

// Set-ups built in code that the rasteriser cannot serve are refused, not half-served: depths
// beyond 32.767 m (compared as 16-bit mm) and grids of 2^24 cells or more (cell indices in floats).
TEST_F(Steps, RasteriserRefusesRangesAndGridsItCannotServe) {
  geometry::CameraConfig far = setup.camera;
  far.max_range = 40.0;
  EXPECT_THROW(Rasteriser(grid, geometry::PinholeCamera(far), setup.table_height, setup.max_height),
               std::invalid_argument);
  geometry::GridConfig huge = setup.grid;
  huge.width = 4096;
  huge.height = 4096;
  EXPECT_THROW(
      Rasteriser(geometry::WorkspaceGrid(huge), camera, setup.table_height, setup.max_height),
      std::invalid_argument);
}

TEST_F(Steps, RasterKeepsTheHighestPointAndMarksUnknownAndRobotHiddenCells) {
  test::Scene base;
  base.boxes.push_back(test::handBox(0.5, 0.6, 0.2, 0.1));
  const test::Renderer renderer(camera, base);
  const geometry::RobotBody body = robot.bodyAt(test::reachPose(0.0));
  test::Scene scene;
  scene.addRobot(body);
  DepthFrame f = renderer.render(scene, 0, 0.0, 0.0);
  // A dead patch of pixels: cells with no valid point are unknown, not "table".
  for (int v = 300; v < 320; ++v)
    for (int u = 400; u < 420; ++u) f.depth_mm[static_cast<size_t>(v * f.width + u)] = 0;
  const geometry::Zones zones = geometry::computeZones(grid, body, setup.zones);
  SelfFilter filter(grid, selfFilterPadding(setup.monitor.self_filter, setup.monitor.fail_safe));
  filter.setBody(body, zones.robot);
  Cloud cloud;
  Deprojector(camera).deproject(f, cloud);
  HeightRaster raster;
  rasterise(Rasteriser(grid, camera, setup.table_height, setup.max_height), cloud, filter, raster);
  EXPECT_GT(raster.robot_points, 1000);
  const int box_cell = grid.index(*grid.cellOf(0.5, 0.6));
  EXPECT_NEAR(raster.height[static_cast<size_t>(box_cell)], 0.1, 0.003);
  const pcl::PointXYZ& top =
      cloud.points[static_cast<size_t>(raster.source[static_cast<size_t>(box_cell)])];
  EXPECT_NEAR(top.z, 0.1, 0.003);
  int hidden = 0, unknown = 0, robot_left = 0;
  for (int c = 0; c < grid.size(); ++c) {
    hidden += raster.hidden[static_cast<size_t>(c)];
    unknown += (!raster.known(c) && !raster.hidden[static_cast<size_t>(c)]) ? 1 : 0;
    // Nothing of the robot survives the filter: every seen cell in Z_r is table height.
    if (raster.known(c) && zones.robot.at(c) && raster.height[static_cast<size_t>(c)] > 0.01f)
      ++robot_left;
  }
  EXPECT_GT(hidden, 500);   // under and behind the arm
  EXPECT_GT(unknown, 100);  // the dead pixels
  EXPECT_EQ(robot_left, 0);
  const auto dead = camera.deproject(410, 310, 2.5);
  const int dead_cell = grid.index(*grid.cellOf(dead.x(), dead.y()));
  EXPECT_TRUE(raster.unseen(dead_cell));
  EXPECT_FALSE(raster.hidden[static_cast<size_t>(dead_cell)]);
}

// The shadow test against the modelled surface, and occlusion. The scene: the floor at -0.75 m,
// a table top (z 0) ending at x = 0.3, a 0.5 m tall static box on it, and a robot capsule at
// z = 0.3 over the floor past the table's edge; no noise.
// - Floor cells in the capsule's shadow are robot-hidden once the rasteriser knows the floor is
//   their background (setBackground): the pixel imaging the floor there sees the robot. With
//   the table plane as the background (no setBackground) those cells are not robot-hidden.
// - Table cells behind the tall box are occluded (their surface pixel has a valid, non-robot
//   depth) and not robot-hidden; only when the depth frame is passed.
// - Cells whose surface pixel reads 0 (a dead patch) are neither; seen cells are neither.
// - Cells the background never saw (observed 0: an assumed surface) are judged by no pixel:
//   neither robot-hidden there nor occluded.
TEST_F(Steps, RasterMarksShadowsOfTheModelledSurfaceAndOcclusion) {
  test::Scene base;
  base.table_height = -0.75;                                     // the floor
  base.boxes.push_back({{-1.3, -1.0, -0.75}, {0.3, 1.2, 0.0}});  // the table top
  base.boxes.push_back({{-0.6, 0.5, 0.0}, {-0.4, 0.7, 0.5}});    // a tall static box
  const test::Renderer renderer(camera, base);
  geometry::RobotBody body;
  body.links.push_back({{0.45, 0.0, 0.3}, {0.65, 0.0, 0.3}, 0.05});
  test::Scene scene;
  scene.addRobot(body);
  DepthFrame f = renderer.render(scene, 0, 0.0, 0.0);
  const auto dead_centre = camera.project({-0.3, -0.5, 0.0});
  ASSERT_TRUE(dead_centre.has_value());
  const int du = static_cast<int>(std::lround(dead_centre->x()));
  const int dv = static_cast<int>(std::lround(dead_centre->y()));
  auto in_dead = [&](int pixel) {
    return std::abs(pixel % f.width - du) <= 12 && std::abs(pixel / f.width - dv) <= 12;
  };
  for (int i = 0; i < f.width * f.height; ++i)
    if (in_dead(i)) f.depth_mm[static_cast<size_t>(i)] = 0;

  std::vector<float> background(static_cast<size_t>(grid.size()));
  for (int c = 0; c < grid.size(); ++c) {
    const Eigen::Vector2d p = grid.center(grid.cellAt(c));
    float z = p.x() < 0.3 ? 0.0f : -0.75f;
    if (p.x() > -0.6 && p.x() < -0.4 && p.y() > 0.5 && p.y() < 0.7) z = 0.5f;
    background[static_cast<size_t>(c)] = z;
  }
  const geometry::Zones zones = geometry::computeZones(grid, body, setup.zones);
  SelfFilter filter(grid, selfFilterPadding(setup.monitor.self_filter, setup.monitor.fail_safe));
  filter.setBody(body, zones.robot);
  Cloud cloud;
  Deprojector(camera).deproject(f, cloud);
  Rasteriser rasteriser(grid, camera, setup.table_height, setup.max_height);
  HeightRaster table_only, raster, no_frame, unmeasured;
  rasterise(rasteriser, cloud, filter, table_only, &f);  // background: the table plane
  rasteriser.setBackground(background, std::vector<std::uint8_t>(background.size(), 0));
  rasterise(rasteriser, cloud, filter, unmeasured, &f);
  rasteriser.setBackground(background);
  rasterise(rasteriser, cloud, filter, raster, &f);
  rasterise(rasteriser, cloud, filter, no_frame);
  ASSERT_GT(raster.robot_points, 100);

  auto cellsIn = [&](double x0, double x1, double y0, double y1) {
    std::vector<int> out;
    for (int c = 0; c < grid.size(); ++c) {
      const Eigen::Vector2d p = grid.center(grid.cellAt(c));
      if (p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1) out.push_back(c);
    }
    return out;
  };
  // Floor in the capsule's shadow, beyond where robot rays meet the table plane (x < 0.8).
  const std::vector<int> shadow = cellsIn(0.85, 0.95, -0.08, -0.01);
  ASSERT_GE(shadow.size(), 50u);
  for (const int c : shadow) {
    const size_t i = static_cast<size_t>(c);
    EXPECT_TRUE(raster.unseen(c)) << c;
    EXPECT_TRUE(raster.hidden[i]) << c;
    EXPECT_FALSE(raster.occluded[i]) << c;
    EXPECT_FALSE(table_only.hidden[i]) << c;  // the table plane's pixel there sees the floor
    EXPECT_FALSE(unmeasured.hidden[i] || unmeasured.occluded[i]) << c;
  }
  // Behind the tall box (its top hides the table at x in [-0.75, -0.6], y in [0.6, 0.85]).
  const std::vector<int> behind = cellsIn(-0.73, -0.62, 0.62, 0.83);
  ASSERT_GE(behind.size(), 150u);
  for (const int c : behind) {
    const size_t i = static_cast<size_t>(c);
    EXPECT_TRUE(raster.unseen(c)) << c;
    EXPECT_TRUE(raster.occluded[i]) << c;
    EXPECT_FALSE(raster.hidden[i]) << c;
    EXPECT_FALSE(no_frame.occluded[i]) << c;
    EXPECT_TRUE(unmeasured.unseen(c) && !unmeasured.occluded[i]) << c;
  }
  // The dead patch: unseen cells whose surface pixel reads 0.
  int dead = 0;
  for (int c = 0; c < grid.size(); ++c) {
    const size_t i = static_cast<size_t>(c);
    const Eigen::Vector2d p = grid.center(grid.cellAt(c));
    const auto uv = camera.project({p.x(), p.y(), background[i]});
    if (!uv || !raster.unseen(c)) continue;
    const int pixel =
        static_cast<int>(std::lround(uv->y())) * f.width + static_cast<int>(std::lround(uv->x()));
    if (!in_dead(pixel)) continue;
    ++dead;
    EXPECT_FALSE(raster.hidden[i]) << c;
    EXPECT_FALSE(raster.occluded[i]) << c;
  }
  EXPECT_GE(dead, 100);
  // Seen cells are neither; without the frame nothing is occluded.
  int seen = 0;
  for (int c = 0; c < grid.size(); ++c) {
    const size_t i = static_cast<size_t>(c);
    if (raster.known(c)) {
      ++seen;
      ASSERT_FALSE(raster.hidden[i] || raster.occluded[i]) << c;
    }
    ASSERT_FALSE(no_frame.occluded[i]) << c;
  }
  EXPECT_GT(seen, grid.size() / 2);
}

// The monitor's fused pass (Rasteriser::rasterise(frame, ...), steps 1-3 straight from the depth
// image) gives exactly what a Deprojector with the same mixed-pixel gap and the rasteriser's row
// spans followed by rasterise(rasteriser, cloud, ..., &frame) gives: heights, points, source
// pixels, hidden, occluded and the robot point count. Scene: the arm over the table, a box, a
// sphere (mixed pixels at their edges), 2 mm noise, a dead patch, a background with a raised block.
// Four frames with fresh noise go through one rasteriser (which keeps per-frame scratch state); in
// the last the arm and the sphere have moved.
void expectSameRaster(const HeightRaster& fused, const HeightRaster& two, const Cloud& cloud,
                      int cells, const std::string& what) {
  EXPECT_EQ(fused.robot_points, two.robot_points) << what;
  EXPECT_GT(two.robot_points, 1000) << what;
  int known = 0, hidden = 0, occluded = 0;
  for (int c = 0; c < cells; ++c) {
    const size_t i = static_cast<size_t>(c);
    ASSERT_EQ(fused.known(c), two.known(c)) << what << " cell " << c;
    ASSERT_EQ(fused.hidden[i], two.hidden[i]) << what << " cell " << c;
    ASSERT_EQ(fused.occluded[i], two.occluded[i]) << what << " cell " << c;
    ASSERT_EQ(fused.source[i], two.source[i]) << what << " cell " << c;
    hidden += two.hidden[i];
    occluded += two.occluded[i];
    if (!two.known(c)) continue;
    ++known;
    ASSERT_EQ(fused.height[i], two.height[i]) << what << " cell " << c;
    const pcl::PointXYZ& q = cloud.points[static_cast<size_t>(two.source[i])];
    ASSERT_LT((fused.point[i] - Eigen::Vector3f(q.x, q.y, q.z)).norm(), 1e-6f)
        << what << " cell " << c;
  }
  EXPECT_GT(known, cells / 2) << what;
  EXPECT_GT(hidden, 100) << what;
  EXPECT_GT(occluded, 10) << what;
}

TEST_F(Steps, FusedRasterisationEqualsDeprojectThenRasterise) {
  test::Scene base;
  base.boxes.push_back(test::handBox(0.5, 0.6, 0.2, 0.1));
  const test::Renderer renderer(camera, base);
  std::vector<float> background(static_cast<size_t>(grid.size()), 0.0f);
  for (int c = 0; c < grid.size(); ++c) {
    const Eigen::Vector2d p = grid.center(grid.cellAt(c));
    if (std::abs(p.x() - 0.5) < 0.1 && std::abs(p.y() - 0.6) < 0.1)
      background[static_cast<size_t>(c)] = 0.1f;
  }
  const double padding = selfFilterPadding(setup.monitor.self_filter, setup.monitor.fail_safe);
  for (const double gap : {0.0, 0.02}) {
    Rasteriser rasteriser(grid, camera, setup.table_height, setup.max_height, gap);
    rasteriser.setBackground(background);
    for (int k = 0; k < 4; ++k) {
      const bool moved = k == 3;
      const geometry::RobotBody body = robot.bodyAt(test::reachPose(moved ? 0.1 : 0.4));
      test::Scene scene;
      scene.addRobot(body);
      scene.spheres.push_back({{moved ? 0.45 : -0.4, 0.5, 0.2}, 0.08});
      DepthFrame f = renderer.render(scene, 3 + k, 0.1 + k / 30.0, 2.0, 5 + k);
      for (int v = 250; v < 270; ++v)
        for (int u = 100; u < 130; ++u) f.depth_mm[static_cast<size_t>(v * f.width + u)] = 0;
      const geometry::Zones zones = geometry::computeZones(grid, body, setup.zones);
      SelfFilter filter(grid, padding);
      filter.setBody(body, zones.robot);
      Cloud cloud;
      Deprojector(camera, {gap, rasteriser.rowSpans()}).deproject(f, cloud);
      HeightRaster two, fused;
      rasterise(rasteriser, cloud, filter, two, &f);
      rasteriser.rasterise(f, filter, fused);
      rasteriser.fillPoints(f, std::vector<std::uint8_t>(fused.height.size(), 1), fused);
      const std::string what = "gap " + std::to_string(gap) + " frame " + std::to_string(k);
      expectSameRaster(fused, two, cloud, grid.size(), what);
    }
  }
}

// The same on frames of random depths over the whole valid range and beyond, so that many points
// fall just inside or outside the kept box's faces (the fused pass sends most pixels past by a
// per-pixel depth range; it must agree with the full box test on every one of them).
TEST_F(Steps, FusedRasterisationAgreesAtTheKeptBoxFaces) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> depth_mm(0, 5200);
  const geometry::RobotBody body = robot.bodyAt(test::reachPose(0.4));
  SelfFilter filter(grid, selfFilterPadding(setup.monitor.self_filter, setup.monitor.fail_safe));
  filter.setBody(body, geometry::computeZones(grid, body, setup.zones).robot);
  for (const double gap : {0.0, 0.02}) {
    const Rasteriser rasteriser(grid, camera, setup.table_height, setup.max_height, gap);
    DepthFrame f = test::Renderer(camera, {}).render({}, 1, 0.0, 0.0, 1);
    for (auto& d : f.depth_mm) d = static_cast<std::uint16_t>(depth_mm(rng));
    Cloud cloud;
    Deprojector(camera, {gap, rasteriser.rowSpans()}).deproject(f, cloud);
    HeightRaster two, fused;
    rasterise(rasteriser, cloud, filter, two, &f);
    rasteriser.rasterise(f, filter, fused);
    int known = 0;
    for (int c = 0; c < grid.size(); ++c) {
      const size_t i = static_cast<size_t>(c);
      ASSERT_EQ(fused.source[i], two.source[i]) << "gap " << gap << " cell " << c;
      ASSERT_EQ(fused.hidden[i], two.hidden[i]) << "gap " << gap << " cell " << c;
      ASSERT_EQ(fused.occluded[i], two.occluded[i]) << "gap " << gap << " cell " << c;
      if (two.known(c)) ++known;
    }
    EXPECT_EQ(fused.robot_points, two.robot_points);
    EXPECT_GT(known, 1000) << "gap " << gap;
  }
}

}  // namespace
}  // namespace cellguard::perception
