#pragma once

// A hand-made StudyResult of known numbers for the report's tests.
//
// Nominal runs (seeds 1, 2, 3):
//   fenced        total 100 110 120, idle 50 60 70, all finished
//   shared        total  80  99 (500: seed 3 stalled), idle 20 24 (400)
//   shared_ideal  total  75  77  79, idle 18 19 20
// Sensitivity runs (speed 0.5 and 1.5 at Δω 0.1; Δω 0.05 at speed 1), seeds 1, 2 and a
// seed 3 that the report must leave out (sensitivity_seeds = 2), and a repeat of fenced's
// seed 1 at the nominal point that the nominal run must win over.

#include <cmath>
#include <limits>

#include "app/study/study_result.hpp"

namespace cellguard::study::test {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

inline RunResult run(Mode mode, int seed, double total, double idle, bool finished = true) {
  RunResult r;
  r.mode = mode;
  r.seed = seed;
  r.robot_speed_scale = 1.0;
  r.danger_margin_m = 0.1;
  r.finished = finished;
  r.failure = finished ? "" : "stalled in HALT";
  r.total_time_s = total;
  r.idle_time_s = idle;
  r.robot_moving_s = total - idle;
  r.task_s = {10.0 + 2 * (seed - 1), 20, 30, 40, 50};
  r.min_distance_m = kNaN;
  r.frames = 1000;
  r.wall_s = 2.0;
  return r;
}

inline RunResult sweepRun(Mode mode, int seed, double speed, double margin, double total) {
  RunResult r = run(mode, seed, total, total / 2);
  r.variant = speed != 1.0 ? "speed " + std::to_string(speed) : "margin " + std::to_string(margin);
  r.robot_speed_scale = speed;
  r.danger_margin_m = margin;
  return r;
}

inline StudyResult knownStudy() {
  StudyResult s;
  s.info.seeds = 3;
  s.info.sensitivity_seeds = 2;
  s.info.speed_scales = {1.5, 0.5, 1.0};
  s.info.danger_margins = {0.1, 0.05};
  s.info.nominal_danger_margin = 0.1;
  s.info.cell = "config/cell.yaml";
  s.info.version = "0.1.0";
  s.info.wall_s = 42.0;
  const Mode f = Mode::kFenced, sh = Mode::kShared, id = Mode::kSharedIdeal;
  s.runs = {run(f, 1, 100, 50), run(f, 2, 110, 60), run(f, 3, 120, 70),
            run(sh, 1, 80, 20), run(sh, 2, 99, 24), run(sh, 3, 500, 400, false),
            run(id, 1, 75, 18), run(id, 2, 77, 19), run(id, 3, 79, 20)};
  RunResult* shared = &s.runs[3];
  const int halts[] = {2, 3, 4}, confirms[] = {1, 1, 0}, restarts[] = {2, 3, 1};
  const int missed[] = {0, 1, 0}, false_halts[] = {1, 0, 0}, contacts[] = {0, 0, 1};
  const double distance[] = {0.30, 0.25, std::numeric_limits<double>::infinity()};
  const double task1[] = {8, 10, 30};
  for (int k = 0; k < 3; ++k) {
    shared[k].halts = halts[k];
    shared[k].confirm_requests = confirms[k];
    shared[k].restarts = restarts[k];
    shared[k].intrusions = 3;
    shared[k].missed_intrusions = missed[k];
    shared[k].false_halts = false_halts[k];
    shared[k].contacts = contacts[k];
    shared[k].min_distance_m = distance[k];
    shared[k].task_s[0] = task1[k];
  }
  shared[0].task_s[4] = 5;
  shared[1].task_s[4] = 7;
  shared[2].task_s[4] = kNaN;  // stalled before the nuts
  const struct {
    double speed, margin, fenced[3], shared[3], ideal[3];
    bool ideal_runs;
  } points[] = {{0.5, 0.1, {200, 220, 1000}, {150, 154, 10}, {140, 144, 1}, true},
                {1.5, 0.1, {80, 80, 1000}, {60, 64, 10}, {0, 0, 0}, false},
                {1.0, 0.05, {100, 100, 1000}, {70, 72, 10}, {65, 65, 1}, true}};
  for (const auto& p : points) {
    for (int seed = 1; seed <= 3; ++seed) {
      s.runs.push_back(sweepRun(f, seed, p.speed, p.margin, p.fenced[seed - 1]));
      s.runs.push_back(sweepRun(sh, seed, p.speed, p.margin, p.shared[seed - 1]));
      if (p.ideal_runs) s.runs.push_back(sweepRun(id, seed, p.speed, p.margin, p.ideal[seed - 1]));
    }
  }
  RunResult repeat = sweepRun(f, 1, 1.0, 0.1, 5000);
  repeat.variant = "repeat";
  s.runs.push_back(repeat);
  return s;
}

}  // namespace cellguard::study::test
