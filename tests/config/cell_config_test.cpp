#include "config/cell_config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "config/camera_file.hpp"
#include "config/config_error.hpp"
#include "config/extrinsics_file.hpp"
#include "tests/support/data.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard::config {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kMinimal = R"(
name: tiny
robot:
  model: ur5
cameras:
  - name: cam
    intrinsics: {width: 512, height: 424, fx: 365, fy: 365, cx: 256, cy: 212}
    pose: {xyz: [0, 0, 2.5], rpy: [3.141592653589793, 0, 0]}
workspace:
  origin: [-2.0, -2.0]
  width: 400
  height: 400
)";

// Parses kMinimal with one line replaced or appended and returns the error message.
std::string errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parseCellConfig(text, "cell.yaml", ".", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = kMinimal;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(CellConfig, MinimalConfigFillsDefaults) {
  const CellConfig c = parseCellConfig(kMinimal, "cell.yaml");
  EXPECT_EQ(c.name, "tiny");
  ASSERT_EQ(c.cameras.size(), 1u);
  EXPECT_DOUBLE_EQ(c.cameras[0].intrinsics.fx, 365.0);
  EXPECT_NEAR(c.cameras[0].T_robot_camera.translation().z(), 2.5, 1e-12);
  EXPECT_NEAR(c.cameras[0].T_robot_camera.rotation()(2, 2), -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.workspace.grid.cell_size, 0.01);
  EXPECT_DOUBLE_EQ(c.zones.danger_margin, geometry::ZoneConfig{}.danger_margin);
  EXPECT_TRUE(c.buttons.empty());
  // "0 = model default" radii are resolved to the UR5's published values.
  EXPECT_GT(c.robot.base_radius, 0.05);
  EXPECT_GT(c.robot.wrist_radius, 0.03);
  EXPECT_NEAR(c.robot.max_joint_speed, 3.14159, 1e-3);
}

TEST(CellConfig, ShippedEngineAssemblyCellLoads) {
  const CellConfig c = loadCellConfig(shippedConfig("cells/engine_assembly.yaml"));
  EXPECT_EQ(c.name, "engine_assembly");
  EXPECT_EQ(c.robot.model, "ur5");
  ASSERT_EQ(c.cameras.size(), 1u);
  EXPECT_EQ(c.cameras[0].intrinsics.width, 512);
  EXPECT_EQ(c.cameras[0].intrinsics.height, 424);
  EXPECT_NEAR(c.cameras[0].T_robot_camera.translation().z() - c.workspace.table_height, 2.5, 0.3);
  ASSERT_EQ(c.buttons.size(), 4u);
  EXPECT_EQ(c.buttons[1].name, "GO");
  EXPECT_EQ(c.buttons[1].button.kind, perception::ButtonKind::kGo);
  EXPECT_DOUBLE_EQ(c.buttons[1].button.radius, 0.05);  // default filled in
  ASSERT_EQ(c.objects.size(), 2u);
  EXPECT_EQ(c.objects[1].name, "rocker_shaft");
  EXPECT_DOUBLE_EQ(c.objects[1].mass, 4.3);
  EXPECT_EQ(c.source, shippedConfig("cells/engine_assembly.yaml"));
}

TEST(CellConfig, ResolvedYamlParsesBackToTheSameConfig) {
  const CellConfig a = loadCellConfig(shippedConfig("cells/engine_assembly.yaml"));
  const std::string text = toYaml(a);
  EXPECT_THAT(text, HasSubstr("danger_margin: 0.7"));
  const CellConfig b = parseCellConfig(text, "resolved.yaml");
  EXPECT_EQ(toYaml(b), text);
  EXPECT_TRUE(a.cameras[0].T_robot_camera.isApprox(b.cameras[0].T_robot_camera, 1e-9));
  EXPECT_TRUE(a.objects[0].T_tool_object.isApprox(b.objects[0].T_tool_object, 1e-9));
}

TEST(CellConfig, OutOfRangeValueNamesFileKeyAndValue) {
  const std::string msg = errorOf(kMinimal + "zones:\n  danger_margin: -0.1\n");
  EXPECT_THAT(msg, HasSubstr("cell.yaml: zones.danger_margin: must be > 0, got -0.1"));
  EXPECT_THAT(msg, HasSubstr("line 14"));
}

TEST(CellConfig, UnknownKeyIsAnErrorWithASuggestion) {
  const std::string msg = errorOf(kMinimal + "zones:\n  danger_margn: 0.3\n");
  EXPECT_THAT(msg, HasSubstr("cell.yaml: zones.danger_margn: unknown key"));
  EXPECT_THAT(msg, HasSubstr("did you mean 'danger_margin'"));
  EXPECT_THAT(errorOf(kMinimal + "colour: red\n"), HasSubstr("cell.yaml: colour: unknown key"));
}

TEST(CellConfig, UnknownKeyInsideAListItemNamesTheItem) {
  const std::string msg = errorOf(replaced("name: cam", "name: cam\n    exposure: 3"));
  EXPECT_THAT(msg, HasSubstr("cameras[0].exposure: unknown key"));
}

TEST(CellConfig, MissingRequiredKey) {
  EXPECT_THAT(errorOf(replaced("  model: ur5\n", "  gripper_length: 0.1\n")),
              HasSubstr("cell.yaml: robot.model: missing required key"));
  EXPECT_THAT(errorOf(replaced("name: tiny\n", "")), HasSubstr("cell.yaml: name: missing"));
}

TEST(CellConfig, WrongTypes) {
  EXPECT_THAT(errorOf(replaced("width: 400", "width: wide")),
              HasSubstr("workspace.width: expected an integer, got 'wide'"));
  EXPECT_THAT(errorOf(replaced("width: 400", "width: 400.5")),
              HasSubstr("workspace.width: expected an integer"));
  EXPECT_THAT(errorOf(replaced("origin: [-2.0, -2.0]", "origin: [-2.0]")),
              HasSubstr("workspace.origin: expected a list of 2 numbers"));
  EXPECT_THAT(errorOf(replaced("origin: [-2.0, -2.0]", "origin: [-2.0, x]")),
              HasSubstr("workspace.origin[1]: expected a number, got 'x'"));
  EXPECT_THAT(errorOf(replaced("robot:\n  model: ur5", "robot: ur5")),
              HasSubstr("robot: expected a map"));
  EXPECT_THAT(errorOf(replaced("fx: 365", "fx: .nan")), HasSubstr("expected a number"));
}

TEST(CellConfig, UnknownRobotModelListsTheValidOnes) {
  const std::string msg = errorOf(replaced("model: ur5", "model: ur7"));
  EXPECT_THAT(msg, HasSubstr("robot.model: must be one of: ur3, ur5, ur10"));
  EXPECT_THAT(msg, HasSubstr("got 'ur7'"));
}

TEST(CellConfig, CrossFieldRules) {
  EXPECT_THAT(errorOf(replaced("fx: 365, fy: 365, cx: 256", "fx: 365, fy: 365, cx: 900")),
              HasSubstr("cameras[0].intrinsics"));
  EXPECT_THAT(errorOf(kMinimal + "buttons:\n  - {name: GO, kind: go, center: [5, 5]}\n"),
              HasSubstr("buttons[0].center: lies outside the workspace grid"));
  EXPECT_THAT(errorOf(kMinimal + "buttons:\n  - {name: GO, kind: go, center: [0, 0]}\n"
                                 "  - {name: GO, kind: stop, center: [0.1, 0]}\n"),
              HasSubstr("buttons[1].name: duplicate name 'GO'"));
  EXPECT_THAT(errorOf(kMinimal + "buttons:\n  - {name: B, kind: jump, center: [0, 0]}\n"),
              HasSubstr("buttons[0].kind: must be one of: go, stop, confirm, enable"));
  EXPECT_THAT(errorOf(replaced("    pose:", "    min_range: 3\n    max_range: 2\n    pose:")),
              HasSubstr("cameras[0].max_range: must be greater than min_range"));
  EXPECT_THAT(errorOf(replaced("    pose:", "    max_range: 40\n    pose:")),
              HasSubstr("cameras[0].max_range"));
  EXPECT_THAT(errorOf(replaced("  width: 400\n  height: 400", "  width: 5000\n  height: 4000")),
              HasSubstr("workspace.height: width × height is 20000000 cells"));
  EXPECT_THAT(errorOf(replaced("cameras:\n  - name: cam", "cameras: []\nx:\n  - name: cam")),
              HasSubstr("unknown key"));
}

TEST(CellConfig, PoseNeedsXyzAndRpy) {
  EXPECT_THAT(errorOf(replaced("pose: {xyz: [0, 0, 2.5], rpy", "pose: {xyz: [0, 0, 2.5], ypr")),
              HasSubstr("cameras[0].pose.rpy: missing required key"));
}

TEST(CellConfig, SyntaxErrorNamesTheLine) {
  EXPECT_THAT(errorOf("name: [unclosed\n"), HasSubstr("cell.yaml: not valid YAML (line"));
  EXPECT_THAT(errorOf("- just\n- a list\n"), HasSubstr("expected a map"));
}

TEST(CellConfig, OverridesAreCheckedLikeTheFile) {
  const CellConfig c = parseCellConfig(kMinimal, "cell.yaml", ".",
                                       {"zones.danger_margin=0.3", "cameras.0.rate_hz=15"});
  EXPECT_DOUBLE_EQ(c.zones.danger_margin, 0.3);
  EXPECT_DOUBLE_EQ(c.cameras[0].rate_hz, 15.0);
  EXPECT_THAT(errorOf(kMinimal, {"zones.danger_margin=-1"}),
              HasSubstr("zones.danger_margin: must be > 0, got -1 (from --set "
                        "zones.danger_margin=-1)"));
  EXPECT_THAT(errorOf(kMinimal, {"cameras.0.rate_hz=0"}),
              HasSubstr("cameras[0].rate_hz: must be in [1, 1000], got 0 (from --set"));
  EXPECT_THAT(errorOf(kMinimal, {"zones.danger_margn=1"}), HasSubstr("unknown key"));
  EXPECT_THAT(errorOf(kMinimal, {"cameras.3.rate_hz=1"}), HasSubstr("no list item 3"));
  EXPECT_THAT(errorOf(kMinimal, {"nonsense"}), HasSubstr("key.path=value"));
}

TEST(CellConfig, MissingFileIsAClearError) {
  try {
    loadCellConfig("/nonexistent/cell.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/cell.yaml: cannot open file"));
  }
}

