#include "calib/hand_eye.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <random>

#include "calib/apriltag.hpp"
#include "calib/board.hpp"
#include "calib/board_pose.hpp"
#include "calib/calib_error.hpp"
#include "config/robot_poses.hpp"
#include "tests/support/data.hpp"

namespace cellguard::calib {
namespace {

// franka_camera.xml (REFERENCE.md): no distortion.
geometry::Intrinsics franka() {
  geometry::Intrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = 607.5931396484375;
  k.fy = 607.574951171875;
  k.cx = 323.46282958984375;
  k.cy = 243.25529479980469;
  return k;
}

std::vector<HandEyeView> chessboardViews(const std::string& dir) {
  std::vector<HandEyeView> views;
  const BoardSpec board{9, 6, 0.0236};
  for (const auto& pose : config::loadVispFolder(test::dataPath(dir))) {
    const Detection d = detectChessboard(cv::imread(pose.image.string()), board);
    EXPECT_TRUE(d.found) << pose.image << ": " << d.reason;
    views.push_back(
        {pose.image.filename().string(), pose.T_robot_gripper, boardPoints(board), d.corners});
  }
  return views;
}

Eigen::Isometry3d publishedEMc() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.05771517, -0.03392489, -0.04227692);
  const Eigen::Vector3d theta_u = Eigen::Vector3d(0.1022, 0.5256, 90.6295) * M_PI / 180.0;
  t.linear() = rotationFromVector(theta_u);
  return t;
}

void expectNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double mm, double deg) {
  EXPECT_LT((a.translation() - b.translation()).norm() * 1e3, mm);
  EXPECT_LT(rotationDifferenceDeg(a, b), deg);
}

TEST(HandEye, EyeInHandMatchesVispPublishedAnswer) {
  CELLGUARD_REQUIRE_DATA("visp_handeye_eye_in_hand/franka_image-1.png");
  const auto views = chessboardViews("visp_handeye_eye_in_hand");
  ASSERT_EQ(views.size(), 8u);
  for (HandEyeMethod m : {HandEyeMethod::kPark, HandEyeMethod::kTsai, HandEyeMethod::kHoraud}) {
    HandEyeOptions o;
    o.method = m;
    const HandEyeResult r = calibrateHandEye(views, franka(), HandEyeSetup::kEyeInHand, o);
    SCOPED_TRACE(toString(m));
    expectNear(r.camera_closed_form, publishedEMc(), 1.0, 0.2);
    // The robot poses and the images disagree by several pixels (image 4 shows motion blur), so
    // minimising reprojection error trades the hand-eye rotation against pose errors: it lowers
    // the error but moves away from the published closed-form answer (docs/calibration.md).
    EXPECT_LT(r.rms_px, r.rms_px_closed_form);
    EXPECT_LT(r.rms_px_closed_form, 10.0);
    EXPECT_EQ(r.residuals.size(), 8u);
    EXPECT_EQ(r.warning, "") << "ViSP's eight poses are varied enough";
  }
}

TEST(HandEye, EyeToHandAprilTagIsConsistent) {
  CELLGUARD_REQUIRE_DATA("visp_handeye_eye_to_hand/franka_image-1.png");
  std::vector<HandEyeView> views;
  const AprilTagSpec tag{10, 0.048};
  for (const auto& pose : config::loadVispFolder(test::dataPath("visp_handeye_eye_to_hand"))) {
    const auto px = detectAprilTag(cv::imread(pose.image.string()), tag);
    ASSERT_EQ(px.size(), 4u) << pose.image;
    views.push_back(
        {pose.image.filename().string(), pose.T_robot_gripper, aprilTagPoints(tag), px});
  }
  HandEyeOptions o;
  o.refine = false;
  const HandEyeResult r = calibrateHandEye(views, franka(), HandEyeSetup::kEyeToHand, o);
  // REFERENCE.md's Park answer came from ViSP's tag detector; OpenCV's aruco AprilTag corners
  // give the same camera position to about a centimetre (a 48 mm tag seen from 0.15-0.26 m).
  EXPECT_LT((r.camera.translation() - Eigen::Vector3d(0.9435, -0.0494, 0.4768)).norm(), 0.015);
  // The hand-to-tag transform implied by each pose is constant to a few millimetres.
  EXPECT_LT(r.max_translation_mm, 6.0);
  EXPECT_LT(r.max_rotation_deg, 3.0);
}

// A fixed camera looks down at a board carried by the gripper through random poses.
std::vector<HandEyeView> syntheticEyeToHand(const Eigen::Isometry3d& T_robot_camera,
                                            const Eigen::Isometry3d& T_gripper_board,
                                            double noise_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> n(0, noise_px);
  const geometry::Intrinsics k = franka();
  const BoardSpec board{9, 6, 0.03};
  std::vector<HandEyeView> views;
  for (int i = 0; i < 12; ++i) {
    Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
    g.translation() = Eigen::Vector3d(0.5 + 0.1 * u(rng), 0.1 * u(rng), 0.4 + 0.1 * u(rng));
    g.linear() = rotationFromVector(Eigen::Vector3d(0, 0, 0.8 * u(rng))) *
                 rotationFromVector(Eigen::Vector3d(M_PI + 0.5 * u(rng), 0.5 * u(rng), 0));
    HandEyeView v{"view" + std::to_string(i), g, boardPoints(board), {}};
    const Eigen::Isometry3d T_cb = T_robot_camera.inverse() * g * T_gripper_board;
    for (const auto& p : v.target_points)
      v.pixels.push_back(projectPoint(k, T_cb * p) + Eigen::Vector2d(n(rng), n(rng)));
    views.push_back(v);
  }
  return views;
}

