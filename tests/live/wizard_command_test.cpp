// `cellguard calibrate wizard` end to end on a simulated calibration session: the views are
// captured by themselves from the IR images, the poses come from the joints, and the result
// lands within the stated limits of the scenario's true camera; the projector shows its pattern on
// the board after each view and is calibrated within 2 projector pixels of the true one.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "config/cell_config.hpp"
#include "config/extrinsics_file.hpp"
#include "tests/live/live_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::test {
namespace {

const std::string kExe = CELLGUARD_EXE;

std::string cell() { return sourcePath("config/cells/engine_assembly.yaml").string(); }
std::string scenario() { return sourcePath("datasets/scenarios/calibration.yaml").string(); }

TEST(WizardCommand, AutoOnASimulatedSessionRecoversTheTrueCameraAndWritesACellThatLoads) {
  const auto dir = freshDir("wizard_auto");
  const std::string out = (dir / "session").string();
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(runCommand(kExe + " calibrate wizard " + cell() + " --source sim:" + scenario() +
                       "@max --auto --out " + out + " >" + log + " 2>&1"),
            0)
      << lines(log).back();
  for (const char* f : {"camera.yaml", "extrinsics.yaml", "poses.yaml", "check.txt", "cell.yaml",
                        "report.json", "intrinsics/view_01.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "session" / f)) << f;
  }
  expectCalibrationWithinLimits(dir / "session" / "report.json");
  // The cell the wizard wrote is one `cellguard config` accepts, with the calibrated camera.
  EXPECT_EQ(runCommand(kExe + " config " + out + "/cell.yaml >" + (dir / "config.txt").string() +
                       " 2>&1"),
            0)
      << lines(dir / "config.txt").back();
  const auto written = lines(dir / "session" / "cell.yaml");
  const auto has = [&](const std::string& text) {
    return std::any_of(written.begin(), written.end(),
                       [&](const std::string& l) { return l.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(has("extrinsics_file: extrinsics.yaml"));
  EXPECT_TRUE(has("intrinsics_file: camera.yaml"));

  // A second run resumes: every step is done, nothing is captured again.
  ASSERT_EQ(runCommand(kExe + " calibrate wizard " + cell() + " --source sim:" + scenario() +
                       "@max --auto --out " + out + " >" + log + " 2>&1"),
            0);
  int done = 0;
  for (const auto& l : lines(log)) done += l.find("already done") != std::string::npos ? 1 : 0;
  EXPECT_EQ(done, 5);
}

// The second camera of a two-camera cell, from the simulator's session for it: its frames and IR
// images are that camera's, and the cell written has its calibration and the first camera's as
// they were. Without a projector in the session, the projector step is skipped.
TEST(WizardCommand, TheCameraNamedIsCalibratedFromItsOwnFramesInATwoCameraCell) {
  const auto dir = freshDir("wizard_second_camera");
  const std::string out = (dir / "session").string();
  const std::string log = (dir / "log.txt").string();
  const std::string cell2 = sourcePath("config/cells/engine_assembly_2cam.yaml").string();
  ASSERT_EQ(
      runCommand(kExe + " calibrate wizard " + cell2 + " --camera kinect_second --source sim:" +
                 sourcePath("datasets/scenarios/calibration_2cam.yaml").string() +
                 "@max --auto --out " + out + " >" + log + " 2>&1"),
      0)
      << lines(log).back();
  const auto report = nlohmann::json::parse(std::ifstream(dir / "session" / "report.json"));
  EXPECT_EQ(report["camera"], "kinect_second");
  EXPECT_TRUE(report["check"]["passed"].get<bool>());
  EXPECT_TRUE(report["projector"]["skipped"].get<bool>());
  EXPECT_GE(report["capture"]["views"].get<int>(), 15);
  // Against that camera's truth (the limits of the first camera's session; the principal point
  // is looser: the board stays in the middle of the far camera's image).
  const nlohmann::json& t = report["truth"];
  EXPECT_LT(t["fx_error_rel"].get<double>(), 0.005) << t.dump();
  EXPECT_LT(t["fy_error_rel"].get<double>(), 0.005) << t.dump();
  EXPECT_LT(t["cx_error_px"].get<double>(), 1.5) << t.dump();
  EXPECT_LT(t["cy_error_px"].get<double>(), 1.5) << t.dump();
  EXPECT_LT(t["camera_position_error_m"].get<double>(), 0.005) << t.dump();
  EXPECT_LT(t["camera_rotation_error_deg"].get<double>(), 0.2) << t.dump();
  // The cell written: the second camera from the files, the first as it was.
  const config::CellConfig written = config::loadCellConfig(dir / "session" / "cell.yaml");
  const config::CellConfig nominal = config::loadCellConfig(cell2);
  ASSERT_EQ(written.cameras.size(), 2u);
  EXPECT_EQ(written.cameras[0].intrinsics.fx, nominal.cameras[0].intrinsics.fx);
  EXPECT_TRUE(written.cameras[0].T_robot_camera.isApprox(nominal.cameras[0].T_robot_camera));
  const auto& second = written.cameras[1];
  EXPECT_EQ(second.name, "kinect_second");
  EXPECT_NE(second.intrinsics.fx, nominal.cameras[1].intrinsics.fx);
  EXPECT_EQ(config::loadExtrinsicsFile(dir / "session" / "extrinsics.yaml").metadata.camera,
            "kinect_second");

  // Resuming that folder for the other camera is refused.
  EXPECT_EQ(runCommand(kExe + " calibrate wizard " + cell2 +
                       " --camera kinect_ceiling --source sim:" + scenario() +
                       "@max --auto --out " + out + " >" + log + " 2>&1"),
            1);
  EXPECT_NE(lines(log).back().find("holds the session of camera 'kinect_second'"),
            std::string::npos)
      << lines(log).back();
}

TEST(WizardCommand, ACameraThatTheCellOrTheSimulatedSessionLacksIsRefusedNamingIt) {
  const auto dir = freshDir("wizard_which_camera");
  const std::string log = (dir / "log.txt").string();
  const std::string cell2 = sourcePath("config/cells/engine_assembly_2cam.yaml").string();
  EXPECT_EQ(runCommand(kExe + " calibrate wizard " + cell2 +
                       " --camera kinect_side --source sim:" + scenario() + "@max --auto --out " +
                       (dir / "a").string() + " >" + log + " 2>&1"),
            1);
  EXPECT_NE(lines(log).back().find("--camera 'kinect_side' is not a camera of"), std::string::npos)
      << lines(log).back();
  EXPECT_NE(lines(log).back().find("'kinect_ceiling', 'kinect_second'"), std::string::npos);
  // The session simulates the second camera only: calibrating the first from it would find no
  // board, so it is refused before anything is captured.
  EXPECT_EQ(
      runCommand(kExe + " calibrate wizard " + cell2 + " --camera kinect_ceiling --source sim:" +
                 sourcePath("datasets/scenarios/calibration_2cam.yaml").string() +
                 "@max --auto --out " + (dir / "b").string() + " >" + log + " 2>&1"),
      1);
  EXPECT_NE(lines(log).back().find("calibrates camera 'kinect_second' (its calibration.camera)"),
            std::string::npos)
      << lines(log).back();
  EXPECT_FALSE(std::filesystem::exists(dir / "b" / "poses.yaml"));
}

TEST(WizardCommand, ASourceWithoutAnIrImageIsRefusedSayingSo) {
  const auto dir = freshDir("wizard_no_ir");
  const std::string log = (dir / "log.txt").string();
  EXPECT_EQ(
      runCommand(kExe + " calibrate wizard " + cell() +
                 " --source sim:" + sourcePath("datasets/scenarios/empty_cell.yaml").string() +
                 "@max --auto --board 9x6 --out " + (dir / "s").string() + " >" + log + " 2>&1"),
      1);
  EXPECT_NE(lines(log).back().find("no amplitude (IR) image"), std::string::npos)
      << lines(log).back();
}

}  // namespace
}  // namespace cellguard::test
