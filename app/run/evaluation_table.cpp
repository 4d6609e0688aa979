#include "app/run/evaluation_table.hpp"

#include <cmath>
#include <cstdio>

namespace cellguard::run {

namespace {

std::string num(double v, const char* fmt = "%.3g") {
  char buf[32];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

std::string opt(const std::optional<double>& v) { return v ? num(*v, "%.0f") : "-"; }

std::string contacts(const TruthMetrics& t) {
  return t.contacts ? std::to_string(*t.contacts) : "-";
}

// "-" without a HALT (or without 3-D truth), "none" when nobody was in the cell after any HALT.
std::string distanceAfterHalt(const TruthMetrics& t) {
  if (!t.min_distance_after_halt) return "-";
  return std::isfinite(*t.min_distance_after_halt) ? num(*t.min_distance_after_halt, "%.3f")
                                                   : "none";
}

}  // namespace

std::string markdownTable(const std::vector<EvaluationRow>& rows) {
  std::string out =
      "| scenario | mode | frames | intrusions | missed | delay median [frames] | delay max "
      "[frames] | false halts | false halts/min | contacts | min distance after halt [m] | idle "
      "fraction | timing median [ms] | timing p99 [ms] |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const EvaluationRow& r : rows) {
    const RunSummary& s = r.summary;
    const TruthMetrics t = s.truth.value_or(TruthMetrics{});
    out += "| " + r.scenario + " | " + r.mode + " | " + std::to_string(s.frames) + " | " +
           std::to_string(t.intrusions) + " | " + std::to_string(t.missed_intrusions) + " | " +
           opt(t.delay_median) + " | " + opt(t.delay_max) + " | " + std::to_string(t.false_halts) +
           " | " + num(t.false_halts_per_min, "%.2f") + " | " + contacts(t) + " | " +
           distanceAfterHalt(t) + " | " + num(s.idle_fraction, "%.2f") + " | " +
           num(s.timing_ms.median, "%.2f") + " | " + num(s.timing_ms.p99, "%.2f") + " |\n";
  }
  return out;
}

nlohmann::json evaluationJson(const std::vector<EvaluationRow>& rows) {
  nlohmann::json list = nlohmann::json::array();
  for (const EvaluationRow& r : rows) {
    list.push_back({{"scenario", r.scenario}, {"mode", r.mode}, {"summary", toJson(r.summary)}});
  }
  return {{"scenarios", list}};
}

}  // namespace cellguard::run