Eigen::Isometry3d ceilingCamera() {
  Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
  c.translation() = Eigen::Vector3d(0.55, 0.02, 1.0);
  c.linear() = rotationFromVector(Eigen::Vector3d(M_PI, 0, 0)) *
               rotationFromVector(Eigen::Vector3d(0, 0, 0.3));
  return c;
}

Eigen::Isometry3d boardOnFlange() {
  Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
  b.translation() = Eigen::Vector3d(-0.12, -0.075, 0.05);
  b.linear() = rotationFromVector(Eigen::Vector3d(0, M_PI, 0.1));
  return b;
}

TEST(HandEye, EyeToHandSyntheticRecoversCameraForEveryMethod) {
  const auto views = syntheticEyeToHand(ceilingCamera(), boardOnFlange(), 0.2, 7);
  for (const auto* name : {"tsai", "park", "horaud", "andreff", "daniilidis"}) {
    HandEyeOptions o;
    ASSERT_TRUE(parseHandEyeMethod(name, o.method));
    SCOPED_TRACE(name);
    const HandEyeResult r = calibrateHandEye(views, franka(), HandEyeSetup::kEyeToHand, o);
    expectNear(r.camera, ceilingCamera(), 1.0, 0.05);
    expectNear(r.target, boardOnFlange(), 1.0, 0.05);
    EXPECT_LT(r.rms_px, 0.3);
    EXPECT_LE(r.rms_px, r.rms_px_closed_form);
  }
}

// Poses that only turn about the vertical (the board spun in place) leave the camera's height
// free; poses that hardly turn at all fix nothing. Both get a warning that says what to do;
// the synthetic session's poses (tipped both ways and turned) get none.
TEST(HandEye, PosesTooAlikeAreWarnedAbout) {
  const auto varied = syntheticEyeToHand(ceilingCamera(), boardOnFlange(), 0.1, 7);
  EXPECT_EQ(calibrateHandEye(varied, franka(), HandEyeSetup::kEyeToHand).warning, "");
  std::vector<Eigen::Isometry3d> about_z, barely;
  for (int i = 0; i < 8; ++i) {
    Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
    g.translation() = Eigen::Vector3d(0.5 + 0.02 * i, 0.0, 0.4);
    g.linear() = rotationFromVector(Eigen::Vector3d(0, 0, 0.3 * i)) *
                 rotationFromVector(Eigen::Vector3d(M_PI, 0, 0));
    about_z.push_back(g);
    g.linear() = rotationFromVector(Eigen::Vector3d(0.01 * i, 0.005 * i, 0.015 * i)) *
                 rotationFromVector(Eigen::Vector3d(M_PI, 0, 0));
    barely.push_back(g);
  }
  const PoseSpread z = poseSpread(about_z);
  EXPECT_GT(z.max_rotation_deg, 100.0);
  EXPECT_LT(z.axis_spread_deg, 1e-3);
  EXPECT_NE(poseWarning(z).find("about other axes"), std::string::npos) << poseWarning(z);
  EXPECT_NE(poseWarning(poseSpread(barely)).find("tip the board more"), std::string::npos);
}

TEST(HandEye, RefinementFlagsAPoseThatDisagrees) {
  auto views = syntheticEyeToHand(ceilingCamera(), boardOnFlange(), 0.1, 3);
  // The robot reported pose 5 wrongly by 2 cm.
  views[5].T_robot_gripper.translation().x() += 0.02;
  const HandEyeResult r = calibrateHandEye(views, franka(), HandEyeSetup::kEyeToHand);
  ASSERT_EQ(r.residuals.size(), views.size());
  EXPECT_TRUE(r.residuals[5].flagged);
  int flagged = 0;
  for (const auto& p : r.residuals) {
    flagged += p.flagged;
    if (p.name != "view5") {
      EXPECT_LT(p.reprojection_px, r.residuals[5].reprojection_px) << p.name;
    }
  }
  // The bad pose pulls the solution, so at most one neighbour may stand out with it.
  EXPECT_LE(flagged, 2);
}

TEST(HandEye, TooFewViewsOrUnseenTargetAreErrors) {
  auto views = syntheticEyeToHand(ceilingCamera(), boardOnFlange(), 0.1, 1);
  EXPECT_THROW(calibrateHandEye({views[0], views[1]}, franka(), HandEyeSetup::kEyeToHand),
               CalibrationError);
  views[2].pixels.clear();
  try {
    calibrateHandEye(views, franka(), HandEyeSetup::kEyeToHand);
    FAIL();
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("view2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cellguard::calib
