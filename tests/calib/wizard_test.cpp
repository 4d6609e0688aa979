#include "calib/wizard.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "calib/calib_error.hpp"
#include "tests/support/data.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard::calib {
namespace {

namespace fs = std::filesystem;

// Step 1 on the real OpenCV images from stdin answers; the input then ends at step 2, and a
// second run reports step 1 as done without asking for it again.
TEST(Wizard, SavesEachStepAndResumesWithoutRedoingIt) {
  CELLGUARD_REQUIRE_DATA("opencv_chessboard/left01.jpg");
  const fs::path session = test::scratchFile("wizard");
  fs::create_directories(session / "intrinsics");
  for (const auto& e : fs::directory_iterator(test::dataPath("opencv_chessboard")))
    if (e.path().extension() == ".jpg") fs::copy(e.path(), session / "intrinsics");
  WizardOptions o;
  o.session = session;
  std::istringstream first("9x6\n0.025\n\n");  // board, square, default image folder
  std::ostringstream out1;
  EXPECT_THROW(runWizard(o, first, out1), CalibrationError);  // input ends at step 2
  EXPECT_TRUE(fs::exists(session / "camera.yaml"));
  EXPECT_TRUE(fs::exists(session / "camera_ros.yaml"));
  EXPECT_TRUE(fs::exists(session / "camera_coverage.png"));
  EXPECT_NE(out1.str().find("Step 1/4: camera intrinsics"), std::string::npos);
  EXPECT_NE(out1.str().find("RMS reprojection error 0.4"), std::string::npos) << out1.str();
  std::istringstream second("");
  std::ostringstream out2;
  EXPECT_THROW(runWizard(o, second, out2), CalibrationError);
  EXPECT_NE(out2.str().find("Step 1/4 (camera intrinsics) already done"), std::string::npos)
      << out2.str();
  EXPECT_EQ(out2.str().find("RMS reprojection error"), std::string::npos);
  EXPECT_NE(out2.str().find("Step 2/4: camera in the robot frame"), std::string::npos);
  fs::remove_all(session);
}

}  // namespace
}  // namespace cellguard::calib
