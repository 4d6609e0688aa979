#pragma once

#include <thread>

#include "app/live/live_io.hpp"

namespace cellguard::live {

/// Sleeps until monitor time `until` [s] on `clock`; returns at once when it has passed.
inline void sleepUntil(const MonitorClock& clock, double until) {
  const double wait = until - clock.now();
  if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
}

}  // namespace cellguard::live
