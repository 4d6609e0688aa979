#include "app/live/sim_source.hpp"

#include <stdexcept>

#include "app/dataset/dataset_writer.hpp"
#include "app/live/paced_wait.hpp"
#include "app/sim/truth_csv.hpp"
#include "config/scenario.hpp"

namespace cellguard::live {

SimSource::SimSource(const std::filesystem::path& scenario, const config::CellConfig& cell,
                     bool paced, const MonitorClock& clock, double run_duration)
    : scenario_(config::loadScenario(scenario)),
      run_duration_(run_duration),
      paced_(paced),
      clock_(clock),
      name_("sim:" + scenario.string() + (paced ? "" : "@max")) {
  const config::ScenarioConfig& s = scenario_;
  const auto& mine = s.cell.cameras.at(0).intrinsics;
  const auto& theirs = cell.cameras.at(0).intrinsics;
  if (mine.width != theirs.width || mine.height != theirs.height) {
    throw std::runtime_error(scenario.string() + ": its cell's camera is " +
                             std::to_string(mine.width) + "x" + std::to_string(mine.height) +
                             ", the monitored cell's " + std::to_string(theirs.width) + "x" +
                             std::to_string(theirs.height));
  }
  closed_ = s.mode == "closed_loop";
  sim_ = std::make_unique<sim::Simulator>(s);
}

SimSource::~SimSource() {
  if (truth_) std::fclose(truth_);
}

void SimSource::record(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "truth.csv";
  truth_ = std::fopen(file.c_str(), "w");
  dataset::checkWritten(truth_ && std::fputs(sim::truthCsvHeader(), truth_) >= 0, file);
}

void SimSource::writeTruth(const sim::SimFrame& f, double timestamp) {
  if (!truth_) return;
  // Flushed per frame as the recording is; a failed write ends the file rather than the run.
  if (!sim::writeTruthRow(truth_, f.truth, f.truth.frame + frame_base_, timestamp) ||
      std::fflush(truth_) != 0) {
    std::fclose(truth_);
    truth_ = nullptr;
  }
}

bool SimSource::nextCycle() {
  const double played = static_cast<double>(cycle_ + 1) * scenario_.duration;
  if (played + 1e-9 >= run_duration_) return false;
  ++cycle_;
  frame_base_ = step_;
  sim_ = std::make_unique<sim::Simulator>(scenario_);
  return true;
}

SourceStatus SimSource::next(double deadline, perception::DepthFrame& frame,
                             std::vector<perception::RobotState>& joints) {
  while (!sim_->done() || nextCycle()) {
    if (!started_) {
      started_ = true;
      offset_ = paced_ ? clock_.now() : 0.0;
    }
    const double due = static_cast<double>(step_) * sim_->framePeriod() + offset_;
    if (paced_ && due > deadline) {
      sleepUntil(clock_, deadline);
      return SourceStatus::kTimeout;
    }
    if (paced_) sleepUntil(clock_, due);
    sim::SimFrame f = sim_->step(command_);
    ++step_;
    const double cycle_start = static_cast<double>(frame_base_) * sim_->framePeriod();
    for (perception::RobotState r : f.joint_readings) {
      r.timestamp += offset_ + cycle_start;
      joints.push_back(std::move(r));
    }
    if (!f.delivered) {
      writeTruth(f, f.truth.timestamp + offset_ + cycle_start);
      if (paced_) return SourceStatus::kTimeout;
      continue;
    }
    frame = std::move(f.depth);
    ir_ = std::move(f.ir);
    // Following a controller, the arm is drawn at its latest reading: the frame shows the cell
    // at that reading's time, so that the monitor places the robot exactly where it is drawn.
    frame.timestamp = follow_time_ ? *follow_time_ : frame.timestamp + offset_ + cycle_start;
    writeTruth(f, frame.timestamp);
    frame.index += frame_base_;
    more_ = std::move(f.more_cameras);
    for (perception::DepthFrame& m : more_) {  // rendered at the same moment
      m.timestamp = frame.timestamp;
      m.index = frame.index;
    }
    last_message_ = frame.timestamp;
    rate_.add(clock_.now());
    return SourceStatus::kFrame;
  }
  return SourceStatus::kEnd;
}

void SimSource::decided(bool robot_may_move) { command_.may_move = !closed_ || robot_may_move; }

void SimSource::followRobot(const std::vector<perception::RobotState>& readings) {
  for (auto it = readings.rbegin(); it != readings.rend(); ++it) {
    if (it->valid) {
      sim_->followRobot(it->q);
      follow_time_ = it->timestamp;
      return;
    }
  }
}

LinkHealth SimSource::health() const {
  LinkHealth h;
  h.name = name_;
  h.connected = !sim_->done();
  h.rate_hz = rate_.rate(clock_.now());
  h.last_message = last_message_;
  return h;
}

}  // namespace cellguard::live
