#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "app/sim/sim_dataset_writer.hpp"
#include "config/config_error.hpp"
#include "config/dataset_info.hpp"
#include "config/scenario.hpp"
#include "tests/app/sim_support.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard {
namespace {

std::string errorOf(const std::string& yaml) {
  const std::string head =
      "name: t\ncell: " + config::shippedConfig("cells/engine_assembly.yaml").string() + "\n";
  try {
    config::parseScenario(head + yaml, "bad.yaml", ".");
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioConfigTest, ErrorsNameTheFileAndKey) {
  EXPECT_NE(errorOf("duraton: 5\n").find("bad.yaml: duraton: unknown key"), std::string::npos)
      << errorOf("duraton: 5\n");
  EXPECT_NE(errorOf("person: {start: [0, 1], actions: [{type: walk, to: [0, 1], hand: left}]}\n")
                .find("bad.yaml: person.actions[0].hand: does not apply to 'walk'"),
            std::string::npos);
  EXPECT_NE(errorOf("person: {start: [0, 1], actions: [{type: press, button: JUMP}]}\n")
                .find("person.actions[0].button: 'JUMP' is not a button of the cell"),
            std::string::npos);
  EXPECT_NE(errorOf("robot: {trajectory: [{q: [0, 0, 0, 0, 0, 0]}]}\n")
                .find("robot.trajectory[0].duration: give exactly one of"),
            std::string::npos);
  EXPECT_NE(
      errorOf("faults: [{type: invalid_depth, start: 1, duration: 1, region: [0, 0, 900, 9]}]\n")
          .find("faults[0].region"),
      std::string::npos);
  EXPECT_NE(errorOf("mode: fast\n").find("bad.yaml: mode: must be one of"), std::string::npos);
}

TEST(ScenarioConfigTest, FaultCameraKeyNamesACellCamera) {
  const std::string head =
      "name: t\ncell: " + config::shippedConfig("cells/engine_assembly.yaml").string() + "\n";
  const config::ScenarioConfig s = config::parseScenario(
      head + "faults: [{type: frozen_frames, start: 1, duration: 1, camera: kinect_ceiling}]\n",
      "ok.yaml", ".");
  EXPECT_EQ(s.faults.at(0).camera, "kinect_ceiling");
  const std::string unknown = errorOf(
      "faults: [{type: dropped_frames, start: 1, duration: 1}, "
      "{type: camera_bump, start: 2, camera: side}]\n");
  EXPECT_NE(unknown.find("bad.yaml: faults[1].camera: 'side' is not a camera of the cell "
                         "('kinect_ceiling')"),
            std::string::npos)
      << unknown;
  const std::string joints =
      errorOf("faults: [{type: joints_stop, start: 1, duration: 1, camera: kinect_ceiling}]\n");
  EXPECT_NE(joints.find("bad.yaml: faults[0].camera: does not apply to 'joints_stop'"),
            std::string::npos)
      << joints;
  EXPECT_NE(errorOf("faults: [{type: frozen_frames, start: 1, duration: 1, camera: ''}]\n")
                .find("bad.yaml: faults[0].camera"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: [{type: frozen_frames, start: 1, duration: 1, camera: [a]}]\n")
                .find("bad.yaml: faults[0].camera"),
            std::string::npos);
}

TEST(ScenarioConfigTest, CalibrationCameraNamesTheCellCameraThatIsCalibrated) {
  // Without the key the first camera is calibrated; with it, the camera named.
  EXPECT_EQ(config::calibratedCamera(test::scenario("calibration")), 0);
  const config::ScenarioConfig two = test::scenario("calibration_2cam");
  ASSERT_EQ(config::calibratedCamera(two), 1);
  EXPECT_EQ(two.cell.cameras.at(1).name, "kinect_second");
  const geometry::CameraConfig truth = config::trueCamera(two);
  EXPECT_EQ(truth.name, "kinect_second");
  EXPECT_NEAR(
      (truth.T_robot_camera.translation() - two.cell.cameras.at(1).T_robot_camera.translation())
          .norm(),
      two.calibration.camera_position_offset.norm(), 1e-12);
  EXPECT_DOUBLE_EQ(truth.intrinsics.fx,
                   two.cell.cameras.at(1).intrinsics.fx * two.calibration.fx_scale);
  const std::string unknown = errorOf("calibration: {camera: kinect_second}\n");
  EXPECT_NE(unknown.find("bad.yaml: calibration.camera: 'kinect_second' is not a camera of the "
                         "cell ('kinect_ceiling')"),
            std::string::npos)
      << unknown;
  EXPECT_NE(errorOf("calibration: {camera: ''}\n").find("bad.yaml: calibration.camera"),
            std::string::npos);
}

TEST(ScenarioConfigTest, AllShippedScenariosParse) {
  for (const char* name :
       {"engine_assembly", "intrusions", "static_object", "buttons", "empty_cell", "faults",
        "approaches", "behind_the_arm_2cam", "calibration", "calibration_2cam"})
    EXPECT_NO_THROW(test::scenario(name)) << name;
}

TEST(DatasetInfoTest, RoundTripsAndRejectsBadKeys) {
  config::DatasetInfo info;
  info.name = "x";
  info.cameras = {{"kinect", 512, 424, 30.0, "depth", ""}};
  info.frame_count = 3;
  info.seed = 4;
  const config::DatasetInfo back = config::parseDatasetInfo(config::toYaml(info), "d.yaml");
  EXPECT_EQ(back.frame_count, 3);
  EXPECT_EQ(back.cameras.front().width, 512);
  try {
    config::parseDatasetInfo(
        "name: x\ncameras: [{name: k, width: 5, height: 5}]\nframe_count: 3\nframes: 3\n",
        "d.yaml");
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("d.yaml: frames: unknown key"), std::string::npos)
        << e.what();
  }
}

TEST(DatasetWriterTest, WritesTheLayout) {
  auto s = test::scenario("faults");
  s.duration = 0.1;
  sim::Simulator sim(s);
  const auto dir = test::scratchFile("dataset_writer");
  sim::SimDatasetWriter writer(dir, s.cell, {true, 1});
  sim::SimFrame first;
  while (!sim.done()) {
    const sim::SimFrame f = sim.step();
    if (f.depth.index == 0) first = f;
    writer.write(f);
  }
  config::DatasetInfo info;
  info.name = s.name;
  writer.finish(info);
  const config::DatasetInfo back = config::loadDatasetInfo(dir / "dataset.yaml");
  EXPECT_EQ(back.frame_count, 3);
  EXPECT_TRUE(back.synthetic);
  EXPECT_EQ(back.cameras.front().cloud_dir, "clouds");
  const cv::Mat png = cv::imread((dir / "depth/000000.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(png.type(), CV_16UC1);
  EXPECT_EQ(std::vector<std::uint16_t>(png.begin<std::uint16_t>(), png.end<std::uint16_t>()),
            first.depth.depth_mm);
  EXPECT_GT(std::filesystem::file_size(dir / "clouds/000002.pcd"), 512u * 424u * 12u);
  EXPECT_TRUE(std::filesystem::exists(dir / "truth/000002_person.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "truth/000002_objects.png"));
  EXPECT_NO_THROW(config::loadCellConfig(dir / "cell.yaml"));
  std::ifstream truth(dir / "truth.csv");
  std::string line;
  int lines = 0;
  while (std::getline(truth, line)) ++lines;
  EXPECT_EQ(lines, 4);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cellguard
