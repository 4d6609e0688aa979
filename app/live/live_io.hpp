#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "perception/depth_frame.hpp"
#include "perception/robot_state.hpp"
#include "perception/safety_state.hpp"

namespace cellguard::perception {
class Monitor;
}

namespace cellguard::live {

/// The steady clock cellguard measures latency with.
using SteadyTime = std::chrono::steady_clock::time_point;

/// The monitor clock of a live run: seconds since the run started, on the steady clock. Every
/// timestamp a live source or link hands to the loop (frames, joint readings) is on this clock,
/// taken when the data arrived at cellguard unless the source maps its own capture time onto it.
class MonitorClock {
 public:
  MonitorClock() : start_(std::chrono::steady_clock::now()) {}
  double now() const { return toMonitor(std::chrono::steady_clock::now()); }
  double toMonitor(SteadyTime t) const { return std::chrono::duration<double>(t - start_).count(); }
  SteadyTime start() const { return start_; }

 private:
  SteadyTime start_;
};

/// How one source or robot link is doing, for the progress line and `--status`.
struct LinkHealth {
  std::string name;            ///< as given on the command line, e.g. "ur:127.0.0.1:30004"
  bool connected = false;      ///< delivering (source) or able to send (link)
  std::string detail;          ///< the latest problem or state, e.g. "safety_mode PROTECTIVE_STOP"
  double rate_hz = 0.0;        ///< messages received per second, over about the last second
  double last_message = -1.0;  ///< monitor time of the latest message [s]; -1: none yet
  std::uint64_t reconnects = 0;
};

/// What a source's next() found.
enum class SourceStatus {
  kFrame,         ///< `frame` holds a new frame
  kTimeout,       ///< nothing arrived before the deadline (the loop runs the watchdog)
  kEnd,           ///< a finite source (replay, sim) is done: the run stops cleanly
  kDisconnected,  ///< the device is gone; the source reconnects by itself with back-off
};

/// A depth camera or a stand-in for one. Owned and called by the monitor loop's thread only.
class FrameSource {
 public:
  virtual ~FrameSource() = default;

  /// Waits for the next frame until `deadline` [s, monitor clock] at most. On kFrame, `frame`
  /// has a timestamp on the monitor clock and `frame.camera` = 0. Joint readings the source
  /// carries itself (a recording's joints.csv, the simulator's robot, a ROS /joint_states)
  /// are appended to `joints`, monitor clock, in time order; any may be newer than the frame.
  /// Sources that run on recorded or simulated time (replay, sim) also return kFrame at once
  /// when not paced (`@max`). Must not throw for device trouble: kDisconnected, and health().
  virtual SourceStatus next(double deadline, perception::DepthFrame& frame,
                            std::vector<perception::RobotState>& joints) = 0;

  /// How many of the cell's cameras the source delivers: camera 0 in next()'s frame, cameras 1..
  /// in moreFrames(). A live device is one camera.
  virtual int cameraCount() const { return 1; }
  /// The other cameras' frames of the moment next() returned last: cameras 1 .. cameraCount()-1
  /// in order, with DepthFrame::camera set (an empty depth_mm: that camera delivered nothing).
  /// Empty for a source of one camera. Valid until the next call of next().
  virtual const perception::FrameSet& moreFrames() const {
    static const perception::FrameSet none;
    return none;
  }

  /// A closed-loop source (sim) learns the decision made on the frame it returned last.
  virtual void decided(bool robot_may_move) { (void)robot_may_move; }

  /// The joint readings a robot link reported (the real controller's). The simulator draws the
  /// arm at these instead of following its own script; other sources ignore them.
  virtual void followRobot(const std::vector<perception::RobotState>& readings) { (void)readings; }

  /// False when the data was recorded with a robot that ignored every monitor (an open-loop
  /// recording or scenario): MonitorSetup::robot_obeys.
  virtual bool robotObeys() const { return true; }

  /// True when next() runs on recorded or simulated time as fast as it can (`@max`): the loop
  /// then never waits for the wall clock.
  virtual bool unpaced() const { return false; }

