// SelfFilter::setBody called frame after frame (it clears only the columns the previous body
// marked) must leave the filter as a fresh one would be: the same answer for every point, here
// points anywhere in the workspace and points near the links.

#include "perception/self_filter.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "geometry/zones.hpp"

namespace cellguard::perception {
namespace {

TEST(SelfFilter, AReusedFilterAnswersLikeAFreshOne) {
  geometry::GridConfig g;
  g.origin_x = -1.1;
  g.origin_y = -0.9;
  g.width = 220;
  g.height = 200;
  const geometry::WorkspaceGrid grid(g);
  const geometry::RobotModel model(geometry::RobotConfig{});
  geometry::ObjectConfig part;
  part.size = Eigen::Vector3d(0.3, 0.2, 0.1);
  part.T_tool_object = Eigen::Translation3d(0, 0, 0.15) * Eigen::AngleAxisd::Identity();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-3.14, 3.14);
  std::uniform_real_distribution<float> x(-1.1f, 1.1f), y(-0.9f, 1.1f), z(-0.1f, 1.2f);
  SelfFilter reused(grid, 0.04);
  for (int frame = 0; frame < 12; ++frame) {
    geometry::JointVector q;
    for (auto& v : q) v = angle(rng);
    const geometry::RobotBody body =
        frame % 5 == 4 ? geometry::RobotBody{} : model.bodyAt(q, frame % 2 ? &part : nullptr);
    const geometry::Mask zone = geometry::computeZones(grid, body, {}).robot;
    reused.setBody(body, zone);
    SelfFilter fresh(grid, 0.04);
    fresh.setBody(body, zone);
    // Points anywhere, and points near the links, where some are the robot.
    std::vector<Eigen::Vector3f> points;
    for (int i = 0; i < 2000; ++i) points.emplace_back(x(rng), y(rng), z(rng));
    std::uniform_real_distribution<float> near(-0.12f, 0.12f);
    for (const auto& link : body.links) {
      for (int i = 0; i < 100; ++i) {
        points.push_back((i % 2 ? link.a : link.b).cast<float>() +
                         Eigen::Vector3f(near(rng), near(rng), near(rng)));
      }
    }
    int robot = 0;
    for (const Eigen::Vector3f& p : points) {
      const auto cell = grid.cellOf(p.x(), p.y());
      if (!cell) continue;
      const int c = grid.index(*cell);
      ASSERT_EQ(reused.isRobot(c, p), fresh.isRobot(c, p)) << frame;
      robot += fresh.isRobot(c, p) ? 1 : 0;
    }
    EXPECT_EQ(robot > 0, !body.links.empty()) << frame;
  }
}

}  // namespace
}  // namespace cellguard::perception
