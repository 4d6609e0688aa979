#pragma once

// Collects what the benchmarks measured, checks the baselines' decisions against cellguard's,
// and summarises everything as one table and as bench.json (docs/benchmark.md).

#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/bench/bench_frames.hpp"

namespace cellguard::bench {

/// What one pipeline measured on one frame set.
struct SetRecord {
  std::vector<double> frame_ms;                         ///< wall time per frame (or cycle) [ms]
  std::vector<double> cpu_ms;                           ///< this thread's CPU time, likewise [ms]
  std::map<std::string, std::vector<double>> steps_us;  ///< per step [µs]
  std::map<std::string, std::vector<double>> sizes;     ///< per frame: points, voxels, ...
  int checked = 0;     ///< frames whose decision was compared with cellguard's
  int mismatches = 0;  ///< of which decided otherwise
  int stops = 0;       ///< frames this pipeline halted on (checked frames)
};

/// Wall and thread CPU time from construction to stop(). CPU time leaves out the time other
/// processes had the core, which on a shared machine is most of the noise (not cache contention).
class FrameTimer {
 public:
  FrameTimer();
  /// Appends both times [ms] to the record.
  void stop(SetRecord& record) const;

 private:
  std::chrono::steady_clock::time_point wall_;
  double cpu_ns_;
};

class Report {
 public:
  static Report& get();

  /// Starts (or restarts, when Google Benchmark reruns a benchmark) a record.
  SetRecord& begin(const std::string& pipeline, const std::string& set);
  /// Compares a pipeline's decision on frame k of `set` with cellguard's reference decision;
  /// a mismatch prints one line naming the frame, both decisions and `detail`.
  void check(SetRecord& record, const std::string& pipeline, const FrameSet& set, size_t k,
             bool stop, const std::string& detail);

  /// The table: pipelines, then cellguard's scaling with resolution and cameras.
  void print(std::FILE* out) const;
  /// One line: cellguard's per-step medians.
  void printSteps(std::FILE* out) const;
  nlohmann::json json() const;
  /// Over every baseline and set: frames decided otherwise than cellguard, frames compared.
  int mismatches() const;
  int checkedFrames() const;

 private:
  const SetRecord* find(const std::string& pipeline, const std::string& set) const;
  std::vector<double> pooled(const std::string& pipeline, bool cpu = false) const;
  int sumOverBaselines(int SetRecord::*count) const;
  nlohmann::json pipelineJson(const std::string& pipeline, double cellguard_median) const;
  nlohmann::json scalingJson() const;

  std::map<std::string, std::map<std::string, SetRecord>> records_;  // pipeline → set → record
};

/// The p-quantile (0..1) of v, nearest rank; 0 for an empty v.
double percentile(std::vector<double> v, double p);

/// The pipelines of the table, in order, and the scaling runs.
// pcl, pcl_changed_only, octomap, octomap_discretize (the whole frame), then the same with
// "_cropped" (the workspace only)
extern const char* const kBaselines[8];
extern const int kCameraCounts[3];  // 1, 2, 4

}  // namespace cellguard::bench
