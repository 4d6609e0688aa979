#include "calib/intrinsics.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/calib_error.hpp"
#include "tests/support/data.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard::calib {
namespace {

std::vector<std::filesystem::path> opencvImages() {
  std::vector<std::filesystem::path> out;
  for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}) {
    char name[32];
    std::snprintf(name, sizeof name, "opencv_chessboard/left%02d.jpg", i);
    out.push_back(test::dataPath(name));
  }
  return out;
}

IntrinsicsOptions opencvBoard() {
  IntrinsicsOptions o;
  o.board = {9, 6, 0.025};
  return o;
}

TEST(Intrinsics, ReproducesOpenCvSampleCalibration) {
  CELLGUARD_REQUIRE_DATA("opencv_chessboard/left01.jpg");
  const IntrinsicsResult r = calibrateIntrinsics(opencvImages(), opencvBoard());
  EXPECT_GT(r.rms_px, 0.35);
  EXPECT_LT(r.rms_px, 0.45);
  EXPECT_NEAR(r.intrinsics.fx, 536.0, 5.36);
  EXPECT_NEAR(r.intrinsics.fy, 536.0, 5.36);
  EXPECT_NEAR(r.intrinsics.cx, 342.37, 2.0);
  EXPECT_NEAR(r.intrinsics.cy, 235.54, 2.0);
  EXPECT_EQ(r.intrinsics.width, 640);
  EXPECT_EQ(r.intrinsics.height, 480);
  ASSERT_EQ(r.views.size(), 13u);
  for (const auto& v : r.views) EXPECT_TRUE(v.used) << v.name << ": " << v.rejection;
  ASSERT_FALSE(r.worst_views.empty());
  // The published sample names left02 as its worst view.
  EXPECT_EQ(r.worst_views.front(), "left02.jpg");
  double worst = 0;
  for (const auto& v : r.views) worst = std::max(worst, v.rms_px);
  EXPECT_GT(worst, r.rms_px);
}

TEST(Intrinsics, RejectsBlankAndBlurredViewsWithReason) {
  CELLGUARD_REQUIRE_DATA("opencv_chessboard/left01.jpg");
  const auto dir = test::scratchDir("calib_reject");
  const cv::Mat good = cv::imread(opencvImages()[0].string(), cv::IMREAD_GRAYSCALE);
  cv::imwrite((dir / "blank.png").string(), cv::Mat(good.size(), CV_8UC1, cv::Scalar(128)));
  cv::Mat blurred;
  cv::GaussianBlur(good, blurred, cv::Size(0, 0), 3.0);
  cv::imwrite((dir / "blurred.png").string(), blurred);

  const Detection blank =
      detectChessboard(cv::imread((dir / "blank.png").string(), cv::IMREAD_GRAYSCALE), {9, 6});
  EXPECT_FALSE(blank.found);
  EXPECT_NE(blank.reason.find("no board"), std::string::npos) << blank.reason;
  const Detection blur = detectChessboard(blurred, {9, 6});
  EXPECT_FALSE(blur.found);
  EXPECT_NE(blur.reason.find("blur"), std::string::npos) << blur.reason;
  const Detection sharp = detectChessboard(good, {9, 6});
  EXPECT_TRUE(sharp.found) << sharp.reason;
  EXPECT_EQ(sharp.corners.size(), 54u);

  std::vector<std::filesystem::path> images = opencvImages();
  images.push_back(dir / "blank.png");
  images.push_back(dir / "blurred.png");
  const IntrinsicsResult r = calibrateIntrinsics(images, opencvBoard());
  ASSERT_EQ(r.views.size(), 15u);
  EXPECT_FALSE(r.views[13].used);
  EXPECT_FALSE(r.views[14].used);
  EXPECT_NE(r.views[14].rejection.find("blur"), std::string::npos);
  EXPECT_LT(r.rms_px, 0.45);
}

TEST(Intrinsics, NoBoardInAnyImageNamesTheImages) {
  const auto dir = test::scratchDir("calib_noboard");
  cv::Mat noise(240, 320, CV_8UC1);
  cv::randu(noise, 0, 255);
  cv::imwrite((dir / "a.png").string(), noise);
  cv::imwrite((dir / "b.png").string(), cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)));
  try {
    calibrateIntrinsics(listImages(dir), opencvBoard());
    FAIL() << "expected CalibrationError";
  } catch (const CalibrationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no 9x6 board found in any"), std::string::npos) << what;
    EXPECT_NE(what.find("a.png"), std::string::npos) << what;
    EXPECT_NE(what.find("b.png"), std::string::npos) << what;
  }
}

TEST(Intrinsics, UnreadableImageAndMissingFolderAreErrors) {
  const auto dir = test::scratchDir("calib_unreadable");
  { std::ofstream(dir / "broken.png") << "not a png"; }
  EXPECT_THROW(calibrateIntrinsics({dir / "broken.png"}, opencvBoard()), CalibrationError);
  EXPECT_THROW(listImages(dir / "missing"), CalibrationError);
  // A file that starts almost as a PNG does never reaches OpenCV, whose DICOM decoder would
  // claim it and end the process: refused by its first bytes, naming it.
  {
    std::ofstream(dir / "view_01.png", std::ios::binary)
        << std::string("\x89PNG\rDR\0\0\0\x04\0\0\0\x03\x10", 15) << std::string(64, '\xff');
  }
  try {
    calibrateIntrinsics({dir / "view_01.png"}, opencvBoard());
    FAIL() << "expected CalibrationError";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("view_01.png: not a PNG, JPEG, TIFF, BMP or PNM image"),
              std::string::npos)
        << e.what();
  }
}

TEST(Coverage, NamesRegionsWithoutCorners) {
  // Corners only in the left third of a 300×300 image.
  std::vector<std::vector<Eigen::Vector2d>> corners(1);
  for (int y = 10; y < 300; y += 20) corners[0].emplace_back(50, y);
  const Coverage c = computeCoverage(corners, 300, 300);
  EXPECT_EQ(c.counts[0] + c.counts[3] + c.counts[6], 15);
  const std::vector<std::string> expected = {"top",   "top-right", "centre",
                                             "right", "bottom",    "bottom-right"};
  EXPECT_EQ(c.sparse_regions, expected);
}

TEST(Coverage, OpenCvSampleCoversTheCentre) {
  CELLGUARD_REQUIRE_DATA("opencv_chessboard/left01.jpg");
  const IntrinsicsResult r = calibrateIntrinsics(opencvImages(), opencvBoard());
  EXPECT_GT(r.coverage.counts[4], 0);
  const auto png = test::scratchFile("coverage.png");
  std::vector<std::vector<Eigen::Vector2d>> all;
  writeCoverageImage(png, all, 640, 480);
  EXPECT_EQ(cv::imread(png.string()).cols, 640);
}

TEST(BoardSize, Parses) {
  BoardSpec b;
  EXPECT_TRUE(parseBoardSize("9x6", b));
  EXPECT_EQ(b.cols, 9);
  EXPECT_EQ(b.rows, 6);
  EXPECT_FALSE(parseBoardSize("9x", b));
  EXPECT_FALSE(parseBoardSize("9x6x2", b));
  EXPECT_FALSE(parseBoardSize("1x6", b));
}

}  // namespace
}  // namespace cellguard::calib
