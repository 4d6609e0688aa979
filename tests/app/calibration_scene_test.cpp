// The simulator's calibration scenes: the IR (amplitude) image shows the printed board where the
// true camera sees it, well enough that OpenCV's chessboard calibration recovers the true
// intrinsics, and the scenario's camera differs from the cell's by the stated offsets.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/core.hpp>
#include <vector>

#include "app/sim/simulator.hpp"
#include "calib/board.hpp"
#include "calib/intrinsics.hpp"
#include "calib/projector.hpp"
#include "config/scenario.hpp"
#include "tests/support/data.hpp"

namespace cellguard::sim {
namespace {

/// The frame of the camera the IR image belongs to (SimFrame::ir_camera).
const perception::DepthFrame& irFrame(const SimFrame& f) {
  return f.ir_camera == 0 ? f.depth : f.more_cameras.at(static_cast<size_t>(f.ir_camera - 1));
}

/// The IR image as the 8-bit picture OpenCV sees: scaled so that its brightest 0.5 % saturate,
/// as amplitude images are usually shown.
cv::Mat irPicture(const SimFrame& f) {
  std::vector<std::uint16_t> sorted = f.ir;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() * 995 / 1000, sorted.end());
  const double top = std::max<double>(1.0, sorted[sorted.size() * 995 / 1000]);
  const perception::DepthFrame& frame = irFrame(f);
  cv::Mat ir(frame.height, frame.width, CV_16UC1, const_cast<std::uint16_t*>(f.ir.data()));
  cv::Mat out;
  ir.convertTo(out, CV_8UC1, 255.0 / top);
  return out;
}

config::ScenarioConfig scenario(const std::string& name = "calibration") {
  return config::loadScenario(test::sourcePath("datasets/scenarios/" + name + ".yaml"));
}

TEST(CalibrationScene, TheTrueCameraIsTheCellsMovedByTheScenariosOffsets) {
  const config::ScenarioConfig s = scenario();
  const geometry::CameraConfig nominal = s.cell.cameras.front();
  const geometry::CameraConfig truth = config::trueCamera(s);
  EXPECT_NEAR((truth.T_robot_camera.translation() - nominal.T_robot_camera.translation()).norm(),
              s.calibration.camera_position_offset.norm(), 1e-12);
  const double angle =
      Eigen::AngleAxisd(nominal.T_robot_camera.linear().transpose() * truth.T_robot_camera.linear())
          .angle() *
      180.0 / 3.14159265358979323846;
  EXPECT_NEAR(angle, s.calibration.camera_rotation_offset_deg.norm(), 0.01);
  EXPECT_DOUBLE_EQ(truth.intrinsics.fx, nominal.intrinsics.fx * s.calibration.fx_scale);
  EXPECT_DOUBLE_EQ(truth.intrinsics.cy, nominal.intrinsics.cy + s.calibration.cy_shift);
  Simulator sim(s);
  EXPECT_DOUBLE_EQ(sim.renderCamera().config().intrinsics.fx, truth.intrinsics.fx);
  EXPECT_DOUBLE_EQ(sim.camera().config().intrinsics.fx, nominal.intrinsics.fx);
}

// One frame in the middle of each of the still poses (3 s apart, the first at 2 to 3 s).
constexpr int kPoses = 24;

// The board in the IR images of the calibrated camera at each of the scenario's first kPoses
// still poses: found where the true camera sees it, and calibrating the true intrinsics (the
// focal lengths within the share `focal`, the principal point within `centre_px`).
void expectTheBoardCalibratesTheTrueIntrinsics(const config::ScenarioConfig& s, double focal,
                                               double centre_px) {
  Simulator sim(s);
  calib::IntrinsicsOptions o;
  o.board = {s.calibration.board_cols, s.calibration.board_rows, s.calibration.square};
  std::vector<calib::ViewCorners> views;
  int found = 0;
  std::vector<calib::ViewCorners> exact_views;
  Eigen::Vector2d mean_offset = Eigen::Vector2d::Zero();
  int offsets = 0;
  std::uint64_t next = 0;  // the frame the next step() renders
  for (int pose = 0; pose < kPoses; ++pose) {
    const auto wanted =
        static_cast<std::uint64_t>(std::lround((2.5 + 3.0 * pose) / sim.framePeriod()));
    sim.setRendering(false);
    for (; next < wanted; ++next) sim.step();
    sim.setRendering(true);
    const SimFrame f = sim.step();
    ++next;
    ASSERT_EQ(f.ir_camera, config::calibratedCamera(s));
    ASSERT_EQ(f.ir.size(), irFrame(f).depth_mm.size());
    const cv::Mat picture = irPicture(f);
    const calib::Detection d = calib::detectChessboard(picture, o.board, o.detect);
    calib::ViewCorners v;
    v.name = "pose " + std::to_string(pose);
    v.corners = d.corners;
    v.rejection = d.reason;
    if (!d.found) std::cout << v.name << ": " << d.reason << "\n";
    if (d.found) {
      // Where the true camera sees the board's corners, in the order found (corner 0 beside
      // the dark outer square, however the board is turned).
      const std::vector<Eigen::Vector3d> truth = sim.board()->corners();
      ASSERT_EQ(truth.size(), d.corners.size());
      double worst = 0.0;
      for (size_t c = 0; c < truth.size(); ++c) {
        const auto uv = sim.renderCamera().project(truth[c]);
        ASSERT_TRUE(uv.has_value());
        worst = std::max(worst, (*uv - d.corners[c]).norm());
        mean_offset += d.corners[c] - *uv;
        ++offsets;
      }
      EXPECT_LT(worst, 0.4) << v.name << ": a corner " << worst << " px from the truth";
    }
    found += d.found ? 1 : 0;
    if (d.found) {
      calib::ViewCorners exact = v;
      exact.corners.clear();
      for (const auto& c : sim.board()->corners())
        exact.corners.push_back(*sim.renderCamera().project(c));
      exact_views.push_back(exact);
    }
    views.push_back(v);
  }
  // A real session loses a view or two too (the arm in the way, a view too oblique).
  EXPECT_GE(found, kPoses - 3);
  std::cout << "mean corner offset " << (mean_offset / offsets).transpose() << " px\n";
  EXPECT_LT((mean_offset / offsets).norm(), 0.05) << "the corners are found off the truth";
  const geometry::Intrinsics truth = sim.renderCamera().config().intrinsics;
  const calib::IntrinsicsResult r =
      calib::calibrateFromCorners(views, truth.width, truth.height, o);
  std::cout << "rms " << r.rms_px << " px; fx " << r.intrinsics.fx << " (true " << truth.fx
            << "), fy " << r.intrinsics.fy << " (" << truth.fy << "), cx " << r.intrinsics.cx
            << " (" << truth.cx << "), cy " << r.intrinsics.cy << " (" << truth.cy << ")\n";
  // The simulator's camera model is the calibration's: from the true corners of the same views
  // the calibration returns the true camera.
  const calib::IntrinsicsResult exact =
      calib::calibrateFromCorners(exact_views, truth.width, truth.height, o);
  EXPECT_NEAR(exact.intrinsics.fx / truth.fx, 1.0, 1e-5);
  EXPECT_NEAR(exact.intrinsics.cy, truth.cy, 1e-3);
  EXPECT_LT(r.rms_px, 0.5);
  EXPECT_NEAR(r.intrinsics.fx / truth.fx, 1.0, focal);
  EXPECT_NEAR(r.intrinsics.fy / truth.fy, 1.0, focal);
  EXPECT_NEAR(r.intrinsics.cx, truth.cx, centre_px);
  EXPECT_NEAR(r.intrinsics.cy, truth.cy, centre_px);
}

TEST(CalibrationScene, TheBoardInTheIrImagesCalibratesTheTrueIntrinsics) {
  // The principal point is the weakest figure: the arm holds the board within its reach, the
  // middle 60 % of the image, where cx and cy trade off against the distortion terms (with
  // corners 0.07 px from the truth they come within about 1 px).
  expectTheBoardCalibratesTheTrueIntrinsics(scenario(), 0.005, 1.5);
}

TEST(CalibrationScene, TheSecondCamerasSessionShowsItTheBoardAndCalibratesItsTrueIntrinsics) {
  const config::ScenarioConfig s = scenario("calibration_2cam");
  ASSERT_EQ(config::calibratedCamera(s), 1);
  Simulator sim(s);
  EXPECT_EQ(sim.irCamera(), 1);
  EXPECT_DOUBLE_EQ(sim.renderCamera().config().intrinsics.fx, config::trueCamera(s).intrinsics.fx);
  EXPECT_DOUBLE_EQ(sim.camera(1).config().intrinsics.fx, s.cell.cameras[1].intrinsics.fx);
  // From the views alone the focal lengths come out 0.4-0.5 % long: 2.5-3 m away the board
  // covers the middle third of the image, where focal length and distance trade off. (The
  // wizard refines them with the robot's poses; its test holds them to 0.5 %.)
  expectTheBoardCalibratesTheTrueIntrinsics(s, 0.01, 1.5);
}

// The projector's light: with the board still under the projector, a chessboard shown and then
// its inverse, the ratio of the IR images (print cancelled) has its corners where the true
// projector's rays for the pattern's corners meet the board, seen by the true camera.
TEST(CalibrationScene, TheProjectedPatternLandsWhereTheTrueProjectorPutsIt) {
  const config::ScenarioConfig s = scenario();
  ASSERT_TRUE(s.calibration.projector.present);
  Simulator sim(s);
  ASSERT_NE(sim.projector(), nullptr);
  const geometry::CameraConfig truth = config::trueProjector(s);
  calib::ProjectorPattern pattern;
  pattern.width = truth.intrinsics.width;
  pattern.height = truth.intrinsics.height;
  pattern.cols = 5;
  pattern.rows = 4;
  pattern.square_px = 48;
  const cv::Mat shown = calib::drawPattern(pattern);
  const cv::Mat inverse = 255 - shown;
  const auto pixels = [](const cv::Mat& m) {
    return std::vector<std::uint8_t>(m.datastart, m.dataend);
  };
  // The first pose is still from about 2 s to 3 s.
  sim.setRendering(false);
  for (int i = 0; i < static_cast<int>(2.4 / sim.framePeriod()); ++i) sim.step();
  sim.setRendering(true);
  const SimFrame dark = sim.step();
  sim.projector()->show(pattern.width, pattern.height, pixels(shown));
  const SimFrame lit = sim.step();
  sim.projector()->show(pattern.width, pattern.height, pixels(inverse));
  const SimFrame lit_inverse = sim.step();
  sim.projector()->show(pattern.width, pattern.height, std::vector<std::uint8_t>(shown.total(), 0));
  EXPECT_FALSE(sim.projector()->lit());
  cv::Mat ratio(dark.depth.height, dark.depth.width, CV_8UC1, cv::Scalar(128));
  for (size_t i = 0; i < dark.ir.size(); ++i) {
    const double light = double(lit.ir[i]) + lit_inverse.ir[i] - 2.0 * dark.ir[i];
    if (light > 40.0)
      ratio.data[i] = cv::saturate_cast<std::uint8_t>(
          128.0 + 100.0 * (double(lit.ir[i]) - double(lit_inverse.ir[i])) / light);
  }
  const calib::Detection d = calib::detectChessboard(ratio, {pattern.cols, pattern.rows, 1.0});
  ASSERT_TRUE(d.found) << d.reason;
  // Each corner's projector ray, cut with the board's plane, into the true camera.
  const Eigen::Isometry3d& board = sim.board()->T_robot_board;
  const Eigen::Vector3d n = board.linear().col(2), o = truth.T_robot_camera.translation();
  const std::vector<Eigen::Vector2d> corners = calib::patternCorners(pattern);
  double worst = 0.0;
  for (size_t c = 0; c < corners.size(); ++c) {
    const auto& k = truth.intrinsics;
    const Eigen::Vector3d ray =
        truth.T_robot_camera.linear() *
        Eigen::Vector3d((corners[c].x() - k.cx) / k.fx, (corners[c].y() - k.cy) / k.fy, 1.0);
    const double t = n.dot(board.translation() - o) / n.dot(ray);
    const auto uv = sim.renderCamera().project(o + t * ray);
    ASSERT_TRUE(uv.has_value());
    worst = std::max(worst, (*uv - d.corners[c]).norm());
  }
  std::cout << "projected corners within " << worst << " px of the truth\n";
  EXPECT_LT(worst, 0.5);
}

}  // namespace
}  // namespace cellguard::sim
