#include "calib/projector.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "calib/board_pose.hpp"
#include "calib/calib_error.hpp"

namespace cellguard::calib {
namespace {

geometry::Intrinsics camera() {
  geometry::Intrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = k.fy = 580;
  k.cx = 322;
  k.cy = 238;
  return k;
}

Eigen::Matrix3d kMatrix(const geometry::Intrinsics& k) {
  Eigen::Matrix3d m;
  m << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1;
  return m;
}

Eigen::Isometry3d lookingDown(const Eigen::Vector3d& at, const Eigen::Vector3d& tilt) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = at;
  t.linear() = rotationFromVector(tilt) * rotationFromVector(Eigen::Vector3d(M_PI, 0, 0));
  return t;
}

struct Truth {
  geometry::Intrinsics projector;
  Eigen::Isometry3d T_robot_camera = lookingDown({0.5, 0.0, 1.2}, {0, 0, 0});
  Eigen::Isometry3d T_robot_projector = lookingDown({0.42, -0.36, 1.5}, {0.05, -0.08, 0.1});
  Truth() {
    projector.width = 1280;
    projector.height = 800;
    projector.fx = projector.fy = 1500;
    projector.cx = 640;
    projector.cy = 720;  // projectors usually shoot off-axis
  }
};

// Homography from plane coordinates (x, y) [m] of a plate to the pixels of a camera/projector.
Eigen::Matrix3d planeToImage(const geometry::Intrinsics& k, const Eigen::Isometry3d& T_robot_dev,
                             const Eigen::Isometry3d& T_robot_plate) {
  const Eigen::Isometry3d T = T_robot_dev.inverse() * T_robot_plate;
  Eigen::Matrix3d rt;
  rt << T.linear().col(0), T.linear().col(1), T.translation();
  return kMatrix(k) * rt;
}

cv::Mat toCv(const Eigen::Matrix3d& h) {
  cv::Mat m(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.at<double>(i, j) = h(i, j);
  return m;
}

cv::Mat finish(const cv::Mat& img, std::mt19937& rng) {
  cv::Mat blurred, noise(img.size(), CV_16SC1), out;
  cv::GaussianBlur(img, blurred, cv::Size(0, 0), 0.7);
  cv::randn(noise, 0, 2.0);
  blurred.convertTo(out, CV_16SC1);
  out += noise;
  out.convertTo(out, CV_8UC1);
  (void)rng;
  return out;
}

// The printed board: 40 mm squares drawn at 10 px/mm with one square of white margin.
constexpr double kPxPerM = 2500;
const BoardSpec kBoard{9, 6, 0.04};

cv::Mat boardImage() {
  const int sq = static_cast<int>(kBoard.square * kPxPerM);
  cv::Mat img((kBoard.rows + 3) * sq, (kBoard.cols + 3) * sq, CV_8UC1, cv::Scalar(255));
  for (int r = 0; r <= kBoard.rows; ++r)
    for (int c = 0; c <= kBoard.cols; ++c)
      if (((r + c) & 1) == 0)
        cv::rectangle(img, cv::Rect((c + 1) * sq, (r + 1) * sq, sq, sq), 0, -1);
  return img;
}

ProjectorOptions options() {
  ProjectorOptions o;
  o.board = kBoard;
  o.pattern.width = 1280;
  o.pattern.height = 800;
  o.pattern.square_px = 60;
  return o;
}

// Renders one placement (plate pose in the robot frame) and detects both patterns.
ProjectorView render(const Truth& t, const Eigen::Isometry3d& plate, int i, std::mt19937& rng,
                     const ProjectorPattern& pattern = options().pattern) {
  const cv::Size cam_size(640, 480);
  // Board-image pixel -> plate metres: the first inner corner sits two squares in.
  Eigen::Matrix3d s;
  s << 1 / kPxPerM, 0, -2 * kBoard.square, 0, 1 / kPxPerM, -2 * kBoard.square, 0, 0, 1;
  const Eigen::Matrix3d h_cam = planeToImage(camera(), t.T_robot_camera, plate);
  cv::Mat board_view, pattern_view;
  cv::warpPerspective(boardImage(), board_view, toCv(h_cam * s), cam_size, cv::INTER_AREA,
                      cv::BORDER_CONSTANT, cv::Scalar(90));
  const Eigen::Matrix3d h_proj = planeToImage(t.projector, t.T_robot_projector, plate);
  cv::warpPerspective(drawPattern(pattern), pattern_view, toCv(h_cam * h_proj.inverse()), cam_size,
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(60));
  ProjectorView v;
  v.name = "placement" + std::to_string(i);
  const Detection b = detectChessboard(finish(board_view, rng), kBoard);
  const Detection p =
      detectChessboard(finish(pattern_view, rng), {pattern.cols, pattern.rows, 1.0});
  EXPECT_TRUE(b.found) << v.name << " board: " << b.reason;
  EXPECT_TRUE(p.found) << v.name << " pattern: " << p.reason;
  v.board_pixels = b.corners;
  v.pattern_pixels = p.corners;
  v.projector_pixels = patternCorners(pattern);
  return v;
}

std::vector<ProjectorView> renderAll(const Truth& t) {
  std::mt19937 rng(5);
  // Plate poses: flat on the table first, then propped up and tilted.
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> plates = {
      {{0.35, -0.12, 0.0}, {0, 0, 0}},        {{0.33, -0.1, 0.08}, {0.35, 0, 0}},
      {{0.36, -0.14, 0.08}, {-0.35, 0, 0.1}}, {{0.34, -0.12, 0.1}, {0, 0.35, 0}},
      {{0.37, -0.1, 0.06}, {0, -0.35, -0.1}}, {{0.35, -0.13, 0.12}, {0.25, 0.25, 0.2}}};
  std::vector<ProjectorView> views;
  for (size_t i = 0; i < plates.size(); ++i) {
    Eigen::Isometry3d plate = Eigen::Isometry3d::Identity();
    plate.translation() = plates[i].first;
    plate.linear() = rotationFromVector(plates[i].second);
    views.push_back(render(t, plate, static_cast<int>(i), rng));
  }
  return views;
}

TEST(Projector, RoundTripRecoversIntrinsicsPoseAndTableHomography) {
  const Truth t;
  const auto views = renderAll(t);
  const ProjectorResult r = calibrateProjector(views, camera(), t.T_robot_camera, options());
  EXPECT_NEAR(r.intrinsics.fx, t.projector.fx, 0.01 * t.projector.fx);
  EXPECT_NEAR(r.intrinsics.fy, t.projector.fy, 0.01 * t.projector.fy);
  EXPECT_NEAR(r.intrinsics.cx, t.projector.cx, 10.0);
  EXPECT_NEAR(r.intrinsics.cy, t.projector.cy, 10.0);
  EXPECT_LT((r.T_robot_projector.translation() - t.T_robot_projector.translation()).norm(), 0.005);
  EXPECT_LT(rotationDifferenceDeg(r.T_robot_projector, t.T_robot_projector), 0.3);
  EXPECT_LT(r.rms_px, 1.5);
  EXPECT_NEAR(r.table_plane.z(), 1.0, 1e-3);
  EXPECT_NEAR(r.table_plane.w(), 0.0, 2e-3);
  // Table points land where the true projector would draw them.
  for (const Eigen::Vector2d& xy : {Eigen::Vector2d(0.3, -0.1), Eigen::Vector2d(0.5, 0.1)}) {
    const Eigen::Vector3d p_proj =
        t.T_robot_projector.inverse() * Eigen::Vector3d(xy.x(), xy.y(), 0);
    const Eigen::Vector2d truth = projectPoint(t.projector, p_proj);
    EXPECT_LT((tableToProjector(r.H_projector_table, xy) - truth).norm(), 3.0);
  }
  std::printf(
      "projector: fx %.2f (%.2f) fy %.2f cx %.2f cy %.2f, position %.2f mm, rotation %.3f "
      "deg, rms %.3f px\n",
      r.intrinsics.fx, t.projector.fx, r.intrinsics.fy, r.intrinsics.cx, r.intrinsics.cy,
      (r.T_robot_projector.translation() - t.T_robot_projector.translation()).norm() * 1e3,
      rotationDifferenceDeg(r.T_robot_projector, t.T_robot_projector), r.rms_px);
}

// The wizard's way: each placement's pattern shown somewhere else in the projector's image (aimed
// at the board), none of the plates flat on the table, and the table plane measured by the depth
// camera instead.
TEST(Projector, AimedPatternsAndAMeasuredTablePlaneNeedNoFlatPlacement) {
  const Truth t;
  std::mt19937 rng(9);
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> plates = {
      {{0.33, -0.1, 0.08}, {0.35, 0, 0}},
      {{0.36, -0.14, 0.08}, {-0.35, 0, 0.1}},
      {{0.34, -0.12, 0.1}, {0, 0.35, 0}},
      {{0.37, -0.1, 0.06}, {0, -0.35, -0.1}},
      {{0.35, -0.13, 0.12}, {0.25, 0.25, 0.2}}};
  const std::vector<Eigen::Vector2d> firsts = {
      {480.5, 290.5}, {560.5, 330.5}, {520.5, 270.5}, {500.5, 340.5}, {540.5, 300.5}};
  std::vector<ProjectorView> views;
  for (size_t i = 0; i < plates.size(); ++i) {
    Eigen::Isometry3d plate = Eigen::Isometry3d::Identity();
    plate.translation() = plates[i].first;
    plate.linear() = rotationFromVector(plates[i].second);
    ProjectorPattern pattern = options().pattern;
    pattern.cols = 5;
    pattern.rows = 4;
    pattern.first_corner_px = firsts[i];
    views.push_back(render(t, plate, static_cast<int>(i), rng, pattern));
    ASSERT_EQ(views.back().projector_pixels.front(), firsts[i]);
  }
  ProjectorOptions o = options();
  o.pattern.cols = 5;
  o.pattern.rows = 4;
  o.table_plane = Eigen::Vector4d(0, 0, 1, 0);
  const ProjectorResult r = calibrateProjector(views, camera(), t.T_robot_camera, o);
  EXPECT_NEAR(r.intrinsics.fx, t.projector.fx, 0.01 * t.projector.fx);
  EXPECT_NEAR(r.intrinsics.fy, t.projector.fy, 0.01 * t.projector.fy);
  EXPECT_EQ(r.table_plane, *o.table_plane);
  for (const Eigen::Vector2d& xy : {Eigen::Vector2d(0.3, -0.1), Eigen::Vector2d(0.5, 0.1)}) {
    const Eigen::Vector3d p_proj =
        t.T_robot_projector.inverse() * Eigen::Vector3d(xy.x(), xy.y(), 0);
    EXPECT_LT(
        (tableToProjector(r.H_projector_table, xy) - projectPoint(t.projector, p_proj)).norm(),
        3.0);
  }
  std::printf("aimed: fx %.2f fy %.2f cx %.2f cy %.2f (true %.0f, %.0f, %.0f), rms %.3f px\n",
              r.intrinsics.fx, r.intrinsics.fy, r.intrinsics.cx, r.intrinsics.cy, t.projector.fx,
              t.projector.cx, t.projector.cy, r.rms_px);
}

// The pattern's corners lie on pixel boundaries, where its drawn squares change colour.
TEST(Projector, PatternCornersLieOnTheDrawnSquaresEdges) {
  ProjectorPattern p;
  p.width = 640;
  p.height = 480;
  p.cols = 5;
  p.rows = 4;
  p.square_px = 40;
  p.first_corner_px = {100.2, 80.9};
  const std::vector<Eigen::Vector2d> c = patternCorners(p);
  EXPECT_EQ(c.front(), Eigen::Vector2d(100.5, 80.5));
  const cv::Mat img = drawPattern(p);
  // Around corner (0, 0), pixel centres at +-0.5 px: the four squares alternate.
  const int u = 101, v = 81;  // the pixel right of and below the corner (100.5, 80.5)
  EXPECT_NE(img.at<std::uint8_t>(v, u), img.at<std::uint8_t>(v, u - 1));
  EXPECT_NE(img.at<std::uint8_t>(v, u), img.at<std::uint8_t>(v - 1, u));
  EXPECT_EQ(img.at<std::uint8_t>(v, u), img.at<std::uint8_t>(v - 1, u - 1));
  EXPECT_EQ(img.at<std::uint8_t>(v, u + 39), img.at<std::uint8_t>(v, u));
  EXPECT_NE(img.at<std::uint8_t>(v, u + 40), img.at<std::uint8_t>(v, u));
}

TEST(Projector, MissingPatternAndTooFewPlacementsAreErrors) {
  const Truth t;
  auto views = renderAll(t);
  EXPECT_THROW(calibrateProjector({views[0], views[1]}, camera(), t.T_robot_camera, options()),
               CalibrationError);
  views[3].pattern_pixels.pop_back();
  try {
    calibrateProjector(views, camera(), t.T_robot_camera, options());
    FAIL();
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("placement3: projected pattern"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace cellguard::calib
