#include "app/run/scenario_run.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/sim/simulator.hpp"
#include "config/scenario.hpp"

namespace cellguard::run {
namespace {

/// sim_truth.csv: the simulator's truth of every frame, to audit contacts and halts.
class TruthLog {
 public:
  explicit TruthLog(const std::filesystem::path& path)
      : file_(std::fopen(path.string().c_str(), "w"), &std::fclose) {
    if (!file_) throw std::runtime_error(path.string() + ": cannot write");
    std::fputs(
        "frame,timestamp,person_in_danger,danger_overlap_cells,min_distance_xy_m,"
        "min_distance_m,robot_moving,contact,may_move_commanded\n",
        file_.get());
  }
  void write(const sim::FrameTruth& t, bool may_move) {
    std::fprintf(file_.get(), "%llu,%.6f,%d,%d,%s,%s,%d,%d,%d\n",
                 static_cast<unsigned long long>(t.frame), t.timestamp, t.person_in_danger,
                 t.danger_overlap_cells, metres(t.min_distance_xy_m).c_str(),
                 metres(t.min_distance_m).c_str(), t.robot_moving, t.contact, may_move);
  }

 private:
  static std::string metres(double v) {
    if (!std::isfinite(v)) return "";
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.4f", v);
    return buf;
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
};

}  // namespace

ScenarioResult runScenario(const std::filesystem::path& file, ScenarioRunOptions o) {
  config::ScenarioConfig scenario = config::loadScenario(file);
  if (o.duration) scenario.duration = *o.duration;
  const bool closed = o.closed_loop.value_or(scenario.mode == "closed_loop");
  if (o.runner.name.empty()) o.runner.name = scenario.name;
  o.runner.source = file.string();
  o.runner.robot_obeys = closed;
  sim::Simulator simulator(scenario);
  Runner runner(scenario.cell, std::nullopt, o.runner);
  TruthLog log(o.runner.out / "sim_truth.csv");
  std::vector<TruthSample> truth;
  sim::RobotCommand command;
  ScenarioResult result;
  while (!simulator.done()) {
    sim::SimFrame frame = simulator.step(command);
    for (const auto& reading : frame.joint_readings) runner.addJoint(reading);
    const sim::FrameTruth& t = frame.truth;
    truth.push_back({t.frame, t.timestamp, t.person_in_danger, t.danger_overlap_cells > 0,
                     !t.fault.empty(), t.contact, t.min_distance_m});
    if (frame.delivered && frame.more_cameras.empty()) {
      runner.process(frame.depth, frame.robot_state);
    } else if (frame.delivered) {
      runner.process(sim::takeFrames(frame), frame.robot_state);
    } else {
      runner.tick(frame.truth.timestamp);
    }
    command.may_move = !closed || runner.robotMayMove();
    log.write(t, command.may_move);
    ++result.frames_simulated;
  }
  result.summary = runner.finish(truth);
  result.mode = closed ? "closed_loop" : "open_loop";
  return result;
}

}  // namespace cellguard::run
