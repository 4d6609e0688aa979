#pragma once

// The user study's outputs: study.json, the Markdown table, the HTML page and the PNG plots,
// from a StudyResult (app/study/study_result.hpp). The numbers are computed by summariseStudy()
// (app/study/study_summary.hpp); the statistics are those of app/study/study_stats.hpp.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "app/study/study_result.hpp"

namespace cellguard::study {

/// The study as JSON. Keys: `modes.<mode>` (the nominal runs of fenced, shared, shared_ideal:
/// total_time_s and idle_time_s {mean, sd, ci95: [low, high], n} over the finished runs,
/// robot_moving_s {mean, sd}, tasks_s.task1..task5 {mean, sd}, the sums missed_intrusions,
/// contacts, halts, confirm_requests, restarts, intrusions, false_halts, finished, runs,
/// min_distance_m), `ratios.shared|shared_ideal` ({total, idle} ratios of the means to
/// fenced's, per_seed.{total,idle}.{mean, ci95}), `paper.ratios.{total,idle}` ([low, high]),
/// `sensitivity.robot_speed` and `sensitivity.danger_margin` (arrays of points), `runs` (every
/// run) and `info`. Every undefined number (NaN, ±inf) is null. Never throws.
nlohmann::json studyJson(const StudyResult& result);

/// A Markdown table for a terminal: per mode the times (mean ± sd, 95 % CI), the sub-tasks'
/// means and the event counts; the ratios against fenced beside the paper's ranges; the two
/// sensitivity sweeps. Never throws (beyond std::bad_alloc).
std::string studyTable(const StudyResult& result);

/// Creates the folder `out` (and its parents) and writes study.json, study.md (the table),
/// study.html, total_idle.png, subtasks.png, ratios.png and sensitivity.png there. Each file is
/// written under a temporary name in `out` and then renamed, so none is ever half-written.
/// Throws std::runtime_error naming the folder or the file that could not be written.
void writeStudy(const StudyResult& result, const std::filesystem::path& out);

}  // namespace cellguard::study
