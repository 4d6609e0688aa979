#pragma once

#include <memory>
#include <string>

#include "app/live/live_io.hpp"
#include "config/live_config.hpp"
#include "geometry/camera_config.hpp"

namespace cellguard::sensors {

/// A live depth camera through OpenNI2 (Debian's libopenni2-0 drivers: PS1080 for PrimeSense
/// Carmine and Asus Xtion, PSLink, OniFile, and the "Dummy" test device).
///
/// Opens `uri` ("" = the first device found; "Dummy" = the test device) with a 1 mm depth stream
/// at the camera's intrinsics width x height. Throws std::runtime_error when the device cannot
/// be opened or has no such mode (the message lists its modes). A reader thread owns the device
/// and queues frames (the newest 4; older ones are dropped). Frame timestamps are the arrival
/// time on the monitor clock (OpenNI's own device clock is not used); frame indices count from 0.
///
/// When the device fails, or sends nothing for max(1 s, 10 frame periods), it is closed and
/// reopened with back-off (live.reconnect_min, doubling up to live.reconnect_max); meanwhile
/// next() waits until its deadline and returns kDisconnected. next() and health() never throw;
/// call them from one thread. It provides no joints.
std::unique_ptr<live::FrameSource> makeOpenNi2Source(const std::string& uri,
                                                     const geometry::CameraConfig& camera,
                                                     const config::LiveConfig& live,
                                                     const live::MonitorClock& clock);

}  // namespace cellguard::sensors
