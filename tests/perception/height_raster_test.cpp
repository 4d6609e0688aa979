// The rasteriser's judgement of unseen cells (robot-hidden, occluded) against an oracle that
// knows the scene: which pixels see the robot, and what each cell's background pixel reads.

#include "perception/height_raster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "geometry/zones.hpp"
#include "perception/self_filter.hpp"
#include "tests/perception/monitor_fixture.hpp"
#include "tests/support/synthetic_scene.hpp"

namespace cellguard::perception {
namespace {

// The scene: a measured floor 0.5 m below the table plane (so the robot's shadows on it are
// found through the background's surface pixels, not the table plane's), two 0.6 m tall boxes
// standing on it (not in the background: they hide the floor behind them) and a robot capsule
// 0.3 m above the table plane. No noise, so the oracle is exact.
struct Judging : ::testing::Test {
  MonitorSetup setup = test::engineSetup();
  geometry::PinholeCamera camera{setup.camera};
  geometry::WorkspaceGrid grid{setup.grid};
  static constexpr float kFloor = -0.5f;  // [m]
  std::vector<float> floor = std::vector<float>(static_cast<size_t>(grid.size()), kFloor);
  geometry::RobotBody body;
  test::Scene base, with_robot;
  DepthFrame frame, without_robot;

  void SetUp() override {
    base.table_height = kFloor;
    base.boxes.push_back({{-0.9, 0.4, kFloor}, {-0.7, 0.6, 0.1}});
    base.boxes.push_back({{0.7, 0.5, kFloor}, {0.9, 0.7, 0.1}});
    body.links.push_back({{0.35, -0.2, 0.3}, {0.6, -0.2, 0.3}, 0.06});
    with_robot.addRobot(body);
    const test::Renderer renderer(camera, base);
    frame = renderer.render(with_robot, 0, 0.0, 0.0);
    without_robot = renderer.render({}, 0, 0.0, 0.0);
  }

  HeightRaster rasterise(const Rasteriser& rasteriser, const geometry::Mask* judge = nullptr) {
    const geometry::Zones zones = geometry::computeZones(grid, body, setup.zones);
    SelfFilter filter(grid, selfFilterPadding(setup.monitor.self_filter, setup.monitor.fail_safe));
    filter.setBody(body, zones.robot);
    HeightRaster out;
    rasteriser.rasterise(frame, filter, out, judge);
    return out;
  }

  // The pixel imaging cell c's background surface (the floor), or -1.
  int surfacePixel(int c) const {
    const Eigen::Vector2d p = grid.center(grid.cellAt(c));
    const auto uv = camera.project({p.x(), p.y(), kFloor});
    if (!uv) return -1;
    const long u = std::lround(uv->x()), v = std::lround(uv->y());
    if (u < 0 || v < 0 || u >= camera.width() || v >= camera.height()) return -1;
    return static_cast<int>(v * camera.width() + u);
  }
  bool seesRobot(int pixel) const {
    const size_t i = static_cast<size_t>(pixel);
    return frame.depth_mm[i] != 0 && frame.depth_mm[i] + 5 < without_robot.depth_mm[i];
  }
};

// Every unseen cell is robot-hidden exactly when its floor pixel sees the robot, and occluded
// exactly when that pixel reads another depth. With a mask, occluded is judged inside it only,
// and robot-hidden is the same as without.
TEST_F(Judging, UnseenCellsAreJudgedByTheirBackgroundPixelAndTheMaskLimitsOcclusionOnly) {
  Rasteriser rasteriser(grid, camera, setup.table_height, setup.max_height);
  rasteriser.setBackground(floor);
  const HeightRaster all = rasterise(rasteriser);
  geometry::Mask left(grid.width(), grid.height());
  for (int c = 0; c < grid.size(); ++c) left.setAt(c, grid.cellAt(c).ix < 150);
  const HeightRaster masked = rasterise(rasteriser, &left);
  int hidden = 0, occluded = 0, occluded_left = 0;
  for (int c = 0; c < grid.size(); ++c) {
    const size_t i = static_cast<size_t>(c);
    ASSERT_EQ(masked.hidden[i], all.hidden[i]) << c;
    ASSERT_EQ(masked.occluded[i], left.at(c) ? all.occluded[i] : 0) << c;
    const int pixel = surfacePixel(c);
    if (all.known(c) || pixel < 0) continue;
    const bool robot = seesRobot(pixel);
    // Hidden too without it: the cells of the robot's own points, seen from above.
    if (robot) {
      EXPECT_TRUE(all.hidden[i]) << c;
    }
    EXPECT_EQ(all.occluded[i] != 0, !robot && frame.depth_mm[static_cast<size_t>(pixel)] != 0) << c;
    hidden += robot;
    occluded += all.occluded[i];
    occluded_left += masked.occluded[i];
  }
  EXPECT_GT(hidden, 50);
  EXPECT_GT(occluded, 400);  // the floor behind the boxes
  EXPECT_GT(occluded_left, 50);
  EXPECT_LT(occluded_left, occluded);
  // A mask of another grid is refused, also one with as many cells in another shape.
  const geometry::Mask other(grid.width() - 1, grid.height());
  EXPECT_THROW(rasterise(rasteriser, &other), std::invalid_argument);
  ASSERT_EQ(grid.height() % 2, 0);
  const geometry::Mask reshaped(grid.width() * 2, grid.height() / 2);
  EXPECT_THROW(rasterise(rasteriser, &reshaped), std::invalid_argument);
}

// updateBackground moves a cell's judgement to its new surface pixel: a rasteriser that learnt
// one background and then another, cell by cell, judges as one that learnt the second at once.
// Both ways between the table plane and the floor, whose robot shadows differ.
TEST_F(Judging, AnUpdatedBackgroundJudgesAsOneSetAtOnce) {
  const std::vector<float> table(floor.size(), 0.0f);
  std::vector<int> cells;
  for (int c = 0; c < grid.size(); ++c) cells.push_back(c);
  std::vector<HeightRaster> wanted;
  const std::vector<float>* ways[2][2] = {{&table, &floor}, {&floor, &table}};  // from, to
  for (const auto& way : ways) {
    const std::vector<float>& from = *way[0];
    const std::vector<float>* to = way[1];
    Rasteriser at_once(grid, camera, setup.table_height, setup.max_height);
    at_once.setBackground(*to);
    Rasteriser updated(grid, camera, setup.table_height, setup.max_height);
    updated.setBackground(from);
    updated.updateBackground(cells, *to);
    const HeightRaster want = rasterise(at_once), got = rasterise(updated);
    for (int c = 0; c < grid.size(); ++c) {
      const size_t i = static_cast<size_t>(c);
      ASSERT_EQ(got.hidden[i], want.hidden[i]) << c;
      ASSERT_EQ(got.occluded[i], want.occluded[i]) << c;
    }
    wanted.push_back(want);
  }
  int differ = 0;
  for (size_t i = 0; i < floor.size(); ++i) differ += wanted[0].hidden[i] != wanted[1].hidden[i];
  EXPECT_GT(differ, 20);  // the two backgrounds' robot shadows are not the same cells
}

}  // namespace
}  // namespace cellguard::perception
