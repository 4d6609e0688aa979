#pragma once

#include <deque>

#include "perception/separation.hpp"

namespace cellguard::sim {

/// The robot's stopping time [s] assumed when the cell's separation config gives none
/// (robot_stop_time = 0, "from the robot's stopping table"): a UR CB3 safeguard stop is
/// monitored against a ramp from full speed to standstill over 500 ms. The one place to replace
/// when a stopping table is available.
inline constexpr double kFallbackStopTime = 0.5;

/// How long the safety chain takes, from the cell's perception::SeparationConfig.
struct ChainTiming {
  /// From a frame's capture to the controller acting on the decision made from it [s]:
  /// camera_latency + processing + link_latency.
  double command_delay = 0.0;
  /// From the stop command reaching the controller to standstill [s]: robot_stop_time; when it
  /// is 0, 2 · robot_stop_distance / max_tool_speed (a linear ramp from max_tool_speed covering
  /// that distance) when a distance is given, else kFallbackStopTime; never shorter than
  /// max_tool_speed / deceleration (the robot brakes no harder than its deceleration).
  double stop_time = kFallbackStopTime;
};

/// The chain's timing for a cell (docs/simulator.md, "The safety chain").
ChainTiming chainTiming(const perception::SeparationConfig& separation);

/// The commands in flight between the monitor and the robot: a command decided on the frame
/// captured at time t reaches the robot at t + delay. Until the first command arrives the robot
/// follows `initial`.
class CommandPipe {
 public:
  CommandPipe(double delay, bool initial) : delay_(delay), current_(initial) {}

  /// A decision made on the frame captured at `captured` [s]; captures must not go backwards.
  void push(double captured, bool may_move);
  /// The command in force at the robot at time `now` [s]; `now` must not go backwards.
  bool at(double now);
  double delay() const { return delay_; }

 private:
  struct Pending {
    double arrives;
    bool may_move;
  };
  double delay_;
  bool current_;
  std::deque<Pending> pending_;
};

}  // namespace cellguard::sim