  /// True when a frame's timestamp is the moment it arrived at cellguard (live devices), which
  /// the decision latency is measured from; false for stand-ins whose timestamps are recorded
  /// or simulated capture times (replay, sim): latency then counts from the moment next()
  /// returned the frame.
  virtual bool timestampIsArrival() const { return true; }

  /// `--record DIR`: a source with more to record than the frames and joints the loop writes
  /// (the simulator's truth.csv) writes it into the existing folder `dir` from now on. Called
  /// once, before the first next(); throws std::runtime_error naming the file it cannot create.
  /// A later write failure never throws: that file just ends there.
  virtual void record(const std::filesystem::path& dir) { (void)dir; }

  /// The amplitude (IR) image of the frame next() returned last, the same pixels as its depth
  /// (row-major, 16-bit), for calibrating the camera; empty when the source delivers none.
  virtual const std::vector<std::uint16_t>& amplitude() const {
    static const std::vector<std::uint16_t> none;
    return none;
  }
  /// Whose frame amplitude() belongs to: an index into the cell's cameras as cameraCount()
  /// counts them (0: next()'s frame; k: moreFrames()[k - 1]).
  virtual int amplitudeCamera() const { return 0; }

  virtual LinkHealth health() const = 0;
};

/// The decision the loop hands every robot link after each frame and each watchdog tick.
struct Decision {
  std::uint64_t seq = 0;    ///< +1 per decision: the heartbeat a controller watches
  std::uint64_t frame = 0;  ///< the latest frame seen (0 before the first)
  double time = 0.0;        ///< [s, monitor clock] of the frame or tick
  /// [s, monitor clock] the timestamp of frame `frame`, the latest frame seen; negative before
  /// the first frame (a watchdog tick at start-up): its age is then unknown.
  double frame_time = -1.0;
  perception::SafetyState state = perception::SafetyState::kHalt;
  bool may_move = false;        ///< the run permit: true only in RUN
  double speed_fraction = 0.0;  ///< [0, 1] allowed share of programmed speed (0 unless RUN)
  double min_distance = -1.0;   ///< nearest change to the robot [m]; -1: none or unknown
  std::uint32_t reasons = 0;    ///< bit i set: perception::Reason with value i was found
  std::vector<perception::Reason> reason_list;  ///< the same, in order found
  /// The monitor, valid only during send(): a link that publishes zones reads them here.
  const perception::Monitor* monitor = nullptr;
};

/// What a link received since the previous poll().
struct LinkInput {
  std::vector<perception::RobotState> joints;  ///< monitor clock, in time order
  std::vector<perception::Command> commands;   ///< e.g. a PLC's external STOP request
  /// Not empty while the robot must not move whatever the monitor says (link lost, a
  /// controller safety_mode other than NORMAL): the reason. The loop turns it into a STOP, so
  /// that the monitor needs ENABLE+GO after it clears.
  std::string hold;
};

/// A robot controller or a PLC the decisions go to. None of these is a safety-rated output.
/// Owned and called by the monitor loop's thread only; a link may run its own I/O thread.
class RobotLink {
 public:
  virtual ~RobotLink() = default;

  /// Sends one decision. Must return quickly (well under 1 ms): write a small message to a
  /// socket, or hand it to the link's thread. Returns the steady time when the permit left
  /// cellguard (written to the socket or the register table), or SteadyTime{} when it could
  /// not be sent (not connected). Never throws.
  virtual SteadyTime send(const Decision& decision) = 0;

  /// Joint readings, commands and a hold since the previous poll(). Never throws.
  virtual LinkInput poll() = 0;

  /// True when this link reads the robot's joints (its readings replace the source's).
  virtual bool providesJoints() const { return false; }

  /// Clean stop: the robot is told to stop (permit low), then the link closes. Idempotent.
  virtual void close() = 0;

  virtual LinkHealth health() const = 0;
};

/// The bit of `reason` in Decision::reasons and in the Modbus reasons registers.
inline std::uint32_t reasonBit(perception::Reason reason) {
  return 1u << static_cast<unsigned>(reason);
}

}  // namespace cellguard::live
