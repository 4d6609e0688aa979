#pragma once

#include <filesystem>

#include "app/dataset/dataset_reader.hpp"
#include "app/live/live_io.hpp"
#include "app/live/message_rate.hpp"
#include "config/cell_config.hpp"

namespace cellguard::live {

/// `replay:DATASET[@max]`: a recorded dataset played as if it were live. Paced (the default),
/// frame k is delivered when the monitor clock reaches its recorded time, shifted so that the
/// first frame comes at once; its timestamp and its joint readings' are shifted the same way.
/// `@max` delivers every frame as soon as asked, with the recorded timestamps. Joint readings
/// come from joints.csv (each with the first frame not older than it); without joints.csv the
/// robot stands upright (as `cellguard process` assumes). A frame that cannot be read is
/// skipped with a message in health().detail; the monitor's watchdog sees the gap.
class ReplaySource : public FrameSource {
 public:
  /// Throws dataset::InputError for a dataset that cannot be listed or whose cameras' sizes are
  /// not the cell's, config::ConfigError for a bad dataset.yaml. Replays as many of the
  /// recorded cameras as the cell has (cameraCount()).
  ReplaySource(const std::filesystem::path& dataset, const config::CellConfig& cell, bool paced,
               const MonitorClock& clock);

  SourceStatus next(double deadline, perception::DepthFrame& frame,
                    std::vector<perception::RobotState>& joints) override;
  bool robotObeys() const override;
  bool unpaced() const override { return !paced_; }
  bool timestampIsArrival() const override { return false; }
  int cameraCount() const override { return static_cast<int>(cameras_.size()); }
  const perception::FrameSet& moreFrames() const override { return more_; }
  LinkHealth health() const override;

 private:
  dataset::DatasetListing listing_;
  /// The recorded cameras the cell has (its first ones; a plain folder: the cell's first).
  std::vector<config::DatasetCamera> cameras_;
  perception::FrameSet more_;
  bool paced_;
  const MonitorClock& clock_;
  double offset_ = 0.0;  // monitor time - recorded time [s]
  bool started_ = false;
  size_t next_frame_ = 0;
  size_t next_joint_ = 0;
  std::string name_;
  std::string detail_;
  double last_message_ = -1.0;
  mutable MessageRate rate_;
};

}  // namespace cellguard::live
