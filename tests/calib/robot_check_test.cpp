#include "calib/robot_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/exact_depth.hpp"

namespace cellguard::calib {
namespace {

geometry::CameraConfig ceilingCamera() {
  geometry::CameraConfig c;  // 512x424, f 366: a Kinect V2 depth camera
  const Eigen::Vector3d eye(1.3, -1.1, 1.5), target(0.2, 0.0, 0.35);
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  c.T_robot_camera.linear() << x, z.cross(x), z;
  c.T_robot_camera.translation() = eye;
  return c;
}

// The robot's capsules and the table (top at z = 0) rendered exactly, as depth in mm.
std::vector<uint16_t> renderDepth(const geometry::CameraConfig& cam,
                                  const geometry::RobotBody& body) {
  return test::exactDepth(cam, body, {0.3, 0, -0.02}, {1.6, 1.4, 0.04});
}

class RobotCheck : public ::testing::Test {
 protected:
  geometry::RobotBody body =
      geometry::RobotModel(geometry::RobotConfig{}).bodyAt({0.3, -1.2, 1.4, -1.7, -1.57, 0.0});
  geometry::CameraConfig camera = ceilingCamera();
  std::vector<uint16_t> depth = renderDepth(camera, body);
  RobotCheckOptions options = [] {
    RobotCheckOptions o;
    o.min_z = 0.02;  // drop the table around the base
    return o;
  }();
};

TEST_F(RobotCheck, PassesWithTheTrueCameraPose) {
  const RobotCheckResult r = checkRobotSurface(depth, camera, body, options);
  std::printf("%s\n", r.summary.c_str());
  EXPECT_TRUE(r.pass);
  EXPECT_GT(r.points, 2000);
  EXPECT_LT(r.median_m, 0.002);  // exact rendering: only the 1 mm depth quantisation remains
  EXPECT_LT(r.p95_m, 0.005);
  EXPECT_LT(r.offset.norm(), 0.002);
}

TEST_F(RobotCheck, FailsWithTheCameraShiftedByThreeCentimetres) {
  for (const Eigen::Vector3d& shift :
       {Eigen::Vector3d(0.03, 0, 0), Eigen::Vector3d(0, 0.03, 0), Eigen::Vector3d(0, 0, 0.03)}) {
    geometry::CameraConfig wrong = camera;
    wrong.T_robot_camera.pretranslate(shift);
    const RobotCheckResult r = checkRobotSurface(depth, wrong, body, options);
    std::printf("shift (%.2f, %.2f, %.2f): %s\n", shift.x(), shift.y(), shift.z(),
                r.summary.c_str());
    EXPECT_FALSE(r.pass);
    // Along a link axis the distances barely change; the best-fit offset still shows the shift.
    EXPECT_NEAR(r.offset.norm(), 0.03, 0.01);
  }
}

TEST_F(RobotCheck, FailsWhenTheRobotIsNotInView) {
  const std::vector<uint16_t> empty(depth.size(), 0);
  const RobotCheckResult r = checkRobotSurface(empty, camera, body, options);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.points, 0);
  EXPECT_NE(r.summary.find("too few points"), std::string::npos);
}

}  // namespace
}  // namespace cellguard::calib
