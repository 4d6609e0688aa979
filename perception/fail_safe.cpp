#include "perception/fail_safe.hpp"

#include <cstring>

namespace cellguard::perception {

std::uint64_t hashDepth(const DepthFrame& frame) {
  // Eight independent FNV-style lanes: each multiply waits for its lane's last one, so more
  // lanes keep the multiplier busy.
  constexpr std::uint64_t kPrime = 0x100000001b3ull;
  std::uint64_t lane[8];
  for (int k = 0; k < 8; ++k) lane[k] = 0xcbf29ce484222325ull + 0x9e3779b97f4a7c15ull * k;
  const std::uint16_t* data = frame.depth_mm.data();
  const size_t n = frame.depth_mm.size();
  size_t i = 0;
  for (; i + 32 <= n; i += 32) {
    for (int k = 0; k < 8; ++k) {
      std::uint64_t word;
      std::memcpy(&word, data + i + 4 * static_cast<size_t>(k), sizeof(word));
      lane[k] = (lane[k] ^ word) * kPrime;
    }
  }
  for (; i < n; ++i) lane[0] = (lane[0] ^ data[i]) * kPrime;
  std::uint64_t h = n;
  for (int k = 0; k < 8; ++k) h ^= lane[k] * (2 * k + 1);
  return h;
}

FrameGuard::FrameGuard(const FailSafeConfig& config, double frame_period, int width, int height)
    : config_(config),
      limit_(config.watchdog_periods * frame_period),
      width_(width),
      height_(height) {}

FrameGuard::Admission FrameGuard::admit(const DepthFrame& frame) {
  Admission a;
  const std::string at = "frame " + std::to_string(frame.index);
  if (frame.width != width_ || frame.height != height_ ||
      frame.depth_mm.size() != static_cast<size_t>(width_) * static_cast<size_t>(height_)) {
    a.halt = Reason::kBadFrame;
    a.detail = at + ": " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
               " with " + std::to_string(frame.depth_mm.size()) + " values, camera is " +
               std::to_string(width_) + "x" + std::to_string(height_);
    return a;
  }
  const std::uint64_t hash = hashDepth(frame);
  const bool repeated = have_frame_ && (hash == last_hash_ || !(frame.timestamp > last_time_));
  if (repeated) {
    ++repeats_;
    if (repeats_ >= config_.frozen_frames) {
      a.halt = Reason::kFrozenFrame;
      a.detail = at + ": repeated " + std::to_string(repeats_) + " times";
    }
    return a;
  }
  repeats_ = 0;
  a.fresh = true;
  const double since = have_frame_ ? frame.timestamp - last_time_ : frame.timestamp - start_;
  if (since > limit_ && have_frame_) {
    a.halt = Reason::kWatchdog;
    a.detail = at + ": " + std::to_string(since) + " s since the last frame";
  }
  have_frame_ = true;
  last_time_ = frame.timestamp;
  last_hash_ = hash;
  return a;
}

bool FrameGuard::expired(double now) const {
  return now - (have_frame_ ? last_time_ : start_) > limit_;
}

}  // namespace cellguard::perception
