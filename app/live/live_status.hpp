#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/live/live_io.hpp"
#include "app/run/evaluation.hpp"

namespace cellguard::live {

/// A live run's state, as the progress line and the `--status` file show it.
struct LiveStatus {
  double time = 0.0;                 ///< [s] monitor clock
  double unix_time = 0.0;            ///< [s] wall clock (Unix time) when `time` was read
  std::string state;                 ///< RUN, HALT, WAIT_CONFIRM, STOP, FAULT
  std::vector<std::string> reasons;  ///< HALT/FAULT reasons of the latest frame
  bool learning = false;
  double fps = 0.0;  ///< frames processed over the last second
  std::uint64_t frames = 0;
  int halts = 0;
  int faults = 0;
  run::Stats latency_ms;        ///< frame arrival to the permit leaving, over the run
  double speed_fraction = 0.0;  ///< as sent to the robot
  double min_distance = -1.0;   ///< [m]; -1 unknown
  double rss_mb = 0.0;          ///< resident memory of the process [MB]
  LinkHealth source;
  std::vector<LinkHealth> links;
  std::vector<LinkHealth> views;  ///< the operator views (projector, web dashboard)
};

/// The `--status` JSON: state, reasons, learning, fps, frames, halts, faults, latency_ms {p50,
/// p99, max}, speed_fraction, min_distance_m (null unknown), rss_mb, time_s,
/// unix_time_s (the wall clock at time_s, to line the monitor clock up with other logs), links (the
/// source first, then each robot link: name, role, connected, detail, rate_hz, last_message_s,
/// reconnects), then each operator view with role "view").
nlohmann::json toJson(const LiveStatus& status);

/// Resident memory of this process [MB] (VmRSS of /proc/self/status); 0 when unknown.
double residentMemoryMb();

/// Writes the JSON atomically: to `path`.tmp, then renamed over `path`, so a reader never sees
/// a half-written file. Returns false (and leaves the old file) when it cannot be written.
bool writeStatusFile(const std::filesystem::path& path, const LiveStatus& status);

/// The one-line progress report, e.g. "monitor: 12.0 s RUN 30.0 fps, 2 halts, latency p50
/// 0.6 p99 1.2 ms | source replay:x ok 30 Hz | ur:127.0.0.1 ok 125 Hz".
std::string progressLine(const LiveStatus& status);

}  // namespace cellguard::live