TEST(CellConfig, IntrinsicsFromAFileNextToTheCell) {
  const auto dir = test::scratchDir("cell_config");
  {
    std::ofstream(dir / "cam.yaml") << "image_width: 640\nimage_height: 480\ncamera_name: c\n"
                                       "camera_matrix: {rows: 3, cols: 3, data: [500, 0, 320, "
                                       "0, 500, 240, 0, 0, 1]}\ndistortion_model: plumb_bob\n"
                                       "distortion_coefficients: {rows: 1, cols: 5, data: "
                                       "[0.1, 0, 0, 0, 0]}\n";
    std::ofstream(dir / "cell.yaml")
        << replaced("intrinsics: {width: 512, height: 424, fx: 365, fy: 365, cx: 256, cy: 212}",
                    "intrinsics_file: cam.yaml");
  }
  const CellConfig c = loadCellConfig(dir / "cell.yaml");
  EXPECT_EQ(c.cameras[0].intrinsics.width, 640);
  EXPECT_DOUBLE_EQ(c.cameras[0].intrinsics.fx, 500.0);
  EXPECT_DOUBLE_EQ(c.cameras[0].intrinsics.distortion[0], 0.1);
  EXPECT_THAT(toYaml(c), HasSubstr("fx: 500"));
  std::ofstream(dir / "both.yaml") << replaced("intrinsics: {",
                                               "intrinsics_file: cam.yaml\n"
                                               "    intrinsics: {");
  EXPECT_THROW(loadCellConfig(dir / "both.yaml"), ConfigError);
  std::filesystem::remove_all(dir);
}

