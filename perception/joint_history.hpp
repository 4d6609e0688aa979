#pragma once

#include <deque>
#include <string>

#include "perception/robot_state.hpp"

namespace cellguard::perception {

/// The robot's pose at a frame's timestamp, and how far it can be trusted.
struct PoseAtFrame {
  bool valid = false;          ///< false: no reading, or the newest reading says "unknown"
  geometry::JointVector q{};   ///< joint angles [rad], interpolated to the frame time
  std::string carried_object;  ///< from the reading at or just before the frame time
  double skew = 0.0;  ///< time from the frame to the nearest reading used when it could not be
                      ///< bracketed (0 when interpolated between two readings) [s]
  double gap = 0.0;   ///< time between the two readings interpolated between (0 when it could
                      ///< not be bracketed) [s]
};

/// A short history of joint readings, so that the pose can be interpolated to each depth frame's
/// timestamp (joints and frames come on different clocks). Readings older than `horizon` before the
/// newest are dropped; readings that do not advance in time replace nothing and are ignored.
class JointHistory {
 public:
  explicit JointHistory(double horizon = 1.0) : horizon_(horizon) {}

  void add(const RobotState& state);
  /// The pose at time t [s]. Between two valid readings: linear interpolation of each joint.
  /// Before the first or after the last: that reading, with skew = the time gap. An invalid
  /// reading at or before t (the newest one for t after it) makes the pose invalid. `gap` says
  /// how far apart the interpolated readings were; the caller halts beyond its limit.
  PoseAtFrame at(double t) const;
  bool empty() const { return readings_.empty(); }

 private:
  double horizon_;
  std::deque<RobotState> readings_;
};

}  // namespace cellguard::perception
