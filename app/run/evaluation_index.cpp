#include "app/run/evaluation_index.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/run/report_assets.hpp"
#include "app/run/report_format.hpp"
#include "app/run/report_verdict.hpp"

namespace cellguard::run {

namespace {

using fmt::escapeHtml;

Verdict verdictOfRow(const RunSummary& s) {
  // summary.json keeps no frame times: frames are spread evenly over the run.
  const double period = s.frames > 0 ? s.duration_s / s.frames : 0.0;
  return verdictOf(s, [period](std::uint64_t f) { return static_cast<double>(f) * period; });
}

std::string headline(const std::vector<EvaluationRow>& rows) {
  std::string unsafe;
  int n = 0;
  for (const EvaluationRow& r : rows) {
    if (verdictOfRow(r.summary).level != VerdictLevel::kNotSafe) continue;
    unsafe += (n++ > 0 ? ", " : "") + r.scenario;
  }
  if (n == 0) {
    return rows.size() == 1 ? "Safe: the one scenario."
                            : "Safe: all " + std::to_string(rows.size()) + " scenarios.";
  }
  return "NOT SAFE: " + std::to_string(n) + " of " + std::to_string(rows.size()) + " scenarios (" +
         unsafe + ").";
}

void row(std::ostream& o, const EvaluationRow& r) {
  const RunSummary& s = r.summary;
  const Verdict v = verdictOfRow(s);
  const TruthMetrics t = s.truth.value_or(TruthMetrics{});
  const char* cls = v.level == VerdictLevel::kNotSafe ? "unsafe"
                    : v.level == VerdictLevel::kSafe  ? "safe"
                                                      : "notruth";
  const std::string link = r.scenario + "/report.html";
  o << "<tr><td><a href='" << escapeHtml(link) << "'>" << escapeHtml(r.scenario) << "</a></td><td>"
    << escapeHtml(r.mode) << "</td><td class='verdict-cell " << cls << "'>" << escapeHtml(v.text)
    << "</td><td class='num'>" << t.intrusions << "</td><td class='num'>" << t.missed_intrusions
    << "</td><td class='num'>" << t.false_halts << "</td><td class='num'>"
    << (t.contacts ? std::to_string(*t.contacts) : "-") << "</td><td class='num'>"
    << fmt::percent(s.idle_fraction) << "</td><td class='num'>"
    << fmt::withUnit(s.timing_ms.median, "ms") << " / " << fmt::withUnit(s.timing_ms.p99, "ms")
    << "</td></tr>";
}

}  // namespace

void writeEvaluationIndex(const std::filesystem::path& path,
                          const std::vector<EvaluationRow>& rows) {
  std::ostringstream o;
  const std::string head = headline(rows);
  const bool safe = head.rfind("Safe", 0) == 0;
  o << "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>cellguard evaluation"
       "</title><style>"
    << reportAsset("report.css")
    << "\ntd.verdict-cell.unsafe{color:#8b1d1d;font-weight:600}</style></head><body>"
       "<h1>cellguard evaluation</h1><p class='verdict "
    << (safe ? "safe" : "unsafe") << "' id='verdict'>" << escapeHtml(head) << "</p>"
    << "<p class='note'>Every scenario run through the simulator and the monitor, judged against "
       "its truth: safe when no intrusion was missed and the person never touched the moving "
       "robot; false halts cost time, not safety. A scenario's name opens its report. "
       "evaluation.md and evaluation.json beside this page hold the full table.</p>"
       "<table class='figures' id='scenarios'><thead><tr><th>scenario</th><th>mode</th>"
       "<th>verdict</th><th>intrusions</th><th>missed</th><th>false halts</th><th>contacts</th>"
       "<th>robot idle</th><th>time per frame (median / p99)</th></tr></thead><tbody>";
  for (const EvaluationRow& r : rows) row(o, r);
  o << "</tbody></table></body></html>\n";
  std::ofstream out(path);
  out << o.str();
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace cellguard::run
