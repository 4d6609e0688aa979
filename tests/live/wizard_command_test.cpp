// `cellguard calibrate wizard` end to end on a simulated calibration session: the views are
// captured by themselves from the IR images, the poses come from the joints, and the result
// lands within the stated limits of the scenario's true camera; the projector shows its pattern on
// the board after each view and is calibrated within 2 projector pixels of the true one.
#include <gtest/gtest.h>

#include <fstream>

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
