#pragma once

// The numbers the study's outputs show (JSON, table, plots, page), computed once from the runs.

#include <array>
#include <vector>

#include "app/study/study_result.hpp"
#include "app/study/study_stats.hpp"

namespace cellguard::study {

constexpr int kModeCount = 3;
/// The modes in the order the outputs list them; `static_cast<int>(mode)` indexes arrays.
constexpr std::array<Mode, kModeCount> kModes = {Mode::kFenced, Mode::kShared, Mode::kSharedIdeal};

/// A range of the paper's ratios (shared / fenced), Hietanen et al., section 5.
struct PaperRange {
  double low = 0.0;
  double high = 0.0;
};
/// Total task time: the shared workspace was 21–24 % faster.
constexpr PaperRange kPaperTotalRatio = {0.76, 0.79};
/// Robot idle time: cut by 57–64 %.
constexpr PaperRange kPaperIdleRatio = {0.36, 0.43};

/// One mode over the nominal runs. The times (total, idle, moving) are over the finished runs
/// only (a stalled run has no meaningful total); the sub-tasks over every run that reached
/// them (NaN skipped); the counts are sums over every run.
struct ModeSummary {
  int runs = 0;
  int finished = 0;
  Summary total;                            ///< total task time [s]
  Summary idle;                             ///< robot idle time [s]
  Summary moving;                           ///< robot moving time [s]
  std::array<Summary, kTaskCount> tasks{};  ///< each sub-task's duration [s]
  int halts = 0;
  int confirm_requests = 0;
  int restarts = 0;
  int intrusions = 0;
  int missed_intrusions = 0;
  int false_halts = 0;
  int contacts = 0;
  double min_distance_m = 0.0;  ///< smallest finite min_distance_m of the runs [m]; NaN if none
};

/// A mode against fenced: ratios of the means, and the summary of the paired per-seed ratios
/// (same seed, both runs finished).
struct RatioSummary {
  double total = 0.0;  ///< mean total time / fenced's; NaN when undefined
  double idle = 0.0;   ///< mean idle time / fenced's
  Summary per_seed_total;
  Summary per_seed_idle;
};

/// One point of a sensitivity sweep: means over the finished runs of each mode.
struct SweepPoint {
  double value = 0.0;                            ///< the robot speed scale, or Δω [m]
  std::array<int, kModeCount> runs{};            ///< runs found at this point, per mode
  std::array<double, kModeCount> total_s{};      ///< mean total time [s]; NaN without data
  std::array<double, kModeCount> idle_s{};       ///< mean idle time [s]
  std::array<double, kModeCount> total_ratio{};  ///< total_s[mode] / total_s[fenced]
  std::array<double, kModeCount> idle_ratio{};   ///< idle_s[mode] / idle_s[fenced]
};

/// Everything the outputs show.
struct StudySummary {
  std::array<ModeSummary, kModeCount> modes{};    ///< over the runs with variant "nominal"
  std::array<RatioSummary, kModeCount> ratios{};  ///< each mode against fenced
  /// Over info.speed_scales, ascending: the runs at that speed and the nominal Δω.
  std::vector<SweepPoint> speed;
  /// Over info.danger_margins, ascending: the runs at that Δω and speed scale 1.
  std::vector<SweepPoint> margin;
  /// The seeds the sweeps use: the info.sensitivity_seeds smallest seeds of all runs (all of
  /// them when sensitivity_seeds <= 0), so that every point has the same seeds.
  std::vector<int> sweep_seeds;
};

/// Computes the summary. Never throws; missing data gives NaN (and 0 counts).
StudySummary summariseStudy(const StudyResult& result);

}  // namespace cellguard::study
