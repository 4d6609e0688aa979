#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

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
/// frame, so a recording cut short by a crash stays readable up to its last frame.
///
/// The depth PNGs, frames.csv and joints.csv are written by the recorder's own thread, in the
/// order given, so that encoding a PNG (a few milliseconds) never delays a decision: frame()
/// and joint() only queue a copy. The queue holds at most kMaxQueuedFrames frames; when the disk
/// is slower than the camera for that long, frame() waits for room (the recording never loses a
/// frame; the controller's watchdog stops the robot if the loop stalls). A write failure is
/// thrown (std::runtime_error naming the file) by the next frame(), joint() or finish() on the
/// caller's thread. Called from one thread.
class Recorder {
 public:
  /// About three seconds at 30 Hz (26 MB of 512 x 424 depth).
  static constexpr std::size_t kMaxQueuedFrames = 90;

  Recorder(const std::filesystem::path& dir, const config::CellConfig& cell, std::string name,
           bool robot_obeys);
  /// Writes what is queued; never throws.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  void frame(const perception::DepthFrame& frame);
  /// The frames of one moment of a cell with several cameras (one frames.csv row, one depth
  /// folder per camera).
  void frames(const perception::FrameSet& frames);
  void joint(const perception::RobotState& reading);
  void input(const dataset::LiveInput& input);
  /// Writes what is queued, then dataset.yaml; `duration` [s].
  void finish(double duration);

  const std::filesystem::path& dir() const { return dir_; }

 private:
  struct Item {
    bool is_frame = false;
    perception::DepthFrame frame;
    perception::FrameSet more;  // cameras 1.. of a cell with several
    perception::RobotState joint;
  };
  /// An item with a copy of `frame` (in a spare buffer when there is one).
  Item frameItem(const perception::DepthFrame& frame);
  void push(Item item);
  void work();
  /// Waits until the thread has written everything queued and stops it; idempotent.
  void drain();
  void rethrow();

  std::filesystem::path dir_;
  dataset::DatasetWriter writer_;
  dataset::LiveInputWriter inputs_;
  std::string name_;
  bool robot_obeys_;
  bool finished_ = false;

  std::mutex mutex_;
  std::condition_variable work_ready_, room_;
  std::deque<Item> queue_;
  std::size_t queued_frames_ = 0;
  std::vector<perception::DepthFrame> spare_;  // written frames' buffers, reused (no page faults)
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: started once everything above exists
};

}  // namespace cellguard::live
