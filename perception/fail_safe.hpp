#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "perception/depth_frame.hpp"
#include "perception/monitor_config.hpp"
#include "perception/safety_state.hpp"

namespace cellguard::perception {

/// Counts consecutive frames in which a condition holds; fires once the run reaches `frames`.
class Persistence {
 public:
  explicit Persistence(int frames) : frames_(frames < 1 ? 1 : frames) {}
  /// Feeds one frame; true while the condition has held for at least `frames` frames in a row.
  bool update(bool condition) {
    run_ = condition ? run_ + 1 : 0;
    return run_ >= frames_;
  }
  int run() const { return run_; }

 private:
  int frames_;
  int run_ = 0;
};

/// A fast 64-bit content hash of a depth image (four independent FNV-style lanes).
std::uint64_t hashDepth(const DepthFrame& frame);

/// The checks a frame must pass before it is looked at (fail safe: what cannot be vouched for
/// halts): size, watchdog gap, frozen content or timestamp. Also answers the watchdog between
/// frames (expired()).
class FrameGuard {
 public:
  /// `frame_period` = 1 / camera rate [s]; the watchdog limit is watchdog_periods of it.
  FrameGuard(const FailSafeConfig& config, double frame_period, int width, int height);

  /// The outcome for one frame.
  struct Admission {
    bool fresh = false;          ///< new content and a later timestamp: process it
    std::optional<Reason> halt;  ///< a reason to halt now
    std::string detail;
  };
  Admission admit(const DepthFrame& frame);
  /// True when no fresh frame has arrived for longer than the watchdog limit before `now` [s],
  /// or none at all since construction and `now` is past the limit from `start`.
  bool expired(double now) const;
  double limit() const { return limit_; }
  /// Sets the time the watchdog counts from before the first frame [s].
  void start(double now) { start_ = now; }

 private:
  FailSafeConfig config_;
  double limit_;
  int width_;
  int height_;
  bool have_frame_ = false;
  double last_time_ = 0.0;
  double start_ = 0.0;
  std::uint64_t last_hash_ = 0;
  int repeats_ = 0;
};

}  // namespace cellguard::perception
