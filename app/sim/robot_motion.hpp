#pragma once

#include <string>
#include <vector>

#include "app/sim/signals.hpp"
#include "geometry/kinematics.hpp"

namespace cellguard::sim {

/// One waypoint of a joint trajectory.
struct Waypoint {
  geometry::JointVector q{};  ///< joint target [rad]
  double duration = 1.0;      ///< time of the segment from the previous waypoint [s], > 0
  double dwell = 0.0;         ///< time to stay at the waypoint after arriving [s]
  std::string attach;         ///< object grasped on arrival (a cell object name), or empty
  bool release = false;       ///< let go of the carried object on arrival
  std::string signal;         ///< raised on arrival, after attach or release; empty: none
  std::string wait;           ///< after arrival and dwell, stay until this signal is raised
};

/// A joint trajectory and how the arm stops and resumes.
struct RobotMotionConfig {
  geometry::JointVector start{};    ///< joint state at t = 0 [rad]
  std::vector<Waypoint> waypoints;  ///< played in order; empty = the arm stands still
  bool repeat = false;              ///< after the last waypoint, continue with the first
  /// Share of a segment spent accelerating, and again decelerating (trapezoidal timing), (0, 0.5].
  double accel_fraction = 0.25;
  double stop_time = 0.3;    ///< from full speed to standstill after a stop command [s], > 0
  double resume_time = 0.5;  ///< from standstill back to full speed [s], > 0
};

/// Peak joint speed [rad/s] of a segment from `from` to `to` lasting `duration` [s] with the
/// trapezoidal profile of `accel_fraction`.
double peakJointSpeed(const geometry::JointVector& from, const geometry::JointVector& to,
                      double duration, double accel_fraction);

/// Something that happened at a waypoint: the gripper closed on, or let go of, an object.
struct GripperEvent {
  bool attach = false;        ///< true: grasped; false: released
  std::string object;         ///< the object's name
  geometry::JointVector q{};  ///< joint state at the event [rad]
};

/// Plays a joint trajectory, linear in joint space with trapezoidal timing, under a
/// "may move / must stop" command. The arm moves along the path at a rate r ∈ [0, 1] of its
/// nominal timing: a stop ramps r down to 0 within stop_time (joint velocities fall linearly,
/// so the arm covers at most half its current speed times stop_time), and a resume ramps it back
/// up within resume_time. The remaining path is re-timed from where the arm is: positions and
/// velocities stay continuous, the arm never jumps.
class RobotMotion {
 public:
  /// `signals`: where waypoints raise their `signal` and look up their `wait` (not owned; it
  /// must outlive this object); null: no waypoint may use either.
  explicit RobotMotion(const RobotMotionConfig& config, SignalBoard* signals = nullptr);

  /// Advances time by dt [s] (small steps, e.g. 2 ms) under the command.
  void advance(double dt, bool may_move);
  /// Advances time by dt [s] with the arm at `q` [rad], as a real controller reports it (the
  /// live app's simulator drawing the robot a controller moves): the script and its gripper
  /// events pause; the velocity is the change over dt.
  void follow(double dt, const geometry::JointVector& q);

  const geometry::JointVector& q() const { return q_; }
  /// Joint velocities [rad/s] at the current instant.
  const geometry::JointVector& velocity() const { return qd_; }
  bool moving() const;
  /// Name of the carried object, empty when the gripper is empty.
  const std::string& carried() const { return carried_; }
  /// Path rate r ∈ [0, 1]: 1 = nominal timing, 0 = stopped.
  double rate() const { return rate_; }
  /// True when a non-repeating trajectory has played to its end.
  bool finished() const { return finished_; }
  /// True while the arm stands at a waypoint waiting for its `wait` signal.
  bool waiting() const { return waiting_; }
  /// The signal the arm waits for while waiting(); empty otherwise.
  const std::string& waitingFor() const {
    static const std::string kNone;
    return waiting_ ? config_.waypoints[index_].wait : kNone;
  }
  /// Gripper events since the last call, in order.
  std::vector<GripperEvent> takeEvents();

 private:
  void advanceNominal(double dtau);
  void arrive();
  void updatePose();

  RobotMotionConfig config_;
  SignalBoard* signals_ = nullptr;
  double time_ = 0.0;  // since construction [s]
  bool waiting_ = false;
  geometry::JointVector q_{};
  geometry::JointVector qd_{};
  geometry::JointVector from_{};
  size_t index_ = 0;  // waypoint the arm moves to (or dwells at)
  bool dwelling_ = false;
  double phase_time_ = 0.0;  // nominal time spent in the current segment or dwell [s]
  double rate_ = 1.0;
  bool finished_ = false;
  std::string carried_;
  std::vector<GripperEvent> events_;
};

}  // namespace cellguard::sim
