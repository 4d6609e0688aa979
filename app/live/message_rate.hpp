#pragma once

#include <cstddef>
#include <deque>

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

}  // namespace cellguard::live
