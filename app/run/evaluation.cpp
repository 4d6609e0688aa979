#include "app/run/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace cellguard::run {

Stats stats(std::vector<double> values) {
  Stats s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const auto rank = [&](double q) {
    const auto k = static_cast<size_t>(std::ceil(q * static_cast<double>(values.size())));
    return values[std::min(values.size() - 1, k == 0 ? 0 : k - 1)];
  };
  s.median = rank(0.5);
  s.p99 = rank(0.99);
  s.max = values.back();
  return s;
}

std::vector<Interval> intrusionIntervals(const std::vector<TruthSample>& truth) {
  std::vector<Interval> out;
  bool open = false;
  for (size_t k = 0; k < truth.size(); ++k) {
    const TruthSample& t = truth[k];
    const bool continues = open && t.frame == out.back().last + 1;
    if (t.in_danger && continues) {
      out.back().last = t.frame;
    } else if (t.in_danger) {
      out.push_back({t.frame, t.frame});
    }
    open = t.in_danger;
  }
  return out;
}

double idleFraction(const std::vector<Decision>& decisions, double period) {
  if (decisions.empty()) return 0.0;
  double idle = 0.0;
  for (size_t k = 0; k < decisions.size(); ++k) {
    const double end =
        k + 1 < decisions.size() ? decisions[k + 1].timestamp : decisions[k].timestamp + period;
    if (!decisions[k].may_move) idle += end - decisions[k].timestamp;
  }
  const double total = decisions.back().timestamp + period - decisions.front().timestamp;
  return total > 0 ? idle / total : 0.0;
}

std::vector<std::size_t> intrusionOnsets(const std::vector<Decision>& decisions) {
  std::vector<std::size_t> out;
  for (size_t k = 0; k < decisions.size(); ++k) {
    if (decisions[k].intrusion && (k == 0 || !decisions[k - 1].intrusion)) out.push_back(k);
  }
  return out;
}

namespace {

bool truthNear(const std::vector<TruthSample>& truth, double t, double window) {
  return std::any_of(truth.begin(), truth.end(), [&](const TruthSample& s) {
    return (s.in_danger || s.touching || s.fault) && std::abs(s.timestamp - t) <= window;
  });
}

}  // namespace

std::vector<std::uint64_t> contactOnsets(const std::vector<TruthSample>& truth) {
  std::vector<std::uint64_t> out;
  for (size_t k = 0; k < truth.size(); ++k) {
    const bool continues =
        k > 0 && truth[k - 1].contact && truth[k - 1].frame + 1 == truth[k].frame;
    if (truth[k].contact && !continues) out.push_back(truth[k].frame);
  }
  return out;
}

std::vector<double> distancesAfterHalts(const std::vector<Decision>& decisions,
                                        const std::vector<TruthSample>& truth) {
  std::vector<double> out;
  for (size_t k = 1; k < decisions.size(); ++k) {
    if (!decisions[k].halted || !decisions[k - 1].may_move) continue;
    double until = std::numeric_limits<double>::infinity();
    for (size_t j = k + 1; j < decisions.size(); ++j)
      if (decisions[j].may_move) {
        until = decisions[j].timestamp;
        break;
      }
    double best = std::numeric_limits<double>::infinity();
    for (const TruthSample& t : truth)
      if (t.distance_m && t.timestamp >= decisions[k].timestamp && t.timestamp < until)
        best = std::min(best, *t.distance_m);
    out.push_back(best);
  }
  return out;
}

namespace {

void contactFigures(const std::vector<Decision>& decisions, const std::vector<TruthSample>& truth,
                    TruthMetrics& m) {
  const bool has_3d =
      std::any_of(truth.begin(), truth.end(), [](const TruthSample& t) { return t.distance_m; });
  if (!has_3d) return;
  m.contact_at = contactOnsets(truth);
  m.contacts = static_cast<int>(m.contact_at.size());
  m.distance_after_halt = distancesAfterHalts(decisions, truth);
  if (!m.distance_after_halt.empty())
    m.min_distance_after_halt =
        *std::min_element(m.distance_after_halt.begin(), m.distance_after_halt.end());
}

}  // namespace

TruthMetrics evaluate(const std::vector<Decision>& decisions, const std::vector<TruthSample>& truth,
                      double period, double duration_s, const EvaluationConfig& config) {
  TruthMetrics m;
  std::unordered_map<std::uint64_t, const Decision*> by_frame;
  for (const Decision& d : decisions) by_frame[d.frame] = &d;
  std::vector<double> delays;
  for (const Interval& iv : intrusionIntervals(truth)) {
    ++m.intrusions;
    std::optional<std::uint64_t> hit;
    for (std::uint64_t f = iv.first; f <= iv.last && !hit; ++f) {
      const auto it = by_frame.find(f);
      if (it != by_frame.end() && it->second->halt) hit = f;
    }
    if (hit) {
      delays.push_back(static_cast<double>(*hit - iv.first));
    } else {
      ++m.missed_intrusions;
      m.missed_at.push_back(iv.first);
    }
  }
  if (!delays.empty()) {
    const Stats s = stats(delays);
    m.delay_median = s.median;
    m.delay_max = s.max;
  }
  for (size_t k : intrusionOnsets(decisions)) {
    if (truthNear(truth, decisions[k].timestamp, config.false_halt_window_s)) continue;
    ++m.false_halts;
    m.false_halt_frames.push_back(decisions[k].frame);
  }
  m.false_halts_per_min = duration_s > 0 ? m.false_halts / (duration_s / 60.0) : 0.0;
  m.idle_fraction = idleFraction(decisions, period);
  contactFigures(decisions, truth, m);
  return m;
}

}  // namespace cellguard::run
