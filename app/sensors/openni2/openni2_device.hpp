#pragma once

#include <memory>
#include <string>

#include "perception/depth_frame.hpp"

namespace cellguard::sensors {

/// One opened OpenNI2 device with its depth stream started, in 1 mm mode. Not thread-safe: one
/// thread opens, reads and destroys it. OpenNI is initialised once per process on first use
/// and shut down at exit.
class OpenNi2Device {
 public:
  /// Opens `uri` ("" = the first device found, "Dummy" = OpenNI2's test device) and starts a
  /// PIXEL_FORMAT_DEPTH_1_MM depth stream at width x height, at the frame rate closest to
  /// `rate_hz`. Mirroring is switched off where the device allows it. Throws
  /// std::runtime_error: no such device ("openni2: cannot open device 'X': ..."), or no such
  /// mode (the message lists the device's depth modes, e.g. "320x240@30fps 1mm").
  OpenNi2Device(const std::string& uri, int width, int height, double rate_hz);
  /// stop(), then waits 200 ms before destroy(): OpenNI2 2.2's drivers (Dummy, as checked on
  /// Debian 12) crash when the stream is destroyed while their frame thread is still running.
  ~OpenNi2Device();
  OpenNi2Device(const OpenNi2Device&) = delete;
  OpenNi2Device& operator=(const OpenNi2Device&) = delete;

  enum class Read { kFrame, kTimeout, kError };
  /// Waits up to `timeout_ms` for a frame; on kFrame fills width, height and depth_mm of
  /// `frame` (other fields untouched). kError: the stream failed (`error()` says why).
  Read read(int timeout_ms, perception::DepthFrame& frame);
  const std::string& error() const { return error_; }
  /// The mode in use, e.g. "320x240@30fps 1mm".
  const std::string& mode() const { return mode_; }
  double fps() const { return fps_; }

 private:
  struct Handles;
  std::unique_ptr<Handles> handles_;
  std::string error_;
  std::string mode_;
  double fps_ = 30.0;
};

}  // namespace cellguard::sensors
