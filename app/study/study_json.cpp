// studyJson(): the study.json document (app/study/study_report.hpp).

#include <cmath>

#include "app/study/study_report.hpp"
#include "app/study/study_summary.hpp"

namespace cellguard::study {

namespace {

using nlohmann::json;

/// JSON has no NaN or infinity: they become null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json interval(const Summary& s) { return json::array({number(s.ci_low), number(s.ci_high)}); }

json fullSummary(const Summary& s) {
  return {{"mean", number(s.mean)}, {"sd", number(s.sd)}, {"ci95", interval(s)}, {"n", s.n}};
}

json meanSd(const Summary& s) { return {{"mean", number(s.mean)}, {"sd", number(s.sd)}}; }

json modeJson(const ModeSummary& m) {
  json tasks = json::object();
  for (int t = 0; t < kTaskCount; ++t) tasks["task" + std::to_string(t + 1)] = meanSd(m.tasks[t]);
  return {{"total_time_s", fullSummary(m.total)},
          {"idle_time_s", fullSummary(m.idle)},
          {"robot_moving_s", meanSd(m.moving)},
          {"tasks_s", tasks},
          {"missed_intrusions", m.missed_intrusions},
          {"contacts", m.contacts},
          {"halts", m.halts},
          {"confirm_requests", m.confirm_requests},
          {"restarts", m.restarts},
          {"intrusions", m.intrusions},
          {"false_halts", m.false_halts},
          {"finished", m.finished},
          {"runs", m.runs},
          {"min_distance_m", number(m.min_distance_m)}};
}

json ratioJson(const RatioSummary& r) {
  const json per_seed = {
      {"total", {{"mean", number(r.per_seed_total.mean)}, {"ci95", interval(r.per_seed_total)}}},
      {"idle", {{"mean", number(r.per_seed_idle.mean)}, {"ci95", interval(r.per_seed_idle)}}}};
  return {{"total", number(r.total)}, {"idle", number(r.idle)}, {"per_seed", per_seed}};
}

json pointJson(const SweepPoint& p, const char* key) {
  json j = {{key, p.value}};
  for (Mode m : {Mode::kShared, Mode::kSharedIdeal}) {
    const int i = static_cast<int>(m);
    j["ratios"][modeName(m)] = {{"total", number(p.total_ratio[i])},
                                {"idle", number(p.idle_ratio[i])}};
  }
  for (Mode m : kModes) {
    j["total_time_s"][modeName(m)] = number(p.total_s[static_cast<int>(m)]);
    j["idle_time_s"][modeName(m)] = number(p.idle_s[static_cast<int>(m)]);
  }
  return j;
}

json runJson(const RunResult& r) {
  json tasks = json::array();
  for (double t : r.task_s) tasks.push_back(number(t));
  return {{"mode", modeName(r.mode)},
          {"seed", r.seed},
          {"variant", r.variant},
          {"robot_speed_scale", number(r.robot_speed_scale)},
          {"danger_margin_m", number(r.danger_margin_m)},
          {"finished", r.finished},
          {"failure", r.failure},
          {"total_time_s", number(r.total_time_s)},
          {"idle_time_s", number(r.idle_time_s)},
          {"robot_moving_s", number(r.robot_moving_s)},
          {"task_s", tasks},
          {"halts", r.halts},
          {"confirm_requests", r.confirm_requests},
          {"restarts", r.restarts},
          {"intrusions", r.intrusions},
          {"missed_intrusions", r.missed_intrusions},
          {"false_halts", r.false_halts},
          {"contacts", r.contacts},
          {"min_distance_m", number(r.min_distance_m)},
          {"frames", r.frames},
          {"wall_s", number(r.wall_s)}};
}

json infoJson(const StudyInfo& info) {
  json speeds = json::array(), margins = json::array();
  for (double v : info.speed_scales) speeds.push_back(number(v));
  for (double v : info.danger_margins) margins.push_back(number(v));
  return {{"seeds", info.seeds},
          {"sensitivity_seeds", info.sensitivity_seeds},
          {"speed_scales", speeds},
          {"danger_margins", margins},
          {"nominal_danger_margin", number(info.nominal_danger_margin)},
          {"cell", info.cell},
          {"version", info.version},
          {"wall_s", number(info.wall_s)}};
}

}  // namespace

json studyJson(const StudyResult& result) {
  const StudySummary s = summariseStudy(result);
  json j;
  for (Mode m : kModes) j["modes"][modeName(m)] = modeJson(s.modes[static_cast<int>(m)]);
  for (Mode m : {Mode::kShared, Mode::kSharedIdeal}) {
    j["ratios"][modeName(m)] = ratioJson(s.ratios[static_cast<int>(m)]);
  }
  j["paper"]["ratios"] = {{"total", json::array({kPaperTotalRatio.low, kPaperTotalRatio.high})},
                          {"idle", json::array({kPaperIdleRatio.low, kPaperIdleRatio.high})}};
  json speed = json::array(), margin = json::array();
  for (const SweepPoint& p : s.speed) speed.push_back(pointJson(p, "scale"));
  for (const SweepPoint& p : s.margin) margin.push_back(pointJson(p, "margin_m"));
  j["sensitivity"] = {{"robot_speed", speed}, {"danger_margin", margin}};
  json runs = json::array();
  for (const RunResult& r : result.runs) runs.push_back(runJson(r));
  j["runs"] = runs;
  j["info"] = infoJson(result.info);
  return j;
}

}  // namespace cellguard::study