// Tamper-evident: an OpenCV intrinsics file cellguard's calibration wrote for another camera is
// refused, naming both cameras; one written for this camera, or naming none (another tool's),
// is taken, and loadCameraFile reads the name back.
TEST(CellConfig, IntrinsicsFileOfAnotherCameraIsRefused) {
  const auto dir = test::scratchDir("cell_intrinsics_id");
  geometry::Intrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = k.fy = 500;
  k.cx = 320;
  k.cy = 240;
  saveCameraOpenCv(dir / "left.yaml", k, "kinect_left");
  saveCameraOpenCv(dir / "mine.yaml", k, "cam");
  saveCameraOpenCv(dir / "anonymous.yaml", k);
  EXPECT_EQ(loadCameraFile(dir / "left.yaml").camera, "kinect_left");
  EXPECT_EQ(loadCameraFile(dir / "anonymous.yaml").camera, "");
  const std::string inline_k =
      "intrinsics: {width: 512, height: 424, fx: 365, fy: 365, cx: 256, cy: 212}";
  for (const char* name : {"left", "mine", "anonymous"}) {
    std::ofstream(dir / (std::string(name) + "_cell.yaml"))
        << replaced(inline_k, std::string("intrinsics_file: ") + name + ".yaml");
  }
  try {
    loadCellConfig(dir / "left_cell.yaml");
    ADD_FAILURE() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cameras[0].intrinsics_file"));
    EXPECT_THAT(e.what(),
                HasSubstr("calibration of camera 'kinect_left', not of this camera 'cam'"));
  }
  EXPECT_DOUBLE_EQ(loadCellConfig(dir / "mine_cell.yaml").cameras[0].intrinsics.fx, 500.0);
  EXPECT_DOUBLE_EQ(loadCellConfig(dir / "anonymous_cell.yaml").cameras[0].intrinsics.fx, 500.0);
  std::filesystem::remove_all(dir);
}

