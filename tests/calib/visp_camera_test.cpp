#include "calib/visp_camera.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "calib/calib_error.hpp"
#include "tests/support/data.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard::calib {
namespace {

TEST(VispCamera, ReadsFrankaCameraXmlAsInReference) {
  CELLGUARD_REQUIRE_DATA("visp_handeye_eye_in_hand/franka_camera.xml");
  const auto k = loadVispCameraXml(test::dataPath("visp_handeye_eye_in_hand/franka_camera.xml"));
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  // REFERENCE.md: px 607.5931, py 607.5750, u0 323.4628, v0 243.2553, no distortion.
  EXPECT_NEAR(k.fx, 607.5931, 1e-4);
  EXPECT_NEAR(k.fy, 607.5750, 1e-4);
  EXPECT_NEAR(k.cx, 323.4628, 1e-4);
  EXPECT_NEAR(k.cy, 243.2553, 1e-4);
  for (double d : k.distortion) EXPECT_EQ(d, 0.0);
  EXPECT_EQ(findVispCameraXml(test::dataPath("visp_handeye_eye_in_hand")).filename(),
            "franka_camera.xml");
}

TEST(VispCamera, PrefersTheDistortionModelAndNamesAMissingTag) {
  const auto dir = test::scratchDir("visp_xml");
  const auto path = dir / "cam_camera.xml";
  std::ofstream(path) << "<root><camera><name>A</name><image_width>320</image_width>"
                         "<image_height>240</image_height><!-- <px>1</px> -->"
                         "<model><type>perspectiveProjWithoutDistortion</type><px>300</px>"
                         "<py>301</py><u0>160</u0><v0>120</v0></model>"
                         "<model><type>perspectiveProjWithDistortion</type><px>310</px>"
                         "<py>311</py><u0>161</u0><v0>121</v0><kud>-0.1</kud><kdu>0.1</kdu>"
                         "</model></camera></root>";
  const auto k = loadVispCameraXml(path);
  EXPECT_EQ(k.fx, 310);
  EXPECT_EQ(k.cy, 121);
  EXPECT_EQ(k.distortion[0], -0.1);
  std::ofstream(path) << "<root><camera><image_width>320</image_width><image_height>240"
                         "</image_height><model><type>perspectiveProjWithoutDistortion</type>"
                         "<px>300</px><u0>160</u0><v0>120</v0></model></camera></root>";
  try {
    loadVispCameraXml(path);
    FAIL() << "expected CalibrationError";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("no <py>"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cellguard::calib
