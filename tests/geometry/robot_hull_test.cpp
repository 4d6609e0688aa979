#include "geometry/robot_hull.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tests/support/random_joints.hpp"

namespace cellguard::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

using test::randomJoints;

ObjectConfig crate() {
  ObjectConfig part;
  part.name = "crate";
  part.size = Eigen::Vector3d(0.3, 0.2, 0.15);
  part.T_tool_object =
      Eigen::Translation3d(0.0, 0.05, 0.12) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX());
  return part;
}

// FCL's answer for single points against the analytic distance, with and without an object.
TEST(RobotHullTest, FclDistanceEqualsAnalyticDistance) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> coord(-1.3, 1.3);
  const RobotModel model(RobotConfig{});
  const ObjectConfig part = crate();
  int outside = 0;
  for (int pose = 0; pose < 20; ++pose) {
    const RobotBody body = model.bodyAt(randomJoints(rng), pose % 2 == 0 ? &part : nullptr);
    const RobotHull hull(body);
    for (int i = 0; i < 100; ++i) {
      const Eigen::Vector3d p(coord(rng), coord(rng), coord(rng));
      const double expected = std::max(body.signedDistance(p), 0.0);
      EXPECT_NEAR(hull.distance({p}), expected, 1e-6) << p.transpose();
      outside += expected > 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(outside, 1000);  // most samples are outside, so distances really are compared
}

// Points close to the surface, where an error in the capsule's placement would show most.
TEST(RobotHullTest, FclDistanceMatchesNearTheSurface) {
  std::mt19937 rng(99);
  std::normal_distribution<double> noise(0.0, 0.03);
  const RobotModel model(RobotConfig{});
  const ObjectConfig part = crate();
  for (int pose = 0; pose < 10; ++pose) {
    const RobotBody body = model.bodyAt(randomJoints(rng), &part);
    const RobotHull hull(body);
    for (const auto& c : body.controlPoints()) {
      const Eigen::Vector3d p = c + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)) * 4.0;
      EXPECT_NEAR(hull.distance({p}), std::max(body.signedDistance(p), 0.0), 1e-6);
    }
    for (const auto& c : body.objectControlPoints()) {
      const Eigen::Vector3d p = c + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      EXPECT_NEAR(hull.distance({p}), std::max(body.signedDistance(p), 0.0), 1e-6);
    }
  }
}

TEST(RobotHullTest, DistanceOfManyPointsIsTheSmallest) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(-1.5, 1.5);
  const RobotModel model(RobotConfig{});
  const RobotBody body = model.bodyAt({0.2, -1.0, 1.1, -0.5, 0.4, 0.0});
  const RobotHull hull(body);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Eigen::Vector3d> points;
    double expected = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 2000; ++i) {
      points.emplace_back(coord(rng), coord(rng), coord(rng) + 3.0);  // above the robot
      expected = std::min(expected, body.signedDistance(points.back()));
    }
    ASSERT_GT(expected, 0.0);
    EXPECT_NEAR(hull.distance(points), expected, 1e-6);
  }
}

// Points in runs of neighbours, as a change cluster gives them (a board over the arm, hands next
// to it, a scatter): skipping the runs that cannot hold the nearest point gives exactly the
// smallest distance of all points, with and without a carried object.
TEST(RobotHullTest, DistanceOfClusteredPointsIsTheSmallest) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> coord(-1.0, 1.0), step(-0.02, 0.02);
  const RobotModel model(RobotConfig{});
  const ObjectConfig part = crate();
  for (int trial = 0; trial < 30; ++trial) {
    const RobotBody body = model.bodyAt(randomJoints(rng), trial % 2 == 0 ? &part : nullptr);
    const RobotHull hull(body);
    std::vector<Eigen::Vector3d> points;
    double expected = std::numeric_limits<double>::infinity();
    Eigen::Vector3d p(coord(rng), coord(rng), coord(rng) + 0.5);
    for (int i = 0; i < 1000 + trial * 37; ++i) {
      // A walk of 1-2 cm steps with a jump now and then: runs of near and far points.
      p = i % 53 == 0 ? Eigen::Vector3d(coord(rng), coord(rng), coord(rng) + 0.5)
                      : Eigen::Vector3d(p + Eigen::Vector3d(step(rng), step(rng), step(rng)));
      points.push_back(p);
      expected = std::min(expected, std::max(body.signedDistance(p), 0.0));
    }
    EXPECT_NEAR(hull.distance(points), expected, 1e-6) << "trial " << trial;
  }
}

