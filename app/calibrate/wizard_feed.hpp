#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/live/live_io.hpp"
#include "config/cell_config.hpp"
#include "perception/depth_frame.hpp"
#include "perception/robot_state.hpp"

namespace cellguard::app::calibrate {

/// The wizard's view of a live source and the robot: one camera's frames with their amplitude
/// images, and the robot's latest joint reading, from a robot link that reads joints when one is
/// given (`ur:`), else from the source itself (a recording's or the simulator's joints). A
/// simulated source draws the arm where the link's readings put it.
class WizardFeed {
 public:
  /// Opens the source and the links (live::makeSource, live::makeLinks; throws as they do).
  /// `camera` is the index into cell.cameras of the camera calibrated. A source of the cell's
  /// cameras (`sim:`, `replay:`) delivers it among its own; throws std::runtime_error when it
  /// has fewer. Any other source (a device: openni2, ros1, ros2) is that camera: it is opened
  /// with that camera's intrinsics and rate.
  WizardFeed(const std::string& source, const std::vector<std::string>& robots,
             const config::CellConfig& cell, int camera = 0);
  ~WizardFeed();

  /// The calibrated camera's next frame, waiting up to 1 s: kFrame with `frame` and amplitude()
  /// set, kEnd when the source is done, anything else when nothing came (call again; also when
  /// the source's frame set lacked this camera's frame).
  live::SourceStatus next(perception::DepthFrame& frame);
  /// The amplitude image of the frame next() returned last; empty when the source delivers none
  /// for this camera (amplitudeProblem() says why).
  const std::vector<std::uint16_t>& amplitude() const;
  /// Why amplitude() is empty, for the error message.
  std::string amplitudeProblem() const;
  /// The latest joint reading (invalid before the first).
  const perception::RobotState& joints() const { return latest_; }
  live::FrameSource& source() { return *source_; }
  /// Closes the robot links (the source closes when the feed is destroyed).
  void close();

 private:
  live::MonitorClock clock_;
  std::unique_ptr<live::FrameSource> source_;
  int slot_ = 0;  // the calibrated camera among the source's cameras
  std::vector<std::unique_ptr<live::RobotLink>> links_;
  live::RobotLink* reader_ = nullptr;
  perception::RobotState latest_;
  std::vector<perception::RobotState> readings_;
};

}  // namespace cellguard::app::calibrate
