#include "app/study/study_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cellguard::study {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool same(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

int index(Mode m) { return static_cast<int>(m); }

ModeSummary summariseMode(const std::vector<const RunResult*>& runs) {
  ModeSummary s;
  std::vector<double> total, idle, moving;
  std::array<std::vector<double>, kTaskCount> tasks;
  s.min_distance_m = kNaN;
  for (const RunResult* r : runs) {
    ++s.runs;
    if (r->finished) {
      ++s.finished;
      total.push_back(r->total_time_s);
      idle.push_back(r->idle_time_s);
      moving.push_back(r->robot_moving_s);
    }
    for (int t = 0; t < kTaskCount; ++t) tasks[t].push_back(r->task_s[t]);
    s.halts += r->halts;
    s.confirm_requests += r->confirm_requests;
    s.restarts += r->restarts;
    s.intrusions += r->intrusions;
    s.missed_intrusions += r->missed_intrusions;
    s.false_halts += r->false_halts;
    s.contacts += r->contacts;
    if (std::isfinite(r->min_distance_m) &&
        (std::isnan(s.min_distance_m) || r->min_distance_m < s.min_distance_m)) {
      s.min_distance_m = r->min_distance_m;
    }
  }
  s.total = summarise(total);
  s.idle = summarise(idle);
  s.moving = summarise(moving);
  for (int t = 0; t < kTaskCount; ++t) s.tasks[t] = summarise(tasks[t]);
  return s;
}

/// The finished runs' values of one field, by seed.
template <typename Field>
std::vector<SeedValue> finishedBySeed(const std::vector<const RunResult*>& runs, Field field) {
  std::vector<SeedValue> out;
  for (const RunResult* r : runs) {
    if (r->finished) out.push_back({r->seed, r->*field});
  }
  return out;
}

RatioSummary ratioSummary(const std::vector<const RunResult*>& mode,
                          const std::vector<const RunResult*>& fenced, const ModeSummary& m,
                          const ModeSummary& f) {
  RatioSummary r;
  r.total = ratio(m.total.mean, f.total.mean);
  r.idle = ratio(m.idle.mean, f.idle.mean);
  r.per_seed_total = summarise(pairedRatios(finishedBySeed(mode, &RunResult::total_time_s),
                                            finishedBySeed(fenced, &RunResult::total_time_s)));
  r.per_seed_idle = summarise(pairedRatios(finishedBySeed(mode, &RunResult::idle_time_s),
                                           finishedBySeed(fenced, &RunResult::idle_time_s)));
  return r;
}

std::vector<int> sweepSeeds(const StudyResult& result) {
  std::vector<int> seeds;
  for (const RunResult& r : result.runs) seeds.push_back(r.seed);
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  const int keep = result.info.sensitivity_seeds;
  if (keep > 0 && static_cast<size_t>(keep) < seeds.size()) seeds.resize(keep);
  return seeds;
}

/// One point: per mode and seed one run (the nominal one when a variant repeats it), of the
/// sweep's seeds, at this speed scale and Δω.
SweepPoint sweepPoint(const StudyResult& result, const std::vector<int>& seeds, double value,
                      double speed, double margin) {
  std::array<std::vector<const RunResult*>, kModeCount> chosen;
  for (const RunResult& r : result.runs) {
    if (!same(r.robot_speed_scale, speed) || !same(r.danger_margin_m, margin)) continue;
    if (!std::binary_search(seeds.begin(), seeds.end(), r.seed)) continue;
    auto& list = chosen[index(r.mode)];
    auto old = std::find_if(list.begin(), list.end(),
                            [&](const RunResult* o) { return o->seed == r.seed; });
    if (old == list.end()) {
      list.push_back(&r);
    } else if (r.variant == "nominal" && (*old)->variant != "nominal") {
      *old = &r;
    }
  }
  SweepPoint p;
  p.value = value;
  for (int m = 0; m < kModeCount; ++m) {
    const ModeSummary s = summariseMode(chosen[m]);
    p.runs[m] = s.runs;
    p.total_s[m] = s.total.mean;
    p.idle_s[m] = s.idle.mean;
  }
  for (int m = 0; m < kModeCount; ++m) {
    p.total_ratio[m] = ratio(p.total_s[m], p.total_s[index(Mode::kFenced)]);
    p.idle_ratio[m] = ratio(p.idle_s[m], p.idle_s[index(Mode::kFenced)]);
  }
  return p;
}

std::vector<double> ascending(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), same), v.end());
  return v;
}

}  // namespace

StudySummary summariseStudy(const StudyResult& result) {
  StudySummary s;
  std::array<std::vector<const RunResult*>, kModeCount> nominal;
  for (const RunResult& r : result.runs) {
    if (r.variant == "nominal") nominal[index(r.mode)].push_back(&r);
  }
  for (int m = 0; m < kModeCount; ++m) s.modes[m] = summariseMode(nominal[m]);
  const int f = index(Mode::kFenced);
  for (int m = 0; m < kModeCount; ++m) {
    s.ratios[m] = ratioSummary(nominal[m], nominal[f], s.modes[m], s.modes[f]);
  }
  s.sweep_seeds = sweepSeeds(result);
  const double margin = result.info.nominal_danger_margin;
  for (double scale : ascending(result.info.speed_scales)) {
    s.speed.push_back(sweepPoint(result, s.sweep_seeds, scale, scale, margin));
  }
  for (double dw : ascending(result.info.danger_margins)) {
    s.margin.push_back(sweepPoint(result, s.sweep_seeds, dw, 1.0, dw));
  }
  return s;
}

}  // namespace cellguard::study