TEST(RobotHullTest, PointInsideGivesZero) {
  const RobotModel model(RobotConfig{});
  const JointVector q = {0.3, -1.2, 0.9, 0.1, -0.4, 1.0};
  const RobotBody body = model.bodyAt(q);
  const RobotHull hull(body);
  for (const auto& frame : model.kinematics().linkFrames(q)) {
    EXPECT_EQ(hull.distance({frame.translation()}), 0.0);
  }
  const Eigen::Vector3d far(5, 5, 5);
  EXPECT_EQ(hull.distance({far, body.links[2].a}), 0.0);
  EXPECT_GT(hull.distance({far}), 6.0);
}

TEST(RobotHullTest, NoPointsOrNoBodyGiveInfinity) {
  const RobotHull hull(RobotModel(RobotConfig{}).bodyAt({0, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(std::isinf(hull.distance({})));
  const RobotHull empty{RobotBody{}};
  EXPECT_TRUE(std::isinf(empty.distance({Eigen::Vector3d::Zero()})));
  EXPECT_TRUE(std::isinf(empty.distanceToSphere(Eigen::Vector3d::Zero(), 0.1)));
}

TEST(RobotHullTest, SphereDistance) {
  RobotBody body;
  body.links.push_back({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 1), 0.1});
  OrientedBox box;
  box.pose = Eigen::Translation3d(2, 0, 0) * Eigen::AngleAxisd(kPi / 4, Eigen::Vector3d::UnitZ());
  box.half_extents = Eigen::Vector3d(0.1, 0.1, 0.1);
  body.object = box;
  const RobotHull hull(body);
  EXPECT_NEAR(hull.distanceToSphere(Eigen::Vector3d(0.5, 0, 0.5), 0.1), 0.3, 1e-9);
  EXPECT_NEAR(hull.distanceToSphere(Eigen::Vector3d(0, 0, 1.5), 0.2), 0.2, 1e-9);
  EXPECT_NEAR(hull.distanceToSphere(Eigen::Vector3d(2, 0, 0.6), 0.1), 0.4, 1e-9);
  // Towards the box's rotated corner: it sits at x = 2 - 0.1·√2.
  EXPECT_NEAR(hull.distanceToSphere(Eigen::Vector3d(1.5, 0, 0), 0.05),
              2.0 - 0.1 * std::sqrt(2.0) - 1.5 - 0.05, 1e-9);
  EXPECT_EQ(hull.distanceToSphere(Eigen::Vector3d(0.15, 0, 0.5), 0.1), 0.0);
  EXPECT_EQ(hull.distanceToSphere(Eigen::Vector3d(0, 0, 0.5), 0.01), 0.0);
  EXPECT_EQ(hull.distanceToSphere(Eigen::Vector3d(2, 0, 0), 0.5), 0.0);
}

TEST(RobotHullTest, ZeroLengthCapsuleIsASphere) {
  RobotBody body;
  body.links.push_back({Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 2, 3), 0.25});
  const RobotHull hull(body);
  EXPECT_NEAR(hull.distance({Eigen::Vector3d(1, 2, 4)}), 0.75, 1e-9);
  EXPECT_NEAR(hull.distanceToSphere(Eigen::Vector3d(1, 3, 3), 0.25), 0.5, 1e-9);
  EXPECT_EQ(hull.distance({Eigen::Vector3d(1, 2.1, 3)}), 0.0);
}

TEST(RobotHullTest, IsMovable) {
  RobotBody body;
  body.links.push_back({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), 0.1});
  RobotHull first(body);
  RobotHull second(std::move(first));
  EXPECT_NEAR(second.distance({Eigen::Vector3d(0.5, 0.6, 0)}), 0.5, 1e-9);
  RobotHull third{RobotBody{}};
  third = std::move(second);
  EXPECT_NEAR(third.distance({Eigen::Vector3d(-1, 0, 0)}), 0.9, 1e-9);
}

}  // namespace
}  // namespace cellguard::geometry
