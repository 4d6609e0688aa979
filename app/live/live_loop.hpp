#pragma once

#include <atomic>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/live/live_io.hpp"
#include "app/live/live_status.hpp"
#include "app/live/message_rate.hpp"
#include "app/live/recorder.hpp"
#include "app/run/histogram.hpp"
#include "app/run/runner.hpp"
#include "app/ui/ui_feed.hpp"
#include "config/cell_config.hpp"

namespace cellguard::live {

/// Options of one live run (`cellguard monitor`).
struct LiveOptions {
  std::filesystem::path out;       ///< decisions: events.jsonl, frames.csv, summary.json, ...
  std::filesystem::path record;    ///< empty: no recording; else a dataset folder
  std::filesystem::path status;    ///< empty: no status file
  std::optional<double> duration;  ///< [s] of monitor time; none: until stopped
  std::optional<std::filesystem::path> background;  ///< a `.bt` model instead of learning
  bool progress = true;                             ///< one line a second on stderr
  bool video = false;  ///< the overlay video of the decisions (costs loop time)
  /// The operator views (projected UI, web dashboard), fed after each decision was sent; their
  /// STOP commands are obeyed. Null: none. Not owned; outlives the loop.
  ui::UiFeed* views = nullptr;
  /// Set by a signal handler: the loop stops cleanly at its next turn (within a frame period).
  const std::atomic<bool>* stop = nullptr;
};

/// What a live run did.
struct LiveResult {
  run::RunSummary summary;
  run::Stats latency_ms;  ///< frame arrival to the permit leaving
  /// Readings dropped: they arrived after a newer frame, or not after the one before them.
  std::uint64_t late_joints = 0;
  std::string stop_reason;  ///< "source ended", "duration", "signal"
};

/// The live monitor: one thread that takes frames from a source and joint readings from the
/// source or a robot link, runs the monitor on each frame, sends every decision to every link
/// at once, and then logs and records. Between frames it runs the watchdog, so a camera that
/// stops halts the robot, and it keeps sending decisions (the heartbeat a controller's watchdog
/// watches) whatever the camera does. Everything the monitor is given is recorded in the order
/// given (frames, joints, ticks, commands), so that `cellguard process` on the recording
/// reproduces every decision.
class LiveLoop {
 public:
  /// Throws std::invalid_argument for a monitor setup the monitor refuses, std::runtime_error
  /// when an output cannot be written.
  LiveLoop(const config::CellConfig& cell, FrameSource& source,
           std::vector<std::unique_ptr<RobotLink>>& links, const MonitorClock& clock,
           LiveOptions options);
  ~LiveLoop();

  /// Runs until the source ends, the duration passes or stop is set; then stops the links
  /// (permit low), writes the summary, the report and the background, and finishes the
  /// recording.
  LiveResult run();

 private:
  void pollLinks();
  /// A watchdog tick (command null) or a command, recorded, given to the monitor, and the new
  /// state sent to the links at once.
  void applyInput(const perception::Command* command, double time);
  void fireTicksUpTo(double time);
  void onFrame(perception::DepthFrame& frame, SteadyTime arrived);
  void feedJoints(double up_to);
  double deliver(const perception::FrameResult& result, SteadyTime arrived);
  /// Sends the current state to every link (between frames: the controller's heartbeat).
  void heartbeat(double time);
  /// What the operator views show beside the monitor's state (links, latency, fps).
  ui::UiContext viewContext();
  bool mayMove() const;
  /// The monitor's state, or FAULT while the camera is disconnected.
  perception::SafetyState state() const;
  /// A disconnected camera is a fault (event, FAULT shown and sent) and a STOP, so that the
  /// robot restarts only by ENABLE+GO once it is back.
  void sourceHealth(SourceStatus status);
  Decision decision(double time, double speed_fraction);
  double now() const;
  SteadyTime arrival(const perception::DepthFrame& frame) const;
  bool finished(double now_s);
  LiveStatus status();
  void report(bool force);
  LiveResult shutdown();

  const config::CellConfig& cell_;
  FrameSource& source_;
  std::vector<std::unique_ptr<RobotLink>>& links_;
  const MonitorClock& clock_;
  LiveOptions options_;
  double period_;
  std::unique_ptr<Recorder> recorder_;
  perception::FrameSet set_;  // several cameras: this moment's frames, as the monitor got them
  std::unique_ptr<run::Runner> runner_;
  RobotLink* joint_link_ = nullptr;  // the first link that reads the robot's joints
  std::deque<perception::RobotState> pending_joints_;
  std::vector<perception::RobotState> scratch_joints_;
  perception::RobotState latest_joint_;  // invalid until the first reading: the monitor halts
  double last_joint_time_ = -1e300;      // [s] of the latest reading the monitor was given
  std::int64_t last_frame_ = -1;
  double last_frame_time_ = 0.0;
  double first_frame_time_ = 0.0;
  double next_tick_ = 0.0;
  bool have_frame_ = false;
  bool source_lost_ = false;
  std::uint64_t frames_ = 0;
  std::uint64_t seq_ = 0;
  std::uint64_t late_joints_ = 0;
  std::string hold_;  // why a link says the robot may not move; empty: none
  SteadyTime arrived_{};
  run::Histogram latency_{0.01, 1000.0};  // 10 µs bins to 1 s: 0.8 MB
  double last_latency_ms_ = -1.0;
  std::vector<perception::Reason> last_reasons_;
  double last_min_distance_ = -1.0;
  double last_speed_fraction_ = 0.0;
  MessageRate fps_;  // frames processed, on the monitor clock
  SteadyTime last_report_{};
  bool status_warned_ = false;
  std::string stop_reason_;
};

}  // namespace cellguard::live
