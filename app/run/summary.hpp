#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/run/evaluation.hpp"
#include "app/run/frame_log.hpp"
#include "app/run/histogram.hpp"

namespace cellguard::run {

/// summary.json of one run (keys in docs/processing.md).
struct RunSummary {
  std::string name;
  int frames = 0;            ///< frames listed (processed + skipped)
  int evaluated = 0;         ///< frames with a full result
  int skipped = 0;           ///< bad frames skipped with --keep-going
  double duration_s = 0.0;   ///< first frame to last frame + one period
  int halts = 0;             ///< transitions into HALT
  double halt_time_s = 0.0;  ///< time in HALT
  int confirm_requests = 0;  ///< transitions into WAIT_CONFIRM
  int button_presses = 0;
  int faults = 0;   ///< input faults and the monitor's FAULT
  Stats timing_ms;  ///< per-frame path (FrameResult::times.total) of evaluated frames
  /// Live runs: from a frame's arrival to the permit leaving for the robot (docs/live.md).
  std::optional<Stats> latency_ms;
  double idle_fraction = 0.0;
  std::optional<TruthMetrics> truth;
  double wall_s = 0.0;  ///< wall time of the run
};

/// Fills the frame-derived figures (frames, evaluated, skipped, duration, halt time, timing,
/// idle fraction) from the records; `period` is the nominal frame period [s].
void summarise(const std::vector<FrameRecord>& records, double period, RunSummary& summary);

/// The figures summarise() derives from the records, kept as running totals in constant memory
/// for runs that last hours (the live monitor): the counts, halt time, duration and idle
/// fraction are exact; the timing percentiles come from a histogram of 1 µs bins (up to 100 ms).
class RunningSummary {
 public:
  explicit RunningSummary(double period) : period_(period) {}
  void add(const FrameRecord& record);
  /// Fills the same fields as summarise().
  void fill(RunSummary& summary) const;

 private:
  double period_;
  int frames_ = 0, evaluated_ = 0, skipped_ = 0;
  double halt_time_ = 0.0, idle_time_ = 0.0;
  double first_ = 0.0, last_ = 0.0;  // first and latest record time
  double first_decision_ = 0.0, last_decision_ = 0.0;
  bool any_decision_ = false;
  bool last_halt_ = false, last_idle_ = false;  // state of the latest record / decision
  Histogram timing_{0.001, 100.0};              // 1 µs bins to 100 ms: 0.8 MB
};

/// The decisions of processed (not skipped) frames, for evaluate().
std::vector<Decision> decisionsOf(const std::vector<FrameRecord>& records);

nlohmann::json toJson(const RunSummary& summary);

/// Writes summary.json; throws std::runtime_error naming the file on failure.
void writeSummary(const std::filesystem::path& path, const RunSummary& summary);

}  // namespace cellguard::run
