#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/live/live_io.hpp"
#include "app/live/message_rate.hpp"
#include "app/sim/simulator.hpp"
#include "config/cell_config.hpp"
#include "config/scenario.hpp"

namespace cellguard::live {

/// `sim:SCENARIO[@max]`: the workcell simulator as a live camera and robot. Paced (the
/// default), frame k is rendered and delivered when the monitor clock reaches k / rate; `@max`
/// as fast as it renders, on simulated time. In a closed-loop scenario the monitor's decisions
/// stop and resume the simulated robot through the simulated safety chain; with a robot link
/// that reads joints (`--robot ur:...`), the arm is drawn at the joints the controller reports
/// instead, so that the whole loop runs through the controller, and each frame is stamped with
/// the time of the reading it was drawn at. Frames the scenario's faults
/// drop are not delivered (the monitor's watchdog sees the gap). Given a run longer than the
/// scenario, the scenario plays again from its start (its initial scene, person and robot
/// script) until the run ends: long-run tests of the live app. Recording, it also writes the
/// simulator's truth.csv (docs/simulator.md) with the frames numbered and timed as the
/// recording's frames.csv (monitor clock), one row per simulated frame.
class SimSource : public FrameSource {
 public:
  /// Throws config::ConfigError for a bad scenario, std::runtime_error when its camera is not
  /// the cell's size.
  /// `run_duration` [s]: repeat the scenario to fill this much simulated time; 0: play it once.
  SimSource(const std::filesystem::path& scenario, const config::CellConfig& cell, bool paced,
            const MonitorClock& clock, double run_duration = 0.0);
  ~SimSource() override;

  SourceStatus next(double deadline, perception::DepthFrame& frame,
                    std::vector<perception::RobotState>& joints) override;
  void decided(bool robot_may_move) override;
  void followRobot(const std::vector<perception::RobotState>& readings) override;
  bool robotObeys() const override { return closed_; }
  bool unpaced() const override { return !paced_; }
  bool timestampIsArrival() const override { return false; }
  LinkHealth health() const override;
  void record(const std::filesystem::path& dir) override;
  /// A calibration scenario's IR image (sim::SimFrame::ir) of its calibrated camera
  /// (amplitudeCamera()); empty otherwise.
  const std::vector<std::uint16_t>& amplitude() const override { return ir_; }
  int amplitudeCamera() const override { return sim_->irCamera(); }
  int cameraCount() const override { return static_cast<int>(scenario_.cell.cameras.size()); }
  const perception::FrameSet& moreFrames() const override { return more_; }

  const sim::Simulator& simulator() const { return *sim_; }
  /// The calibration scenario's projector (what it shows lights the next frames); null without.
  sim::ProjectorLight* projector() { return sim_->projector(); }

 private:
  bool nextCycle();
  void writeTruth(const sim::SimFrame& f, double timestamp);

  config::ScenarioConfig scenario_;
  double run_duration_;
  std::uint64_t cycle_ = 0;
  std::uint64_t frame_base_ = 0;  // frames of the earlier cycles
  std::unique_ptr<sim::Simulator> sim_;
  bool paced_;
  bool closed_;
  const MonitorClock& clock_;
  double offset_ = 0.0;  // monitor time - simulated time [s]
  bool started_ = false;
  std::uint64_t step_ = 0;
  sim::RobotCommand command_;
  std::optional<double> follow_time_;  // monitor time of the followed reading
  std::string name_;
  double last_message_ = -1.0;
  mutable MessageRate rate_;
  std::FILE* truth_ = nullptr;  // truth.csv while recording
  std::vector<std::uint16_t> ir_;
  perception::FrameSet more_;  // cameras 1.. of the frame next() returned last
};

}  // namespace cellguard::live