TEST(CellConfig, PoseFromACalibrationsExtrinsicsFile) {
  const auto dir = test::scratchDir("cell_pose");
  // A camera 2.4 m up looking down, turned 0.3 rad about the vertical: what `calibrate
  // extrinsics --out extrinsics.yaml` writes.
  const Eigen::Isometry3d T = Eigen::Translation3d(0.1, -0.2, 2.4) *
                              Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(3.1, Eigen::Vector3d::UnitX());
  saveExtrinsics(dir / "extrinsics.yaml", T, {"touch points", 4, -1, 1.5, 0.2, "cam"});
  const std::string pose_line = "pose: {xyz: [0, 0, 2.5], rpy: [3.141592653589793, 0, 0]}";
  std::ofstream(dir / "cell.yaml") << replaced(pose_line, "extrinsics_file: extrinsics.yaml");
  const CellConfig c = loadCellConfig(dir / "cell.yaml");
  EXPECT_TRUE(c.cameras[0].T_robot_camera.isApprox(T, 1e-12));
  // The resolved printout inlines the pose, and reads back to the same transform.
  const std::string resolved = toYaml(c);
  EXPECT_THAT(resolved, HasSubstr("pose:"));
  EXPECT_THAT(resolved, Not(HasSubstr("extrinsics_file")));
  EXPECT_TRUE(
      parseCellConfig(resolved, "resolved.yaml").cameras[0].T_robot_camera.isApprox(T, 1e-9));

  std::ofstream(dir / "both.yaml")
      << replaced(pose_line, pose_line + "\n    extrinsics_file: extrinsics.yaml");
  std::ofstream(dir / "neither.yaml") << replaced(pose_line, "rate_hz: 30");
  std::ofstream(dir / "missing.yaml") << replaced(pose_line, "extrinsics_file: nowhere.yaml");
  for (const char* name : {"both.yaml", "neither.yaml"}) {
    try {
      loadCellConfig(dir / name);
      ADD_FAILURE() << name << ": expected ConfigError";
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr("cameras[0].pose"));
      EXPECT_THAT(e.what(), HasSubstr("give exactly one of 'pose' and 'extrinsics_file'"));
    }
  }
  try {
    loadCellConfig(dir / "missing.yaml");
    ADD_FAILURE() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("nowhere.yaml"));
  }
  // Tamper-evident: the calibration of another camera is refused, naming both; a file that
  // names no camera (another tool's) is taken.
  saveExtrinsics(dir / "other.yaml", T, {"touch points", 4, -1, 1.5, 0.2, "kinect_left"});
  std::ofstream(dir / "other_cell.yaml") << replaced(pose_line, "extrinsics_file: other.yaml");
  try {
    loadCellConfig(dir / "other_cell.yaml");
    ADD_FAILURE() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cameras[0].extrinsics_file"));
    EXPECT_THAT(e.what(),
                HasSubstr("calibration of camera 'kinect_left', not of this camera 'cam'"));
  }
  saveExtrinsics(dir / "anonymous.yaml", T, {"touch points", 4, -1, 1.5, 0.2, ""});
  std::ofstream(dir / "anonymous_cell.yaml")
      << replaced(pose_line, "extrinsics_file: anonymous.yaml");
  EXPECT_TRUE(loadCellConfig(dir / "anonymous_cell.yaml").cameras[0].T_robot_camera.isApprox(T));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cellguard::config
