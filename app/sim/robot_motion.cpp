#include "app/sim/robot_motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cellguard::sim {
namespace {

// Trapezoidal timing on x ∈ [0, 1]: position s(x) and its derivative, with acceleration over
// the first and last share f of the segment.
void trapezoid(double x, double f, double& s, double& ds) {
  const double v = 1.0 / (1.0 - f);
  x = std::clamp(x, 0.0, 1.0);
  if (x < f) {
    s = v * x * x / (2 * f);
    ds = v * x / f;
  } else if (x <= 1.0 - f) {
    s = v * (x - f / 2);
    ds = v;
  } else {
    s = 1.0 - v * (1.0 - x) * (1.0 - x) / (2 * f);
    ds = v * (1.0 - x) / f;
  }
}

}  // namespace

double peakJointSpeed(const geometry::JointVector& from, const geometry::JointVector& to,
                      double duration, double accel_fraction) {
  double largest = 0.0;
  for (size_t j = 0; j < 6; ++j) largest = std::max(largest, std::abs(to[j] - from[j]));
  return largest / (duration * (1.0 - accel_fraction));
}

RobotMotion::RobotMotion(const RobotMotionConfig& config, SignalBoard* signals)
    : config_(config), signals_(signals), q_(config.start), from_(config.start) {
  finished_ = config_.waypoints.empty();
  for (const Waypoint& w : config_.waypoints)
    if (!signals_ && (!w.signal.empty() || !w.wait.empty()))
      throw std::invalid_argument("RobotMotion: a waypoint signals or waits without a board");
}

bool RobotMotion::moving() const {
  for (double v : qd_)
    if (std::abs(v) > 1e-4) return true;
  return false;
}

std::vector<GripperEvent> RobotMotion::takeEvents() {
  std::vector<GripperEvent> out;
  out.swap(events_);
  return out;
}

void RobotMotion::advance(double dt, bool may_move) {
  time_ += dt;
  if (may_move)
    rate_ = std::min(1.0, rate_ + dt / config_.resume_time);
  else
    rate_ = std::max(0.0, rate_ - dt / config_.stop_time);
  if (!finished_) advanceNominal(rate_ * dt);
  updatePose();
}

void RobotMotion::follow(double dt, const geometry::JointVector& q) {
  for (size_t j = 0; j < q.size(); ++j) qd_[j] = dt > 0 ? (q[j] - q_[j]) / dt : 0.0;
  q_ = q;
}

void RobotMotion::advanceNominal(double dtau) {
  while (dtau > 0.0 && !finished_) {
    const Waypoint& wp = config_.waypoints[index_];
    const double length = dwelling_ ? wp.dwell : wp.duration;
    const double left = length - phase_time_;
    if (dtau < left) {
      phase_time_ += dtau;
      return;
    }
    // The dwell is over: a waypoint with `wait` holds the arm here until its signal.
    waiting_ = dwelling_ && !wp.wait.empty() && !signals_->raised(wp.wait);
    if (waiting_) {
      phase_time_ = length;
      return;
    }
    dtau -= std::max(left, 0.0);
    phase_time_ = 0.0;
    if (!dwelling_) {
      arrive();
      dwelling_ = true;
      continue;
    }
    dwelling_ = false;
    from_ = wp.q;
    if (index_ + 1 < config_.waypoints.size()) {
      ++index_;
    } else if (config_.repeat) {
      index_ = 0;
    } else {
      finished_ = true;
    }
  }
}

void RobotMotion::arrive() {
  const Waypoint& wp = config_.waypoints[index_];
  if (wp.release && !carried_.empty()) {
    events_.push_back({false, carried_, wp.q});
    carried_.clear();
  }
  if (!wp.attach.empty()) {
    carried_ = wp.attach;
    events_.push_back({true, carried_, wp.q});
  }
  if (!wp.signal.empty()) signals_->raise(wp.signal, time_);
}

void RobotMotion::updatePose() {
  qd_.fill(0.0);
  if (config_.waypoints.empty()) return;
  const Waypoint& wp = config_.waypoints[index_];
  if (finished_ || dwelling_) {
    q_ = finished_ ? config_.waypoints.back().q : wp.q;
    return;
  }
  double s = 0.0, ds = 0.0;
  trapezoid(phase_time_ / wp.duration, config_.accel_fraction, s, ds);
  for (size_t j = 0; j < 6; ++j) {
    const double delta = wp.q[j] - from_[j];
    q_[j] = from_[j] + s * delta;
    qd_[j] = rate_ * ds * delta / wp.duration;
  }
}

}  // namespace cellguard::sim
