// The camera-to-camera check on exactly rendered depth: the two cameras of the engine 2cam cell
// looking at the table (top at z = 0) and the UR5's capsules at three poses. A calibration
// error is a camera analysed with another pose than the one it was rendered from.
#include "calib/camera_agreement.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "config/cell_config.hpp"
#include "tests/support/exact_depth.hpp"

namespace cellguard::calib {
namespace {

std::vector<uint16_t> renderDepth(const geometry::CameraConfig& cam,
                                  const geometry::RobotBody& body) {
  return test::exactDepth(cam, body, {0.0, 0.4, -0.025}, {2.4, 1.9, 0.05});
}

struct Rendered {
  config::CellConfig cell =
      config::loadCellConfig(config::shippedConfig("cells/engine_assembly_2cam.yaml"));
  std::vector<geometry::RobotBody> bodies;
  std::vector<std::vector<std::vector<uint16_t>>> sets;  // [set][camera]
  Rendered() {
    const geometry::RobotModel model(cell.robot);
    for (const geometry::JointVector& q :
         {geometry::JointVector{0.3, -1.2, 1.4, -1.7, -1.57, 0.0},
          geometry::JointVector{-0.8, -1.0, 1.2, -1.8, -1.57, 0.4},
          geometry::JointVector{1.6, -1.4, 1.0, -1.2, -1.57, -0.3}}) {
      bodies.push_back(model.bodyAt(q));
      sets.push_back({renderDepth(cell.cameras[0], bodies.back()),
                      renderDepth(cell.cameras[1], bodies.back())});
    }
  }
};

const Rendered& rendered() {
  static const Rendered r;
  return r;
}

// Runs the check with camera 1 analysed at `T_robot_camera * error` (error in its own frame,
// or in the robot frame when `robot_frame`).
AgreementReport check(const Eigen::Isometry3d& error, bool robot_frame = false) {
  const Rendered& r = rendered();
  std::vector<geometry::CameraConfig> cams = r.cell.cameras;
  cams[1].T_robot_camera =
      robot_frame ? error * cams[1].T_robot_camera : cams[1].T_robot_camera * error;
  CameraAgreementOptions o;
  const geometry::WorkspaceGrid grid(r.cell.workspace.grid);
  o.table.workspace_min = {-1.1, -0.55};
  o.table.workspace_max = {1.1, 1.35};
  CameraAgreement agreement(cams, grid, o);
  for (size_t i = 0; i < r.sets.size(); ++i) agreement.add(r.sets[i], {r.bodies[i], r.bodies[i]});
  return agreement.report();
}

TEST(CameraAgreement, NeedsTwoCameras) {
  const Rendered& r = rendered();
  EXPECT_THROW(CameraAgreement({r.cell.cameras[0]}, geometry::WorkspaceGrid(r.cell.workspace.grid)),
               std::invalid_argument);
}

TEST(CameraAgreement, TwoTrueCalibrationsAgree) {
  const AgreementReport r = check(Eigen::Isometry3d::Identity());
  std::printf("%s", r.text.c_str());
  ASSERT_EQ(r.pairs.size(), 1u);
  const PairAgreement& p = r.pairs[0];
  EXPECT_TRUE(r.pass);
  EXPECT_LT(std::abs(p.height_diff_m), 0.001);
  EXPECT_LT(p.angle_deg, 0.05);
  EXPECT_GT(p.common_cells, 1000);
  EXPECT_LT(p.robot_median_m, 0.005);
  EXPECT_LT(p.robot_offset.norm(), 0.006);
}

TEST(CameraAgreement, APlaneThreeCentimetresHigherFails) {
  const AgreementReport r = check(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.03)), true);
  std::printf("%s", r.text.c_str());
  const PairAgreement& p = r.pairs[0];
  EXPECT_FALSE(r.pass);
  EXPECT_FALSE(p.height_pass);
  EXPECT_NEAR(p.height_diff_m, -0.03, 0.001);
  EXPECT_LT(p.angle_deg, 0.05);
  EXPECT_NE(r.text.find("FAIL"), std::string::npos);
}

TEST(CameraAgreement, APlaneTiltedOneDegreeFails) {
  const AgreementReport r =
      check(Eigen::Isometry3d(Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d::UnitX())));
  std::printf("%s", r.text.c_str());
  const PairAgreement& p = r.pairs[0];
  EXPECT_FALSE(r.pass);
  EXPECT_FALSE(p.tilt_pass);
  EXPECT_NEAR(p.angle_deg, 1.0, 0.05);
}

TEST(CameraAgreement, ARobotThreeCentimetresAsideFails) {
  // Along x the table plane cannot tell: only the robot's silhouette can.
  const AgreementReport r = check(Eigen::Isometry3d(Eigen::Translation3d(0.03, 0, 0)), true);
  std::printf("%s", r.text.c_str());
  const PairAgreement& p = r.pairs[0];
  EXPECT_FALSE(r.pass);
  EXPECT_TRUE(p.height_pass);
  EXPECT_TRUE(p.tilt_pass);
  EXPECT_FALSE(p.offset_pass);
  EXPECT_NEAR(p.robot_offset.x(), 0.03, 0.006);
  EXPECT_NEAR(p.robot_offset.y(), 0.0, 0.006);
}

}  // namespace
}  // namespace cellguard::calib
