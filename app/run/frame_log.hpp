#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "perception/monitor.hpp"

namespace cellguard::run {

/// One row of frames.csv: what the monitor made of a frame (or that the frame was skipped).
struct FrameRecord {
  std::uint64_t index = 0;
  double timestamp = 0.0;  ///< [s]
  bool skipped = false;    ///< bad input skipped with --keep-going (a fault event says why)
  bool evaluated = false;
  perception::SafetyState state = perception::SafetyState::kHalt;  ///< after the frame
  bool halt = false;       ///< the frame stopped the robot (see run::Decision)
  bool intrusion = false;  ///< a change cluster met Z_d
  bool confirm = false;    ///< confirm requests this frame
  int clusters = 0;
  int changed_cells = 0;
  int danger_cells = 0;
  int blind_cells = 0;
  int model_cells_updated = 0;
  double min_distance = 0.0;  ///< [m], +inf without clusters
  double joint_skew = 0.0;    ///< [s]
  perception::StepTimes times;
  double latency_ms = std::nan("");  ///< live: frame arrival to the permit leaving; NaN offline
  std::string reasons;               ///< halt reasons joined by ';'
};

/// Builds the record of a processed frame.
FrameRecord recordOf(const perception::FrameResult& result);

/// frames.csv. Columns: index, timestamp, skipped, evaluated, state, decision (halt,
/// confirm, clear, or none when not evaluated), reasons, clusters, changed_cells, danger_cells,
/// blind_cells, model_cells_updated, min_distance_m (empty = no cluster), joint_skew_s, and the
/// step times in µs: admit, zones, deproject, self_filter_rasterise, compare, cluster, decide,
/// model_update, distance, total; then latency_ms (live runs: from the frame's arrival at
/// cellguard to the permit leaving for the robot; empty offline).
class FrameLog {
 public:
  /// Throws std::runtime_error naming the file when it cannot be written.
  explicit FrameLog(const std::filesystem::path& path);
  ~FrameLog();
  FrameLog(const FrameLog&) = delete;
  FrameLog& operator=(const FrameLog&) = delete;

  void write(const FrameRecord& record);

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

}  // namespace cellguard::run
