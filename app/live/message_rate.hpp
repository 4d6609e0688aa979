#pragma once

#include <cstddef>
#include <deque>

#include "app/live/live_io.hpp"

namespace cellguard::live {

/// Messages per second over about the last second, for LinkHealth::rate_hz. Plain value type:
/// the owner serialises access (a link keeps it under its own mutex).
class MessageRate {
 public:
  /// Records one message at `now` [s, any monotonic clock].
  void add(double now) {
    times_.push_back(now);
    drop(now);
  }
  /// Messages per second in the window ending at `now` [s].
  double rate(double now) {
    drop(now);
    return static_cast<double>(times_.size()) / kWindow;
  }

 private:
  static constexpr double kWindow = 1.0;  // [s]
  static constexpr std::size_t kMaxKept = 20000;
  void drop(double now) {
    while (!times_.empty() && (times_.front() < now - kWindow || times_.size() > kMaxKept)) {
      times_.pop_front();
    }
  }
  std::deque<double> times_;
};

/// A device source's health() state: the LinkHealth its device thread or callbacks keep (name,
/// connected, detail, reconnects) and the rate of its messages. Plain value type: the owner
/// serialises access.
struct RatedHealth {
  LinkHealth health;
  MessageRate rate;

  /// One message (a frame) arrived at `now` [s, monitor clock].
  void message(double now) {
    health.last_message = now;
    rate.add(now);
  }
  /// What health() reports at `now` [s]: the kept fields and the rate over the last second.
  LinkHealth at(double now) {
    LinkHealth h = health;
    h.rate_hz = rate.rate(now);
    return h;
  }
};

}  // namespace cellguard::live
