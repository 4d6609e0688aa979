#include "app/run/report_verdict.hpp"

#include <algorithm>
#include <cmath>

#include "app/run/report_format.hpp"

namespace cellguard::run {

namespace {

std::string frames(double n) { return fmt::fixed(n, 0) + (n == 1.0 ? " frame" : " frames"); }

std::string safeText(const TruthMetrics& t) {
  std::string s = "Safe: ";
  if (t.intrusions == 0) {
    s += "nobody entered the danger zone";
  } else {
    const bool one = t.intrusions == 1;
    s += std::to_string(t.intrusions) + " of " + std::to_string(t.intrusions) +
         (one ? " intrusion halted" : " intrusions halted");
    if (t.delay_max && *t.delay_max == 0.0) {
      s += one ? " in its first frame" : ", each in its first frame";
    } else if (t.delay_max) {
      s += std::string(one ? ", " : ", each at most ") + frames(*t.delay_max) + " after it began";
    }
  }
  if (t.contacts) s += ", " + fmt::count(*t.contacts, "contact", "contacts");
  return s + ", " + fmt::count(t.false_halts, "false halt", "false halts") + ".";
}

std::string unsafeText(const TruthMetrics& t, const FrameTime& time_of) {
  std::string s = "NOT SAFE: ";
  if (t.missed_intrusions > 0) {
    s += fmt::count(t.missed_intrusions, "missed intrusion", "missed intrusions") + " " +
         atTimes(t.missed_at, time_of);
  }
  if (t.contacts && *t.contacts > 0) {
    if (t.missed_intrusions > 0) s += ", ";
    s += fmt::count(*t.contacts, "contact", "contacts") + " with the moving robot " +
         atTimes(t.contact_at, time_of);
  }
  const int halted = t.intrusions - t.missed_intrusions;
  s += "; " + std::to_string(halted) + " of " + std::to_string(t.intrusions) +
       (t.intrusions == 1 ? " intrusion" : " intrusions") + " halted, ";
  return s + fmt::count(t.false_halts, "false halt", "false halts") + ".";
}

std::string noTruthText(const RunSummary& s) {
  return "No truth to judge safety against: the monitor halted the robot " +
         fmt::count(s.halts, "time", "times") + " (" + fmt::seconds(s.halt_time_s) +
         " halted, robot idle " + fmt::percent(s.idle_fraction) + "), asked for " +
         fmt::count(s.confirm_requests, "confirmation", "confirmations") + ", registered " +
         fmt::count(s.button_presses, "button press", "button presses") + " and " +
         fmt::count(s.faults, "fault", "faults") + ".";
}

std::string stats(const Stats& st, const char* p50) {
  return std::string(p50) + " " + fmt::withUnit(st.median, "ms") + ", p99 " +
         fmt::withUnit(st.p99, "ms") + ", max " + fmt::withUnit(st.max, "ms");
}

}  // namespace

std::string atTimes(const std::vector<std::uint64_t>& list, const FrameTime& time_of) {
  std::string s;
  const size_t shown = std::min<size_t>(list.size(), 3);
  for (size_t k = 0; k < shown; ++k) {
    if (k > 0) s += k + 1 == shown && list.size() <= 3 ? " and " : ", ";
    s += fmt::seconds(time_of(list[k]));
  }
  if (list.size() > 3) s += " and " + std::to_string(list.size() - 3) + " more";
  return s.empty() ? s : "at " + s;
}

Verdict verdictOf(const RunSummary& s, const FrameTime& time_of) {
  if (!s.truth) return {VerdictLevel::kNoTruth, noTruthText(s)};
  const TruthMetrics& t = *s.truth;
  const bool contact = t.contacts && *t.contacts > 0;
  if (t.missed_intrusions > 0 || contact) return {VerdictLevel::kNotSafe, unsafeText(t, time_of)};
  return {VerdictLevel::kSafe, safeText(t)};
}

std::vector<Figure> keyFigures(const RunSummary& s) {
  std::vector<Figure> f = {
      {"Run length", fmt::seconds(s.duration_s), "first frame to last frame plus one period"},
      {"Frames",
       std::to_string(s.frames) + " (" + std::to_string(s.evaluated) + " evaluated, " +
           std::to_string(s.skipped) + " skipped)",
       "evaluated: judged against the background; the others were learnt or bad"},
      {"Halts", std::to_string(s.halts), "times the monitor stopped the robot (into HALT)"},
      {"Time halted", fmt::seconds(s.halt_time_s), "time spent in HALT"},
      {"Robot idle", fmt::percent(s.idle_fraction),
       "share of the run in which the robot was not allowed to move (any state but RUN)"},
      {"Confirm requests", std::to_string(s.confirm_requests),
       "times a still change in the danger zone waited for ENABLE+CONFIRM"},
      {"Button presses", std::to_string(s.button_presses), "virtual button presses registered"},
      {"Faults", std::to_string(s.faults), "input faults and the monitor's FAULT state"},
      {"Time per frame", stats(s.timing_ms, "median"),
       "the monitor's per-frame path; targets: median 1 ms, p99 3 ms"},
  };
  if (s.latency_ms) {
    f.push_back({"Decision latency", stats(*s.latency_ms, "p50"),
                 "live: from a frame's arrival to the permit leaving for the robot"});
  }
  f.push_back({"Wall time", fmt::seconds(s.wall_s), "how long the run took on this machine"});
  return f;
}

std::vector<Figure> truthFigures(const RunSummary& s, double period, const FrameTime& time_of) {
  if (!s.truth) return {};
  const TruthMetrics& t = *s.truth;
  std::string missed = std::to_string(t.missed_intrusions);
  if (t.missed_intrusions > 0) missed += " (" + atTimes(t.missed_at, time_of) + ")";
  std::string delay = "-";
  if (t.delay_median && t.delay_max) {
    delay = "median " + frames(*t.delay_median) + ", max " + frames(*t.delay_max) + " (" +
            fmt::withUnit(*t.delay_max * period * 1000.0, "ms") + ")";
  }
  std::vector<Figure> f = {
      {"Intrusions", std::to_string(t.intrusions),
       "times the person's body entered the danger zone (truth: person_in_danger)"},
      {"Missed intrusions", missed, "intrusions in which no frame halted the robot; must be 0"},
      {"Detection delay", delay,
       "truth frames from an intrusion's start to the first frame that halted"},
      {"False halts",
       std::to_string(t.false_halts) + " (" + fmt::significant(t.false_halts_per_min) + " per min)",
       "intrusion halts with nobody touching the zones within 1 s: lost time, not danger"},
      {"Idle (truth run)", fmt::percent(t.idle_fraction),
       "share of the run in which the robot was not allowed to move"},
  };
  if (t.contacts) {
    std::string c = std::to_string(*t.contacts);
    if (*t.contacts > 0) c += " (" + atTimes(t.contact_at, time_of) + ")";
    f.push_back({"Contacts", c, "times the person touched the moving robot in 3-D; must be 0"});
    std::string d = "-";
    if (t.min_distance_after_halt) {
      d = std::isfinite(*t.min_distance_after_halt) ? fmt::withUnit(*t.min_distance_after_halt, "m")
                                                    : "nobody in the cell";
    }
    f.push_back({"Closest after a halt", d,
                 "smallest person-robot distance from a halt until the robot could move again"});
  }
  return f;
}

}  // namespace cellguard::run
