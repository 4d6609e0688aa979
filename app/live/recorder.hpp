#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "app/dataset/dataset_writer.hpp"
#include "app/dataset/live_inputs.hpp"
#include "config/cell_config.hpp"
#include "geometry/camera.hpp"

namespace cellguard::live {

/// `--record DIR`: everything the live monitor was given, as a dataset `cellguard process`
/// reads: depth/NNNNNN.png, frames.csv, joints.csv (the readings in the order the monitor got
/// them), live_inputs.csv (watchdog ticks and commands, with the frame they followed),
/// cell.yaml and dataset.yaml (mode `live`, or `open_loop` for a robot that obeyed no monitor).
/// The decisions go to DIR/decisions/ (the Runner's outputs). Files are flushed after every
/// frame, so a recording cut short by a crash stays readable up to its last frame. Throws
/// std::runtime_error naming the file when a write fails.
class Recorder {
 public:
  Recorder(const std::filesystem::path& dir, const config::CellConfig& cell, std::string name,
           bool robot_obeys);
  ~Recorder();

  void frame(const perception::DepthFrame& frame);
  void joint(const perception::RobotState& reading);
  void input(const dataset::LiveInput& input);
  /// Writes dataset.yaml; `duration` [s].
  void finish(double duration);

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  geometry::PinholeCamera camera_;
  dataset::DatasetWriter writer_;
  dataset::LiveInputWriter inputs_;
  std::string name_;
  bool robot_obeys_;
  bool finished_ = false;
};

}  // namespace cellguard::live
