#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "config/cell_config.hpp"
#include "config/config_error.hpp"
#include "config/separation_check.hpp"

namespace cellguard::config {
namespace {

using ::testing::HasSubstr;

// A UR5 cell with a 4.2 m grid and the engine cell's timing: S = 0.795 m (see
// tests/perception/separation_test.cpp for the hand computation).
const std::string kCell = R"(
name: sized
robot:
  model: ur5
cameras:
  - name: cam
    intrinsics: {width: 512, height: 424, fx: 365, fy: 365, cx: 256, cy: 212}
    pose: {xyz: [0, 0, 2.5], rpy: [3.141592653589793, 0, 0]}
    rate_hz: 30
workspace:
  origin: [-2.1, -2.1]
  width: 420
  height: 420
zones:
  robot_margin: 0.10
  danger_margin: 0.70
  min_cluster_size: 12
separation:
  camera_latency: 0.1
  processing: 0.003
  link_latency: 0.008
  robot_stop_time: 0.15
  robot_stop_distance: 0.06
  max_tool_speed: 0.25
  approach_speed: 1.6
  position_uncertainty: 0.02
)";

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = kCell;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string errorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parseCellConfig(text, "cell.yaml", ".", sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SeparationConfig, ParsesEveryFieldAndPrintsIt) {
  const CellConfig c = parseCellConfig(
      kCell + "  deceleration: 2.5\n", "cell.yaml", ".",
      {"zones.mode=speed_separation", "monitor.confirm.max_object_height=0.3",
       "monitor.fail_safe.joint_period=0.002", "monitor.fail_safe.max_joint_gap=5"});
  EXPECT_EQ(c.separation.mode, perception::ZoneMode::kSpeedSeparation);
  EXPECT_DOUBLE_EQ(c.separation.camera_latency, 0.1);
  EXPECT_DOUBLE_EQ(c.separation.robot_stop_time, 0.15);
  EXPECT_DOUBLE_EQ(c.separation.robot_stop_distance, 0.06);
  EXPECT_DOUBLE_EQ(c.separation.deceleration, 2.5);
  EXPECT_DOUBLE_EQ(c.monitor.confirm.max_object_height, 0.3);
  EXPECT_DOUBLE_EQ(c.monitor.fail_safe.joint_period, 0.002);
  EXPECT_DOUBLE_EQ(c.monitor.fail_safe.max_joint_gap, 5.0);
  const std::string text = toYaml(c);
  EXPECT_THAT(text, HasSubstr("mode: speed_separation"));
  EXPECT_THAT(text, HasSubstr("robot_stop_time: 0.15"));
  EXPECT_THAT(text, HasSubstr("max_object_height: 0.3"));
  EXPECT_THAT(text, HasSubstr("joint_period: 0.002"));
  EXPECT_THAT(text, HasSubstr("# m/s, tool and elbow speed limit"));
  const CellConfig back = parseCellConfig(text, "resolved.yaml");
  EXPECT_EQ(toYaml(back), text);
  EXPECT_EQ(back.separation.mode, perception::ZoneMode::kSpeedSeparation);
  EXPECT_DOUBLE_EQ(monitorSetup(back).separation.robot_stop_distance, 0.06);
}

TEST(SeparationConfig, ButtonObstructionTime) {
  const CellConfig c = parseCellConfig(
      kCell +
          "buttons:\n  - {name: GO, kind: go, center: [1.5, 1.5], obstruction_time: 8}\n"
          "  - {name: STOP, kind: stop, center: [-1.5, 1.5]}\n",
      "cell.yaml");
  EXPECT_DOUBLE_EQ(c.buttons[0].button.obstruction_time, 8.0);
  EXPECT_DOUBLE_EQ(c.buttons[1].button.obstruction_time, 5.0);  // the default
  EXPECT_THAT(toYaml(c), HasSubstr("obstruction_time: 8"));
  EXPECT_THAT(errorOf(kCell + "buttons:\n  - {name: GO, kind: go, center: [1.5, 1.5], "
                              "obstruction_time: 0}\n"),
              HasSubstr("cell.yaml: buttons[0].obstruction_time: must be > 0"));
}

TEST(SeparationConfig, StrictKeysTypesAndRanges) {
  EXPECT_THAT(errorOf(kCell + "  camera_latncy: 0.1\n"),
              HasSubstr("separation.camera_latncy: unknown key (did you mean 'camera_latency'?)"));
  EXPECT_THAT(errorOf(replaced("approach_speed: 1.6", "approach_speed: 1.0")),
              HasSubstr("separation.approach_speed: must be"));
  EXPECT_THAT(errorOf(replaced("max_tool_speed: 0.25", "max_tool_speed: fast")),
              HasSubstr("separation.max_tool_speed: expected a number, got 'fast'"));
  EXPECT_THAT(errorOf(replaced("robot_stop_time: 0.15", "robot_stop_time: -1")),
              HasSubstr("separation.robot_stop_time: must be"));
  EXPECT_THAT(errorOf(kCell, {"zones.mode=sideways"}),
              HasSubstr("zones.mode: must be one of: fixed, speed_separation"));
  EXPECT_THAT(errorOf(kCell, {"monitor.confirm.max_object_height=0"}),
              HasSubstr("monitor.confirm.max_object_height: must be > 0"));
  EXPECT_THAT(errorOf(kCell, {"monitor.fail_safe.max_joint_gap=0.5"}),
              HasSubstr("monitor.fail_safe.max_joint_gap: must be"));
  EXPECT_THAT(errorOf(kCell, {"monitor.fail_safe.joint_period=0"}),
              HasSubstr("monitor.fail_safe.joint_period: must be"));
}

TEST(SeparationConfig, UndersizedZoneIsRefusedUnlessAllowed) {
  const CellConfig ok = parseCellConfig(kCell, "cell.yaml");
  EXPECT_NO_THROW(requireSizedZone(ok, false));
  EXPECT_NEAR(separationReport(ok).required, 0.795017, 1e-6);
  const CellConfig small = parseCellConfig(kCell, "cell.yaml", ".", {"zones.danger_margin=0.05"});
  EXPECT_NO_THROW(requireSizedZone(small, true));
  try {
    requireSizedZone(small, false);
    ADD_FAILURE() << "an undersized zone was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.keyPath(), "zones.danger_margin");
    EXPECT_THAT(e.what(), HasSubstr("leaves 0.15 m of the required 0.80 m"));
    EXPECT_THAT(e.what(), HasSubstr("short by 0.65 m"));
    EXPECT_THAT(e.what(), HasSubstr("--allow-undersized"));
  }
  const std::string text = separationText(small, separationReport(small));
  EXPECT_THAT(text, HasSubstr("UNDERSIZED"));
  EXPECT_THAT(text, HasSubstr("[separation.camera_latency]"));
  EXPECT_THAT(separationText(ok, separationReport(ok)), HasSubstr("sufficient"));
}

TEST(SeparationConfig, GridMustHoldTheReachableZone) {
  // UR5 flange reach sqrt((0.425 + 0.39225 + 0.09465)² + 0.10915²) + 0.0823 = 1.0007 m, gripper
  // 0.15 + 0.05: 1.2007 m; with ω + Δω = 0.8 m a disk of 2.0007 m.
  const std::string grid = "origin: [-2.1, -2.1]\n  width: 420\n  height: 420";
  const std::string msg =
      errorOf(replaced(grid, "origin: [-2.0, -2.0]\n  width: 400\n  height: 400"));
  EXPECT_THAT(msg, HasSubstr("cell.yaml: workspace.origin: the grid spans x in [-2.00, 2.00] m"));
  EXPECT_THAT(msg, HasSubstr("disk of radius 2.001 m"));
  EXPECT_THAT(msg, HasSubstr("robot.max_reach"));
  EXPECT_THAT(errorOf(replaced(grid, "origin: [-2.1, -2.1]\n  width: 410\n  height: 420")),
              HasSubstr("workspace.width:"));
  EXPECT_THAT(errorOf(replaced(grid, "origin: [-2.1, -2.1]\n  width: 420\n  height: 410")),
              HasSubstr("workspace.height:"));
  EXPECT_EQ(errorOf(kCell), "no error");
  // A reach the controller enforces shrinks the zone.
  const std::string small = replaced(grid, "origin: [-1.9, -1.9]\n  width: 380\n  height: 380");
  EXPECT_THAT(errorOf(small), HasSubstr("workspace.origin:"));
  EXPECT_EQ(errorOf(small, {"robot.max_reach=0.9"}), "no error");
  const CellConfig c = parseCellConfig(kCell, "cell.yaml", ".", {"robot.max_reach=0.9"});
  EXPECT_NEAR(reachableZoneRadius(c), 0.9 + 0.2 + 0.8, 1e-9);
}

TEST(SeparationConfig, ESeriesMustStateItsStoppingLimits) {
  const std::string e = replaced("model: ur5", "model: ur5e");
  EXPECT_EQ(errorOf(e), "no error");
  EXPECT_THAT(errorOf(e, {"separation.robot_stop_time=0"}),
              HasSubstr("cell.yaml: separation.robot_stop_time: robot.model ur5e has no "
                        "published stopping figures"));
}

TEST(SeparationConfig, ShippedCellsAreSized) {
  for (const char* name : {"cells/engine_assembly.yaml", "cells/tabletop_kinect.yaml"}) {
    const CellConfig c = loadCellConfig(shippedConfig(name));
    const perception::SeparationReport r = separationReport(c);
    EXPECT_TRUE(r.sufficient) << name << ": " << r.required << " m > " << r.configured << " m";
    EXPECT_NO_THROW(requireSizedZone(c, false)) << name;
    // Stated, not left out: the stopping figures come from the cell, not the table.
    EXPECT_GT(c.separation.robot_stop_time, 0.0) << name;
    EXPECT_GT(c.separation.robot_stop_distance, 0.0) << name;
  }
}

}  // namespace
}  // namespace cellguard::config
