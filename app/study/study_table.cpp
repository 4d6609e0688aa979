// studyTable(): the Markdown summary a person reads in a terminal (app/study/study_report.hpp).

#include "app/study/study_table.hpp"

#include "app/study/study_format.hpp"
#include "app/study/study_report.hpp"

namespace cellguard::study {

namespace {

int index(Mode m) { return static_cast<int>(m); }

/// "mean [low, high]", the interval left out when undefined.
std::string perSeed(const Summary& s) {
  if (s.n == 0) return "–";
  return fixed(s.mean, 3) + (s.n > 1 ? " " + interval(s, 3) : "");
}

TextTable timesTable(const StudySummary& s) {
  std::vector<std::vector<std::string>> rows;
  for (Mode m : kModes) {
    const ModeSummary& x = s.modes[index(m)];
    rows.push_back({modeName(m), std::to_string(x.runs), std::to_string(x.finished),
                    meanSd(x.total, 1), interval(x.total, 1), meanSd(x.idle, 1),
                    interval(x.idle, 1), meanSd(x.moving, 1)});
  }
  return {"Times per mode (nominal runs; times over the finished runs, mean ± sd)",
          {"mode", "runs", "finished", "total time [s]", "total 95 % CI [s]", "robot idle [s]",
           "idle 95 % CI [s]", "robot moving [s]"},
          rows};
}

TextTable tasksTable(const StudySummary& s) {
  std::vector<std::vector<std::string>> rows;
  for (int t = 0; t < kTaskCount; ++t) {
    std::vector<std::string> r = {taskLabel(t)};
    for (Mode m : kModes) r.push_back(meanSd(s.modes[index(m)].tasks[t], 1));
    rows.push_back(r);
  }
  return {"Sub-tasks per mode (mean ± sd over the runs that reached them)",
          {"sub-task [s]", "fenced", "shared", "shared_ideal"},
          rows};
}

TextTable eventsTable(const StudySummary& s) {
  std::vector<std::vector<std::string>> rows;
  for (Mode m : kModes) {
    const ModeSummary& x = s.modes[index(m)];
    rows.push_back({modeName(m), std::to_string(x.halts), std::to_string(x.confirm_requests),
                    std::to_string(x.restarts), std::to_string(x.intrusions),
                    std::to_string(x.missed_intrusions), std::to_string(x.false_halts),
                    std::to_string(x.contacts), fixed(x.min_distance_m, 3)});
  }
  return {"Events per mode (sums over the nominal runs)",
          {"mode", "halts", "confirm requests", "restarts", "intrusions", "missed intrusions",
           "false halts", "contacts", "min distance [m]"},
          rows};
}

TextTable ratiosTable(const StudySummary& s) {
  std::vector<std::vector<std::string>> rows;
  for (Mode m : {Mode::kShared, Mode::kSharedIdeal}) {
    const RatioSummary& r = s.ratios[index(m)];
    rows.push_back({modeName(m), fixed(r.total, 3), perSeed(r.per_seed_total),
                    rangeText(kPaperTotalRatio), fixed(r.idle, 3), perSeed(r.per_seed_idle),
                    rangeText(kPaperIdleRatio)});
  }
  return {"Ratios against fenced (mode / fenced), beside the paper's (Hietanen et al.)",
          {"mode / fenced", "total time", "total per seed [95 % CI]", "paper total", "idle time",
           "idle per seed [95 % CI]", "paper idle"},
          rows};
}

TextTable sweepTable(const std::string& title, const std::vector<SweepPoint>& points,
                     const std::string& what, int digits) {
  std::vector<std::vector<std::string>> rows;
  const int f = index(Mode::kFenced), sh = index(Mode::kShared), id = index(Mode::kSharedIdeal);
  for (const SweepPoint& p : points) {
    rows.push_back({fixed(p.value, digits), fixed(p.total_s[f], 1), fixed(p.total_s[sh], 1),
                    fixed(p.total_s[id], 1), fixed(p.total_ratio[sh], 3),
                    fixed(p.total_ratio[id], 3), fixed(p.idle_ratio[sh], 3),
                    fixed(p.idle_ratio[id], 3)});
  }
  return {
      title,
      {what, "total fenced [s]", "total shared [s]", "total shared_ideal [s]", "total ratio shared",
       "total ratio shared_ideal", "idle ratio shared", "idle ratio shared_ideal"},
      rows};
}

}  // namespace

std::vector<TextTable> studyTables(const StudySummary& s, const StudyInfo& info) {
  const std::string seeds = "seeds " + seedList(s.sweep_seeds);
  return {timesTable(s),
          tasksTable(s),
          eventsTable(s),
          ratiosTable(s),
          sweepTable("Sensitivity: robot speed scale (" + seeds +
                         "; Δω = " + fixed(info.nominal_danger_margin, 3) + " m)",
                     s.speed, "speed scale", 2),
          sweepTable("Sensitivity: danger margin Δω (" + seeds + "; speed scale 1)", s.margin,
                     "Δω [m]", 3)};
}

std::string studyLine(const StudyInfo& info) {
  return std::to_string(info.seeds) + " seeds per mode, " + std::to_string(info.sensitivity_seeds) +
         " per sensitivity point; cell " + (info.cell.empty() ? "-" : info.cell) + "; cellguard " +
         (info.version.empty() ? "-" : info.version) + "; computing time " + fixed(info.wall_s, 0) +
         " s.";
}

std::string studyTable(const StudyResult& result) {
  const StudySummary s = summariseStudy(result);
  std::string out = "# cellguard study: the engine assembly\n\n" + studyLine(result.info) + "\n\n";
  for (Mode m : kModes) out += std::string("- ") + modeName(m) + ": " + modeDescription(m) + ".\n";
  for (const TextTable& t : studyTables(s, result.info)) {
    out += "\n## " + t.title + "\n\n" + markdownTable(t.header, t.rows);
  }
  return out;
}

}  // namespace cellguard::study
