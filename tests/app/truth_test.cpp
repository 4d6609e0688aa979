#include "app/sim/truth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/sim/simulator.hpp"
#include "tests/app/sim_support.hpp"

namespace cellguard::sim {
namespace {

using Eigen::Vector3d;

TEST(TruthTest, Distance3DMatchesHandComputedConfigurations) {
  geometry::RobotBody robot;
  robot.links = {{Vector3d(0, 0, 0), Vector3d(0, 0, 1), 0.08}};
  // Skew segments: a horizontal forearm along x at y = 0.5, z = 0.4 is 0.5 from the link's axis.
  EXPECT_NEAR(distance3D({{Vector3d(-1, 0.5, 0.4), Vector3d(1, 0.5, 0.4), 0.05}}, robot),
              0.5 - 0.08 - 0.05, 1e-9);
  // Above the link's top end: 0.3 from (0, 0, 1) straight up.
  EXPECT_NEAR(distance3D({{Vector3d(0, 0, 1.3), Vector3d(0, 0, 1.8), 0.04}}, robot),
              0.3 - 0.08 - 0.04, 1e-9);
  // In top view it overlaps the link; in 3-D it is well clear.
  EXPECT_EQ(distanceXY({{Vector3d(0, 0, 1.3), Vector3d(0, 0, 1.8), 0.04}}, robot), 0.0);
  // Overlapping capsules are 0 apart.
  EXPECT_EQ(distance3D({{Vector3d(0.1, 0, 0.5), Vector3d(0.5, 0, 0.5), 0.05}}, robot), 0.0);
  // The carried box (0.4..0.6, 0.4..0.6, 0.25..0.35): a hand above its corner (0.6, 0.6, 0.35).
  geometry::OrientedBox box;
  box.pose.translation() = Vector3d(0.5, 0.5, 0.3);
  box.half_extents = Vector3d(0.1, 0.1, 0.05);
  robot.object = box;
  EXPECT_NEAR(distance3D({{Vector3d(0.7, 0.7, 0.45), Vector3d(0.9, 0.9, 0.45), 0.05}}, robot),
              std::sqrt(0.01 + 0.01 + 0.01) - 0.05, 1e-9);
  EXPECT_EQ(distance3D({}, robot), std::numeric_limits<double>::infinity());
}

// A capsule crossing the table top (z = 0): only its part above the top marks cells.
TEST(TruthTest, MaskAboveTheTableTopDropsTheBodyBelowIt) {
  geometry::GridConfig g;
  g.origin_x = -0.5;
  g.origin_y = -0.5;
  g.cell_size = 0.01;
  g.width = 100;
  g.height = 100;
  const geometry::WorkspaceGrid grid(g);
  // A thigh from (0, 0, 0.2) slanting down to (0.3, 0, -0.4), radius 0.05: above z = 0 only for
  // x <= 0.1 + the cap's reach (0.05 · √(1 + 0.5²) ≈ 0.056 along x beyond the crossing).
  const std::vector<geometry::Capsule> thigh{{Vector3d(0, 0, 0.2), Vector3d(0.3, 0, -0.4), 0.05}};
  geometry::Mask full(grid.width(), grid.height()), above(grid.width(), grid.height());
  rasteriseCapsulesXY(grid, thigh, full);
  rasteriseCapsulesXY(grid, thigh, above, 0.0);
  const auto cell = [&](double x, double y) { return *grid.cellOf(x, y); };
  const auto has = [&](const geometry::Mask& m, double x) {
    const auto c = cell(x, 0.003);
    return m.get(c.ix, c.iy);
  };
  EXPECT_TRUE(has(full, 0.305));
  EXPECT_FALSE(has(above, 0.305));
  EXPECT_TRUE(has(above, 0.005));
  EXPECT_TRUE(has(above, 0.135));   // the round end above the table, beyond the crossing
  EXPECT_FALSE(has(above, 0.175));  // below the top
  EXPECT_GT(above.count(), 0.4 * full.count());  // about 0.21 of its 0.40 m length
  EXPECT_LT(above.count(), 0.6 * full.count());
  // Wholly above: the same cells as without the plane; wholly below: none.
  geometry::Mask high(grid.width(), grid.height()), high_full(grid.width(), grid.height());
  const std::vector<geometry::Capsule> arm{
      {Vector3d(-0.2, 0.1, 0.3), Vector3d(0.2, -0.1, 0.5), 0.05}};
  rasteriseCapsulesXY(grid, arm, high, 0.0);
  rasteriseCapsulesXY(grid, arm, high_full);
  EXPECT_EQ(high, high_full);
  geometry::Mask low(grid.width(), grid.height());
  rasteriseCapsulesXY(grid, {{Vector3d(-0.2, 0, -0.3), Vector3d(0.2, 0, -0.2), 0.05}}, low, 0.0);
  EXPECT_EQ(low.count(), 0);
}

// A small scene: the arm swings its tool from (-0.3, 0.4) to (0.3, 0.4) (linear in joint space:
// an arc through (0, 0.5)) while the person's right hand waits in its path, open loop (the robot
// never stops). The truth records the touch as contact while the arm moves, and the 3-D distance is
// 0 exactly then.
TEST(TruthTest, ScriptedContactIsRecordedWhileTheArmMoves) {
  config::ScenarioConfig s = test::scenario("empty_cell");
  s.duration = 5.0;
  s.mode = "open_loop";
  s.robot.repeat = false;
  s.robot.trajectory.clear();
  config::WaypointConfig a, b;
  a.tool = Vector3d(-0.30, 0.40, 0.25);
  a.duration = 1.0;
  b.tool = Vector3d(0.30, 0.40, 0.25);
  b.duration = 3.0;
  s.robot.trajectory = {a, b};
  s.person.present = true;
  s.person.start = {0.0, 1.05};
  config::PersonActionConfig reach;
  reach.type = "reach";
  reach.hand = "right";
  reach.to = Vector3d(0.0, 0.50, 0.25);
  reach.speed = 1.0;
  s.person.actions = {reach};
  SimOptions fast;
  fast.render = false;
  Simulator sim(s, fast);
  int contact_frames = 0, onsets = 0;
  bool before = false;
  while (!sim.done()) {
    const SimFrame f = sim.step();
    const FrameTruth& t = f.truth;
    EXPECT_EQ(t.contact, t.robot_moving && t.min_distance_m == 0.0) << "frame " << t.frame;
    EXPECT_LE(t.min_distance_xy_m, t.min_distance_m + 1e-9) << "frame " << t.frame;
    contact_frames += t.contact;
    onsets += t.contact && !before;
    before = t.contact;
  }
  EXPECT_EQ(onsets, 1);
  EXPECT_GT(contact_frames, 3);
}

}  // namespace
}  // namespace cellguard::sim
