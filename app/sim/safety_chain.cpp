#include "app/sim/safety_chain.hpp"

#include <algorithm>

namespace cellguard::sim {

ChainTiming chainTiming(const perception::SeparationConfig& s) {
  ChainTiming t;
  t.command_delay = s.camera_latency + s.processing + s.link_latency;
  double stop = kFallbackStopTime;
  if (s.robot_stop_time > 0.0)
    stop = s.robot_stop_time;
  else if (s.robot_stop_distance > 0.0 && s.max_tool_speed > 0.0)
    stop = 2.0 * s.robot_stop_distance / s.max_tool_speed;  // linear ramp from max_tool_speed
  const double braking = s.deceleration > 0.0 ? s.max_tool_speed / s.deceleration : 0.0;
  t.stop_time = std::max(stop, braking);
  return t;
}

void CommandPipe::push(double captured, bool may_move) {
  pending_.push_back({captured + delay_, may_move});
}

bool CommandPipe::at(double now) {
  while (!pending_.empty() && pending_.front().arrives <= now + 1e-12) {
    current_ = pending_.front().may_move;
    pending_.pop_front();
  }
  return current_;
}

}  // namespace cellguard::sim
