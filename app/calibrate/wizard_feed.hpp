#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/live/live_io.hpp"
#include "config/cell_config.hpp"
#include "perception/depth_frame.hpp"
#include "perception/robot_state.hpp"

namespace cellguard::app::calibrate {

/// The wizard's view of a live source and the robot: frames with their amplitude images, and the
/// robot's latest joint reading, from a robot link that reads joints when one is given (`ur:`),
/// else from the source itself (a recording's or the simulator's joints). A simulated source
/// draws the arm where the link's readings put it.
class WizardFeed {
 public:
  /// Opens the source and the links (live::makeSource, live::makeLinks; throws as they do).
  WizardFeed(const std::string& source, const std::vector<std::string>& robots,
             const config::CellConfig& cell);
  ~WizardFeed();

  /// The next frame, waiting up to 1 s: kFrame with `frame` and amplitude() set, kEnd when the
  /// source is done, anything else when nothing came (call again).
  live::SourceStatus next(perception::DepthFrame& frame);
  /// The amplitude image of the frame next() returned last (may be empty: no IR from this source).
  const std::vector<std::uint16_t>& amplitude() const { return source_->amplitude(); }
  /// The latest joint reading (invalid before the first).
  const perception::RobotState& joints() const { return latest_; }
  live::FrameSource& source() { return *source_; }
  /// Closes the robot links (the source closes when the feed is destroyed).
  void close();

 private:
  live::MonitorClock clock_;
  std::unique_ptr<live::FrameSource> source_;
  std::vector<std::unique_ptr<live::RobotLink>> links_;
  live::RobotLink* reader_ = nullptr;
  perception::RobotState latest_;
  std::vector<perception::RobotState> readings_;
};

}  // namespace cellguard::app::calibrate
