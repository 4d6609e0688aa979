#include "app/run/summary.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace cellguard::run {

void summarise(const std::vector<FrameRecord>& records, double period, RunSummary& s) {
  s.frames = static_cast<int>(records.size());
  s.evaluated = 0;
  s.skipped = 0;
  s.halt_time_s = 0.0;
  std::vector<double> times;
  for (size_t k = 0; k < records.size(); ++k) {
    const FrameRecord& r = records[k];
    s.evaluated += r.evaluated ? 1 : 0;
    s.skipped += r.skipped ? 1 : 0;
    if (r.evaluated) times.push_back(r.times.total / 1000.0);
    const double end = k + 1 < records.size() ? records[k + 1].timestamp : r.timestamp + period;
    if (r.state == perception::SafetyState::kHalt) s.halt_time_s += end - r.timestamp;
  }
  s.duration_s = records.empty() ? 0.0 : records.back().timestamp + period - records[0].timestamp;
  s.timing_ms = stats(times);
  s.idle_fraction = idleFraction(decisionsOf(records), period);
}

void RunningSummary::add(const FrameRecord& r) {
  if (frames_ > 0 && last_halt_) halt_time_ += r.timestamp - last_;
  if (frames_ == 0) first_ = r.timestamp;
  last_ = r.timestamp;
  last_halt_ = r.state == perception::SafetyState::kHalt;
  ++frames_;
  evaluated_ += r.evaluated ? 1 : 0;
  skipped_ += r.skipped ? 1 : 0;
  if (r.evaluated) timing_.add(r.times.total / 1000.0);
  if (r.skipped) return;
  if (any_decision_ && last_idle_) idle_time_ += r.timestamp - last_decision_;
  if (!any_decision_) first_decision_ = r.timestamp;
  any_decision_ = true;
  last_decision_ = r.timestamp;
  last_idle_ = r.state != perception::SafetyState::kRun;
}

void RunningSummary::fill(RunSummary& s) const {
  s.frames = frames_;
  s.evaluated = evaluated_;
  s.skipped = skipped_;
  s.halt_time_s = halt_time_ + (frames_ > 0 && last_halt_ ? period_ : 0.0);
  s.duration_s = frames_ > 0 ? last_ + period_ - first_ : 0.0;
  s.timing_ms = timing_.stats();
  const double idle = idle_time_ + (any_decision_ && last_idle_ ? period_ : 0.0);
  const double total = any_decision_ ? last_decision_ + period_ - first_decision_ : 0.0;
  s.idle_fraction = total > 0 ? idle / total : 0.0;
}

std::vector<Decision> decisionsOf(const std::vector<FrameRecord>& records) {
  std::vector<Decision> out;
  for (const FrameRecord& r : records) {
    if (r.skipped) continue;
    out.push_back({r.index, r.timestamp, r.halt, r.intrusion,
                   r.state == perception::SafetyState::kRun,
                   r.state == perception::SafetyState::kHalt});
  }
  return out;
}

namespace {

/// The first 100 frame numbers of a list (a broken run can list thousands).
nlohmann::json firstFrames(const std::vector<std::uint64_t>& frames) {
  const auto n = std::min<size_t>(frames.size(), 100);
  return std::vector<std::uint64_t>(frames.begin(), frames.begin() + static_cast<long>(n));
}

nlohmann::json optional(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

/// Contacts and distances after HALTs, only when the truth had 3-D geometry.
void contactJson(const TruthMetrics& t, nlohmann::json& j) {
  if (!t.contacts) return;
  j["contacts"] = *t.contacts;
  j["contact_at_frames"] = firstFrames(t.contact_at);
  j["min_distance_after_halt_m"] = optional(t.min_distance_after_halt);
  nlohmann::json each = nlohmann::json::array();
  for (double d : t.distance_after_halt) each.push_back(optional(d));
  j["distance_after_each_halt_m"] = each;
}

}  // namespace

nlohmann::json toJson(const RunSummary& s) {
  nlohmann::json j = {
      {"name", s.name},
      {"frames", s.frames},
      {"evaluated_frames", s.evaluated},
      {"skipped_frames", s.skipped},
      {"duration_s", s.duration_s},
      {"halts", s.halts},
      {"halt_time_s", s.halt_time_s},
      {"confirm_requests", s.confirm_requests},
      {"button_presses", s.button_presses},
      {"faults", s.faults},
      {"idle_fraction", s.idle_fraction},
      {"timing_ms",
       {{"median", s.timing_ms.median}, {"p99", s.timing_ms.p99}, {"max", s.timing_ms.max}}},
      {"wall_s", s.wall_s},
  };
  if (s.latency_ms) {
    j["latency_ms"] = {
        {"p50", s.latency_ms->median}, {"p99", s.latency_ms->p99}, {"max", s.latency_ms->max}};
  }
  if (s.truth) {
    const TruthMetrics& t = *s.truth;
    j["truth"] = {
        {"intrusions", t.intrusions},
        {"missed_intrusions", t.missed_intrusions},
        {"missed_at_frames", firstFrames(t.missed_at)},
        {"detection_delay_frames",
         {{"median", optional(t.delay_median)}, {"max", optional(t.delay_max)}}},
        {"false_halts", t.false_halts},
        {"false_halt_frames", firstFrames(t.false_halt_frames)},
        {"false_halts_per_min", t.false_halts_per_min},
        {"idle_fraction", t.idle_fraction},
    };
    contactJson(t, j["truth"]);
  }
  return j;
}

void writeSummary(const std::filesystem::path& path, const RunSummary& s) {
  std::ofstream out(path);
  out << toJson(s).dump(2) << "\n";
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace cellguard::run
