#pragma once

#include <chrono>

namespace cellguard::perception {

/// Step timer: each call returns the microseconds since the previous call (or construction),
/// on the steady clock. Used for FrameResult::times and by the benchmark's baselines.
class LapTimer {
 public:
  double operator()() {
    const auto now = std::chrono::steady_clock::now();
    const double us = std::chrono::duration<double, std::micro>(now - last_).count();
    last_ = now;
    return us;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace cellguard::perception
