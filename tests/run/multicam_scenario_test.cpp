// datasets/scenarios/behind_the_arm_2cam.yaml: two cameras watch the engine cell while the
// operator reaches in under the raised arm. The fused monitor sees the hand that the arm hides
// from the ceiling camera, halts on it, and the same cell without the person runs without a
// false halt. Each run is the simulator and the monitor in closed loop (a few seconds).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/run/scenario_run.hpp"
#include "app/sim/simulator.hpp"
#include "config/cell_config.hpp"
#include "config/scenario.hpp"
#include "perception/monitor.hpp"
#include "tests/run/run_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::run {
namespace {

config::ScenarioConfig behindTheArm() {
  return config::loadScenario(test::sourcePath("datasets/scenarios/behind_the_arm_2cam.yaml"));
}

TEST(MultiCameraScenario, TheFusedMonitorHaltsOnTheHandTheArmHidesFromTheCeilingCamera) {
  const config::ScenarioConfig scenario = behindTheArm();
  ASSERT_EQ(scenario.cell.cameras.size(), 2u);
  sim::Simulator simulator(scenario);
  // The fused monitor drives the robot; a monitor of the ceiling camera alone watches the same
  // frames beside it.
  perception::Monitor fused(config::monitorSetup(scenario.cell));
  perception::Monitor ceiling(config::monitorSetup(scenario.cell, 0));
  sim::RobotCommand command;
  // Frames with the person's cells the ceiling camera sees as robot-hidden, those cells, and the
  // ones of them the fused monitor has seen, in a change cluster.
  int hidden_hand_frames = 0, hidden_cells = 0, seen_cells = 0, halted = 0;
  while (!simulator.done()) {
    sim::SimFrame frame = simulator.step(command);
    for (const auto& reading : frame.joint_readings) {
      fused.addRobotState(reading);
      ceiling.addRobotState(reading);
    }
    if (!frame.delivered) continue;
    const perception::FrameResult one = ceiling.process(frame.depth, frame.robot_state);
    const perception::FrameResult r = fused.process(sim::takeFrames(frame), frame.robot_state);
    command.may_move = r.robotMayMove();
    if (!r.evaluated || !one.evaluated) continue;
    int hidden = 0, seen = 0;
    const geometry::Mask& person = frame.truth.person_mask;
    for (int c = 0; c < person.size(); ++c) {
      if (!person.at(c) || !ceiling.robotHidden()[static_cast<size_t>(c)]) continue;
      ++hidden;
      const bool known = !std::isnan(fused.currentHeights()[static_cast<size_t>(c)]);
      seen += known && fused.clusters().label[static_cast<size_t>(c)] >= 0 ? 1 : 0;
    }
    if (hidden < 20) continue;  // a hand's worth of cells, not a fringe
    ++hidden_hand_frames;
    hidden_cells += hidden;
    seen_cells += seen;
    halted += r.state == perception::SafetyState::kHalt ? 1 : 0;
  }
  // Both reaches hold the hand under the arm for 0.8 s; the monitor halts throughout.
  EXPECT_GE(hidden_hand_frames, 30);
  EXPECT_EQ(halted, hidden_hand_frames);
  // The second camera sees part of the hand under the arm (the operator's own forearm hides the
  // rest from its corner): 1 023 of the 2 914 hidden cell-frames, over 53 frames, when this test
  // was written.
  EXPECT_GE(seen_cells, hidden_cells / 4) << seen_cells << " of " << hidden_cells;
}

TEST(MultiCameraScenario, TheScenarioHaltsEveryReachAndTheEmptyCellHasNoFalseHalt) {
  ScenarioRunOptions o;
  o.runner.out = test::freshDir("behind_the_arm_out");
  o.runner.video = false;
  o.runner.progress = false;
  const ScenarioResult result =
      runScenario(test::sourcePath("datasets/scenarios/behind_the_arm_2cam.yaml"), o);
  ASSERT_TRUE(result.summary.truth.has_value());
  const TruthMetrics& t = *result.summary.truth;
  EXPECT_EQ(t.intrusions, 2);
  EXPECT_EQ(t.missed_intrusions, 0);
  EXPECT_EQ(t.false_halts, 0);
  ASSERT_TRUE(t.contacts.has_value());
  EXPECT_EQ(*t.contacts, 0);

  // Nobody in the cell: after learning and ENABLE+GO, no frame has a HALT reason.
  config::ScenarioConfig empty = behindTheArm();
  empty.person.present = false;
  sim::Simulator simulator(empty);
  perception::Monitor monitor(config::monitorSetup(empty.cell));
  sim::RobotCommand command;
  int evaluated = 0, halting = 0;
  while (!simulator.done()) {
    sim::SimFrame frame = simulator.step(command);
    for (const auto& reading : frame.joint_readings) monitor.addRobotState(reading);
    if (!frame.delivered) continue;
    const double t_frame = frame.depth.timestamp;
    const perception::FrameResult r = monitor.process(sim::takeFrames(frame), frame.robot_state);
    if (!monitor.learning() && monitor.state() == perception::SafetyState::kHalt && !evaluated) {
      monitor.command({perception::CommandKind::kResume, "test"}, t_frame);
    }
    if (!r.evaluated || monitor.learning()) continue;
    ++evaluated;
    halting += r.halt_reasons.empty() ? 0 : 1;
    for (const perception::CameraStatus& c : r.cameras) EXPECT_FALSE(c.fault) << c.name;
    command.may_move = r.robotMayMove();
  }
  EXPECT_GT(evaluated, 400);
  EXPECT_EQ(halting, 0);
  EXPECT_EQ(monitor.state(), perception::SafetyState::kRun);
}

// intrusions.yaml's scene (a 0.6 m column near the table's +x edge, seven intrusions) watched by
// the two-camera cell. The corner camera sees the floor under the table's top past that edge,
// in the cells the column hides from the ceiling camera: those views under the top must neither
// stop the monitor from learning (it learns in its first 30 frames, before the operator walks
// in) nor read as changes once it runs.
TEST(MultiCameraScenario, TheIntrusionsSceneLearnsAndHaltsEveryIntrusionWithTwoCameras) {
  const std::filesystem::path dir = test::freshDir("intrusions_2cam");
  std::ifstream in(test::sourcePath("datasets/scenarios/intrusions.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string cell = "cell: ../../config/cells/engine_assembly.yaml";
  const size_t at = yaml.find(cell);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, cell.size(),
               "cell: " + test::sourcePath("config/cells/engine_assembly_2cam.yaml").string());
  std::ofstream(dir / "intrusions_2cam.yaml") << yaml;

  ScenarioRunOptions o;
  o.runner.out = dir / "out";
  o.runner.video = false;
  o.runner.progress = false;
  const ScenarioResult result = runScenario(dir / "intrusions_2cam.yaml", o);
  const RunSummary& s = result.summary;
  EXPECT_GE(s.evaluated, s.frames - 35);  // learnt from the first frames, then every frame
  ASSERT_TRUE(s.truth.has_value());
  EXPECT_EQ(s.truth->intrusions, 7);
  EXPECT_EQ(s.truth->missed_intrusions, 0);
  EXPECT_EQ(s.truth->false_halts, 0);
  EXPECT_EQ(s.faults, 0);
}

}  // namespace
}  // namespace cellguard::run
