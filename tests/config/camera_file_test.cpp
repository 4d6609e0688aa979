#include "config/camera_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "config/config_error.hpp"
#include "tests/support/data.hpp"

namespace cellguard::config {
namespace {

using ::testing::HasSubstr;

TEST(CameraFile, LoadsRealKinectV2IrCalibrationOfUnit196605135147) {
  CELLGUARD_REQUIRE_DATA("kinect2_calibration/196605135147/calib_ir.yaml");
  const CameraFile f =
      loadCameraFile(test::dataPath("kinect2_calibration/196605135147/calib_ir.yaml"));
  EXPECT_EQ(f.format, "opencv");
  EXPECT_FALSE(f.has_image_size);  // iai_kinect2 files leave the size out
  EXPECT_NEAR(f.intrinsics.fx, 366.95, 0.01);
  EXPECT_NEAR(f.intrinsics.fy, 364.79, 0.01);
  EXPECT_NEAR(f.intrinsics.cx, 242.99, 0.01);
  EXPECT_NEAR(f.intrinsics.cy, 207.70, 0.01);
  EXPECT_NEAR(f.intrinsics.distortion[0], 9.6558110377123016e-02, 1e-12);
  EXPECT_NEAR(f.intrinsics.distortion[4], 1.0523948765859192e-01, 1e-12);
}

TEST(CameraFile, LoadsRealKinectV2IrCalibrationOfUnit299150235147) {
  CELLGUARD_REQUIRE_DATA("kinect2_calibration/299150235147/calib_ir.yaml");
  const CameraFile f =
      loadCameraFile(test::dataPath("kinect2_calibration/299150235147/calib_ir.yaml"));
  EXPECT_NEAR(f.intrinsics.fx, 366.38, 0.01);
  EXPECT_NEAR(f.intrinsics.fy, 367.14, 0.01);
  EXPECT_NEAR(f.intrinsics.cx, 255.65, 0.01);
  EXPECT_NEAR(f.intrinsics.cy, 203.98, 0.01);
}

TEST(CameraFile, LoadsRealKinectV2ColourCalibration) {
  CELLGUARD_REQUIRE_DATA("kinect2_calibration/196605135147/calib_color.yaml");
  const CameraFile f =
      loadCameraFile(test::dataPath("kinect2_calibration/196605135147/calib_color.yaml"));
  EXPECT_NEAR(f.intrinsics.fx, 1060.0, 15.0);
}

TEST(CameraFile, LoadsOpenCvSampleIntrinsics) {
  CELLGUARD_REQUIRE_DATA("opencv_chessboard/left_intrinsics.yml");
  const CameraFile f = loadCameraFile(test::dataPath("opencv_chessboard/left_intrinsics.yml"));
  EXPECT_NEAR(f.intrinsics.fx, 535.916, 0.01);
  EXPECT_NEAR(f.intrinsics.cx, 342.283, 0.01);
  EXPECT_NEAR(f.intrinsics.cy, 235.571, 0.01);
}

class CameraFileRoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: CTest runs this fixture's tests in parallel processes, and one
    // test's TearDown must not remove another's files.
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("cellguard_camera_file_test_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    k_.width = 512;
    k_.height = 424;
    k_.fx = 366.1;
    k_.fy = 365.2;
    k_.cx = 250.5;
    k_.cy = 210.25;
    k_.distortion = {0.1, -0.2, 0.001, -0.002, 0.05};
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void expectSame(const geometry::Intrinsics& got) {
    EXPECT_EQ(got.width, k_.width);
    EXPECT_EQ(got.height, k_.height);
    EXPECT_DOUBLE_EQ(got.fx, k_.fx);
    EXPECT_DOUBLE_EQ(got.fy, k_.fy);
    EXPECT_DOUBLE_EQ(got.cx, k_.cx);
    EXPECT_DOUBLE_EQ(got.cy, k_.cy);
    for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(got.distortion[i], k_.distortion[i]);
  }
  std::filesystem::path dir_;
  geometry::Intrinsics k_;
};

TEST_F(CameraFileRoundTrip, RosCameraInfo) {
  saveCameraInfoRos(dir_ / "ros.yaml", k_, "kinect");
  const CameraFile f = loadCameraFile(dir_ / "ros.yaml");
  EXPECT_EQ(f.format, "ros");
  EXPECT_TRUE(f.has_image_size);
  expectSame(f.intrinsics);
}

TEST_F(CameraFileRoundTrip, OpenCvFileStorage) {
  saveCameraOpenCv(dir_ / "cv.yaml", k_);
  const CameraFile f = loadCameraFile(dir_ / "cv.yaml");
  EXPECT_EQ(f.format, "opencv");
  expectSame(f.intrinsics);
}

TEST_F(CameraFileRoundTrip, BadFilesGiveClearErrors) {
  auto errorOf = [&](const std::string& text) -> std::string {
    std::ofstream(dir_ / "bad.yaml") << text;
    try {
      loadCameraFile(dir_ / "bad.yaml");
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_THAT(errorOf("foo: 1\n"), HasSubstr("no camera_matrix"));
  EXPECT_THAT(errorOf("camera_matrix: {rows: 2, cols: 2, data: [1, 0, 0, 1]}\n"),
              HasSubstr("camera_matrix: must be a 3x3 matrix"));
  EXPECT_THAT(errorOf("camera_matrix: {rows: 3, cols: 3, data: [1, 0, 0]}\n"),
              HasSubstr("3x3 matrix with 3 values"));
  EXPECT_THAT(errorOf("camera_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}\n"
                      "distortion_model: equidistant\n"),
              HasSubstr("unsupported model 'equidistant'"));
  EXPECT_THAT(errorOf("camera_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}\n"
                      "distortion_coefficients: {rows: 1, cols: 8, data: [0,0,0,0,0,0.1,0,0]}\n"),
              HasSubstr("coefficient 5 is not zero"));
  EXPECT_THAT(errorOf("camera_matrix: {rows: 3, cols: 3, data: [-5, 0, 1, 0, 5, 1, 0, 0, 1]}\n"
                      "image_width: 4\nimage_height: 4\n"),
              HasSubstr("fx"));
  // Without the image size (a cell gives it) the numbers must still be usable (found by
  // fuzz_camera_file: an infinite cx was taken).
  EXPECT_THAT(errorOf("camera_matrix: {rows: 3, cols: 3, data: [366, 0, -.INF, 0, 384, 207, 0, 0, "
                      "1]}\n"),
              HasSubstr("camera_matrix: cx and cy must be finite"));
  EXPECT_THAT(errorOf("camera_matrix: {rows: 3, cols: 3, data: [-5, 0, 1, 0, 5, 1, 0, 0, 1]}\n"),
              HasSubstr("fx and fy must be finite and > 0"));
  EXPECT_THAT(errorOf("a: [\n"), HasSubstr("not valid YAML"));
  EXPECT_THROW(loadCameraFile(dir_ / "missing.yaml"), ConfigError);
}

}  // namespace
}  // namespace cellguard::config
