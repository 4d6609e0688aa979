// A projector calibration names the camera that put it in the robot frame and the table plane
// its homography maps; a cell refuses one made for another cell (checkProjectorForCell).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "app/ui/projector/projector_calibration.hpp"
#include "config/cell_config.hpp"
#include "config/config_error.hpp"
#include "config/extrinsics_file.hpp"
#include "tests/support/data.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/ui/projector/projector_fixture.hpp"

namespace cellguard::ui::projector {
namespace {

namespace fs = std::filesystem;

class ProjectorIdentity : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratchDir("projector_identity");
    cell_ = config::loadCellConfig(test::sourcePath("config/cells/engine_assembly.yaml"));
    saveProjectorCalibration(file(), testing::engineProjector());
  }

  fs::path file() const { return dir_ / "projector.yaml"; }

  /// Rewrites the pose file with `camera` and `plane` (none: the key left out).
  void writePose(const std::string& camera, const std::optional<Eigen::Vector4d>& plane) const {
    const calib::ProjectorResult c = testing::engineProjector();
    config::ExtrinsicsMetadata md{"inverse camera calibration", 4, 0.3, -1, -1, camera};
    config::saveExtrinsics(projectorPoseFile(file()), c.T_robot_projector, md, "T_robot_projector",
                           c.H_projector_table, plane);
  }

  /// checkProjectorForCell's error, or "" when it takes the calibration.
  std::string refusal() const {
    try {
      checkProjectorForCell(file(), cell_);
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  config::CellConfig cell_;
};

TEST_F(ProjectorIdentity, TheCalibrationsOwnCameraAndTableAreTaken) {
  writePose("kinect_ceiling", Eigen::Vector4d(0, 0, 1, -0.004));  // 4 mm: within 1 cm
  EXPECT_EQ(refusal(), "");
  const calib::ProjectorResult back = loadProjectorCalibration(file());
  EXPECT_NEAR(back.table_plane[3], -0.004, 1e-12);
}

TEST_F(ProjectorIdentity, FilesThatNameNothingAreTaken) {
  writePose("", std::nullopt);
  EXPECT_EQ(refusal(), "");
  // The nominal calibration shipped with the engine cell records its table, at z = 0.
  EXPECT_NO_THROW(checkProjectorForCell(
      test::sourcePath("config/cells/engine_assembly_projector.yaml"), cell_));
}

TEST_F(ProjectorIdentity, AnotherCellsCameraIsRefused) {
  writePose("realsense_side", Eigen::Vector4d(0, 0, 1, 0));
  const std::string why = refusal();
  EXPECT_NE(why.find("projector_pose.yaml: camera:"), std::string::npos) << why;
  EXPECT_NE(why.find("'realsense_side'"), std::string::npos) << why;
  EXPECT_NE(why.find("'kinect_ceiling'"), std::string::npos) << why;
}

TEST_F(ProjectorIdentity, AnotherTableIsRefused) {
  writePose("kinect_ceiling", Eigen::Vector4d(0, 0, 1, -0.05));  // a table 5 cm higher
  std::string why = refusal();
  EXPECT_NE(why.find("projector_pose.yaml: table_plane:"), std::string::npos) << why;
  EXPECT_NE(why.find("z = 0.050 m"), std::string::npos) << why;
  // Tilted by 1 degree about x through the grid's centre: the height there agrees, the tilt not.
  const double a = 1.0 * M_PI / 180.0;
  const auto& g = cell_.workspace.grid;
  const double y = g.origin_y + 0.5 * g.height * g.cell_size;
  writePose("kinect_ceiling", Eigen::Vector4d(0, std::sin(a), std::cos(a), -std::sin(a) * y));
  why = refusal();
  EXPECT_NE(why.find("tilted 1.00 deg"), std::string::npos) << why;
}

TEST_F(ProjectorIdentity, APlaneThatIsNoUpwardUnitNormalIsAnError) {
  writePose("kinect_ceiling", Eigen::Vector4d(0, 0, 2, 0));
  EXPECT_THROW(loadProjectorCalibration(file()), config::ConfigError);
  writePose("kinect_ceiling", Eigen::Vector4d(0, 0, -1, 0));
  try {
    loadProjectorCalibration(file());
    ADD_FAILURE() << "a downward normal was taken";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("table_plane"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cellguard::ui::projector
