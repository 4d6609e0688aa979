#include <gtest/gtest.h>

#include <fstream>

#include "calib/board_pose.hpp"
#include "config/config_error.hpp"
#include "config/extrinsics_file.hpp"
#include "config/robot_poses.hpp"
#include "tests/support/data.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard::config {
namespace {

std::filesystem::path tmp(const std::string& name, const std::string& text) {
  const auto path = test::scratchFile(name);
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ExtrinsicsFile, RoundTripsTransformMetadataAndHomography) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = calib::rotationFromVector(Eigen::Vector3d(2.9, 0.1, -0.3));
  t.translation() = Eigen::Vector3d(0.5, -0.2, 2.4);
  ExtrinsicsMetadata md{"eye_to_hand park + refinement", 12, 0.31, 1.2, 0.05, "kinect_ceiling"};
  Eigen::Matrix3d h;
  h << 1, 2, 3, 4, 5, 6, 7, 8, 1;
  const auto path = tmp("ext.yaml", "");
  saveExtrinsics(path, t, md, "T_robot_projector", h);
  const ExtrinsicsFile f = loadExtrinsicsFile(path, "T_robot_projector");
  EXPECT_TRUE(f.transform.isApprox(t, 1e-12));
  EXPECT_EQ(f.metadata.method, md.method);
  EXPECT_EQ(f.metadata.views, 12);
  EXPECT_DOUBLE_EQ(f.metadata.rms_reprojection_px, 0.31);
  EXPECT_EQ(f.metadata.camera, "kinect_ceiling");
  ASSERT_TRUE(f.table_homography.has_value());
  EXPECT_TRUE(f.table_homography->isApprox(h));
  saveExtrinsics(path, t, md);
  EXPECT_TRUE(loadExtrinsics(path).isApprox(t, 1e-12));
}

TEST(ExtrinsicsFile, BadFilesNameFileKeyAndLine) {
  const std::string head =
      "%YAML:1.0\n---\nT_robot_camera: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n";
  const auto scaled = tmp("scaled.yaml", head + "   data: [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]\n");
  EXPECT_NE(errorOf([&] {
              loadExtrinsics(scaled);
            }).find("T_robot_camera: upper-left 3x3 block is not a rotation (line 3)"),
            std::string::npos)
      << errorOf([&] { loadExtrinsics(scaled); });
  const auto short_data = tmp("short.yaml", head + "   data: [1,0,0]\n");
  EXPECT_NE(errorOf([&] { loadExtrinsics(short_data); }).find("must be a 4x4 matrix"),
            std::string::npos);
  const auto unknown =
      tmp("unknown.yaml", head + "   data: [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]\nmethd: x\n");
  EXPECT_NE(
      errorOf([&] { loadExtrinsics(unknown); }).find("unknown.yaml: methd: unknown key (line 8)"),
      std::string::npos)
      << errorOf([&] { loadExtrinsics(unknown); });
  const auto missing = tmp("missing.yaml", "%YAML:1.0\n---\nmethod: x\n");
  EXPECT_NE(errorOf([&] { loadExtrinsics(missing); }).find("T_robot_camera: missing"),
            std::string::npos);
}

TEST(RobotPoses, PoseListRoundTripsAndBadRowsNameTheLine) {
  const auto img = tmp("view01.png", "x");
  RobotPose p;
  p.image = img;
  p.T_robot_gripper = poseFromRotationVector(
      (Eigen::Matrix<double, 6, 1>() << 0.4, 0.1, 0.3, 3.0, 0.2, -0.1).finished());
  const auto path = tmp("poses.yaml", "");
  saveRobotPoses(path, {p, p});
  const auto loaded = loadRobotPoses(path);
  ASSERT_EQ(loaded.size(), 2u);
  EXPECT_TRUE(loaded[1].T_robot_gripper.isApprox(p.T_robot_gripper, 1e-12));

  const auto bad = tmp("bad.yaml",
                       "poses:\n  - {image: view01.png, pose: [0, 0, 0, 0, 0, 0]}\n  - {image: "
                       "view01.png, pose: [0, 0, 0, 0, 0]}\n");
  EXPECT_NE(errorOf([&] {
              loadRobotPoses(bad);
            }).find("bad.yaml: poses[1].pose: expected 6 numbers, got 5 (line 3)"),
            std::string::npos)
      << errorOf([&] { loadRobotPoses(bad); });
  const auto text = tmp("text.yaml", "poses:\n  - {image: view01.png, pose: [0, 0, a, 0, 0, 0]}\n");
  EXPECT_NE(errorOf([&] {
              loadRobotPoses(text);
            }).find("poses[0].pose: expected a list of 6 numbers (line 2)"),
            std::string::npos);
  const auto noimg =
      tmp("noimg.yaml", "poses:\n  - {image: nothere.png, pose: [0, 0, 0, 0, 0, 0]}\n");
  EXPECT_NE(errorOf([&] { loadRobotPoses(noimg); }).find("poses[0].image: image not found"),
            std::string::npos);
}

TEST(RobotPoses, VispFolderPairsPosesAndImagesAndRejectsMismatch) {
  CELLGUARD_REQUIRE_DATA("visp_handeye_eye_in_hand/franka_pose_rPe_1.yaml");
  const auto poses = loadVispFolder(test::dataPath("visp_handeye_eye_in_hand"));
  ASSERT_EQ(poses.size(), 8u);
  EXPECT_EQ(poses[0].image.filename(), "franka_image-1.png");
  EXPECT_NEAR(poses[0].T_robot_gripper.translation().x(), 0.335091, 1e-9);
  const auto dir = test::scratchDir("visp_mismatch");
  std::filesystem::copy_file(test::dataPath("visp_handeye_eye_in_hand/franka_pose_rPe_1.yaml"),
                             dir / "franka_pose_rPe_1.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(test::dataPath("visp_handeye_eye_in_hand/franka_pose_rPe_2.yaml"),
                             dir / "franka_pose_rPe_2.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "franka_image-1.png") << "x";
  EXPECT_NE(errorOf([&] { loadVispFolder(dir); }).find("2 pose files but 1 images"),
            std::string::npos);
}

TEST(TouchPoints, NeedsThreeValidRows) {
  const auto ok = tmp("touch.yaml",
                      "touch_points:\n  - {board: [0, 0], robot: [0.4, 0, 0]}\n  - {board: [0.2, "
                      "0], robot: [0.6, 0, 0]}\n  - {board: [0, 0.1], robot: [0.4, 0.1, 0]}\n");
  EXPECT_EQ(loadTouchPoints(ok).size(), 3u);
  const auto two = tmp("two.yaml",
                       "touch_points:\n  - {board: [0, 0], robot: [0.4, 0, 0]}\n  - {board: [0.2, "
                       "0], robot: [0.6, 0, 0]}\n");
  EXPECT_NE(errorOf([&] { loadTouchPoints(two); }).find("at least 3"), std::string::npos);
  const auto bad = tmp("badtouch.yaml",
                       "touch_points:\n  - {board: [0, 0], robot: [0.4, 0, 0]}\n  - {board: [0.2, "
                       "0], robot: [0.6, 0]}\n  - {board: [0, 0.1], robot: [0.4, 0.1, 0]}\n");
  EXPECT_NE(errorOf([&] {
              loadTouchPoints(bad);
            }).find("touch_points[1].robot: expected 3 numbers, got 2 (line 3)"),
            std::string::npos)
      << errorOf([&] { loadTouchPoints(bad); });
}

}  // namespace
}  // namespace cellguard::config
