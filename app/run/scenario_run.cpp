#include "app/run/scenario_run.hpp"

#include "app/sim/simulator.hpp"
#include "config/scenario.hpp"

namespace cellguard::run {

ScenarioResult runScenario(const std::filesystem::path& file, ScenarioRunOptions o) {
  config::ScenarioConfig scenario = config::loadScenario(file);
  if (o.duration) scenario.duration = *o.duration;
  const bool closed = o.closed_loop.value_or(scenario.mode == "closed_loop");
  if (o.runner.name.empty()) o.runner.name = scenario.name;
  o.runner.source = file.string();
  o.runner.robot_obeys = closed;
  sim::Simulator simulator(scenario);
  Runner runner(scenario.cell, std::nullopt, o.runner);
  std::vector<TruthSample> truth;
  sim::RobotCommand command;
  ScenarioResult result;
  while (!simulator.done()) {
    const sim::SimFrame frame = simulator.step(command);
    for (const auto& reading : frame.joint_readings) runner.addJoint(reading);
    truth.push_back({frame.truth.frame, frame.truth.timestamp, frame.truth.person_in_danger,
                     frame.truth.danger_overlap_cells > 0, !frame.truth.fault.empty()});
    if (frame.delivered) {
      runner.process(frame.depth, frame.robot_state);
    } else {
      runner.tick(frame.truth.timestamp);
    }
    command.may_move = !closed || runner.robotMayMove();
    ++result.frames_simulated;
  }
  result.summary = runner.finish(truth);
  result.mode = closed ? "closed_loop" : "open_loop";
  return result;
}

}  // namespace cellguard::run
