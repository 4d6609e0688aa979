#include "perception/joint_history.hpp"

#include <algorithm>

namespace cellguard::perception {

void JointHistory::add(const RobotState& state) {
  if (!readings_.empty() && !(state.timestamp > readings_.back().timestamp)) return;
  readings_.push_back(state);
  while (readings_.size() > 2 && readings_.front().timestamp < state.timestamp - horizon_) {
    readings_.pop_front();
  }
}

namespace {

PoseAtFrame fromReading(const RobotState& s, double skew) {
  PoseAtFrame pose;
  pose.valid = s.valid;
  pose.q = s.q;
  pose.carried_object = s.carried_object;
  pose.skew = skew;
  return pose;
}

}  // namespace

PoseAtFrame JointHistory::at(double t) const {
  if (readings_.empty()) return {};
  const RobotState& first = readings_.front();
  const RobotState& last = readings_.back();
  if (t >= last.timestamp) return fromReading(last, t - last.timestamp);
  if (t <= first.timestamp) return fromReading(first, first.timestamp - t);
  const auto after =
      std::upper_bound(readings_.begin(), readings_.end(), t,
                       [](double time, const RobotState& s) { return time < s.timestamp; });
  const RobotState& b = *after;
  const RobotState& a = *(after - 1);
  PoseAtFrame pose = fromReading(a, 0.0);
  pose.valid = a.valid && b.valid;
  pose.gap = b.timestamp - a.timestamp;
  const double u = (t - a.timestamp) / (b.timestamp - a.timestamp);
  for (size_t j = 0; j < pose.q.size(); ++j) pose.q[j] = a.q[j] + u * (b.q[j] - a.q[j]);
  return pose;
}

}  // namespace cellguard::perception
