// Points a camera at the side of the table sees under the table's top (docs/monitor.md, "Views
// under the table's top"), on an exact render.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/zones.hpp"
#include "perception/height_raster.hpp"
#include "perception/self_filter.hpp"
#include "tests/perception/monitor_fixture.hpp"

namespace cellguard::perception {
namespace {

struct UnderSurface : ::testing::Test {
  MonitorSetup setup = test::engineSetup();
  geometry::WorkspaceGrid grid{setup.grid};
  geometry::RobotModel robot{setup.robot};
};

// A camera at the side of the table looks under the table's top past its edge: a slab (top at
// z = 0, 5 cm thick) over the floor at -0.75 m, seen from the two-camera cell's corner camera at
// (1.6, 2.2, 2.0) m. Its rays that pass the table's +x edge (x = 1.2) reach the floor under the
// top at x in [1.05, 1.2], those that pass its +y edge (y = 1.35) at y in [1.03, 1.35], in cells
// where the top's own points (about one per 1.5 cells there) do not always land. No noise.
// - Before the background is known, those cells read the floor (-0.75): points are kept as seen.
// - Once the background says the top stands there, the floor under it is dropped: those cells
//   are unseen (never robot-hidden), every other cell reads as before, the floor beside the
//   table included.
// - Cells the background did not measure (observed 0) keep the floor readings.
TEST_F(UnderSurface, PointsSeenUnderTheTablesTopAreDroppedOnceTheTopIsKnown) {
  test::Scene base;
  base.table_height = -0.75;                                       // the floor
  base.boxes.push_back({{-1.2, -0.55, -0.05}, {1.2, 1.35, 0.0}});  // the table top
  const geometry::PinholeCamera corner(
      test::lookingAt(setup.camera, "corner", {1.6, 2.2, 2.0}, {0.0, 0.3, 0.0}));
  const test::Renderer renderer(corner, base);
  const geometry::RobotBody body = robot.bodyAt(test::reachPose(0.0));
  const DepthFrame f = renderer.render(test::Scene{}, 0, 0.0, 0.0);
  const geometry::Zones zones = geometry::computeZones(grid, body, setup.zones);
  SelfFilter filter(grid, selfFilterPadding(setup.monitor.self_filter, setup.monitor.fail_safe));
  filter.setBody(body, zones.robot);
  Rasteriser rasteriser(grid, corner, setup.table_height, setup.max_height);
  HeightRaster before, after, unmeasured;
  rasteriser.rasterise(f, filter, before);

  std::vector<float> background(static_cast<size_t>(grid.size()));
  std::vector<std::uint8_t> observed(background.size(), 1), band_unobserved(background.size(), 1);
  for (int c = 0; c < grid.size(); ++c) {
    const Eigen::Vector2d p = grid.center(grid.cellAt(c));
    const bool top = std::abs(p.x()) < 1.2 && p.y() > -0.55 && p.y() < 1.35;
    background[static_cast<size_t>(c)] = top ? 0.0f : -0.75f;
    if (top && (p.x() > 1.0 || p.y() > 1.0)) band_unobserved[static_cast<size_t>(c)] = 0;
  }
  rasteriser.setBackground(background, observed);
  rasteriser.rasterise(f, filter, after);
  rasteriser.setBackground(background, band_unobserved);
  rasteriser.rasterise(f, filter, unmeasured);

  int under = 0, beside = 0;
  for (int c = 0; c < grid.size(); ++c) {
    const size_t i = static_cast<size_t>(c);
    const Eigen::Vector2d p = grid.center(grid.cellAt(c));
    const bool top = std::abs(p.x()) < 1.2 && p.y() > -0.55 && p.y() < 1.35;
    if (top && before.known(c) && before.height[i] < -0.5f) {
      ++under;
      EXPECT_TRUE(p.x() > 1.0 || p.y() > 1.0) << c;  // only past the edges it looks over
      EXPECT_TRUE(after.unseen(c)) << c;
      EXPECT_FALSE(after.hidden[i]) << c;
      EXPECT_EQ(unmeasured.height[i], before.height[i]) << c;
      continue;
    }
    ASSERT_EQ(after.known(c), before.known(c)) << c;
    if (before.known(c)) {
      ASSERT_EQ(after.height[i], before.height[i]) << c;
    }
    beside += !top && before.known(c) && before.height[i] < -0.5f ? 1 : 0;
  }
  EXPECT_GE(under, 50);
  EXPECT_GE(beside, 5000);  // the floor around the table stays a surface like any other
}

}  // namespace
}  // namespace cellguard::perception
