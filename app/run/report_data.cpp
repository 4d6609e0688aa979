#include "app/run/report_data.hpp"

#include <algorithm>
#include <cmath>

namespace cellguard::run {

using perception::SafetyState;

namespace {

constexpr SafetyState kStates[] = {SafetyState::kRun, SafetyState::kHalt, SafetyState::kWaitConfirm,
                                   SafetyState::kStop, SafetyState::kFault};

int stateIndex(SafetyState s) {
  for (int k = 0; k < 5; ++k) {
    if (kStates[k] == s) return k;
  }
  return 1;
}

nlohmann::json rounded(double v) {
  if (!std::isfinite(v)) return nullptr;
  return std::round(v * 1e4) / 1e4;
}

/// Smallest (`smallest`) or largest finite value of f over [begin, end); null when none.
template <typename F>
nlohmann::json pick(const std::vector<FrameRecord>& r, size_t begin, size_t end, F f,
                    bool smallest) {
  double best = NAN;
  for (size_t k = begin; k < end; ++k) {
    const double v = f(r[k]);
    if (!std::isfinite(v)) continue;
    if (std::isnan(best) || (smallest ? v < best : v > best)) best = v;
  }
  return rounded(best);
}

/// {t, <key>} of f over buckets of consecutive records.
template <typename F>
nlohmann::json series(const std::vector<FrameRecord>& r, size_t max_points, const char* key, F f,
                      bool smallest) {
  nlohmann::json t = nlohmann::json::array(), v = nlohmann::json::array();
  const size_t buckets = std::min(r.size(), std::max<size_t>(max_points, 1));
  for (size_t b = 0; b < buckets; ++b) {
    const size_t begin = b * r.size() / buckets, end = (b + 1) * r.size() / buckets;
    t.push_back(rounded(r[begin].timestamp));
    v.push_back(pick(r, begin, end, f, smallest));
  }
  return {{"t", t}, {key, v}};
}

nlohmann::json states(const std::vector<FrameRecord>& r) {
  nlohmann::json t = nlohmann::json::array(), s = nlohmann::json::array();
  for (size_t k = 0; k < r.size(); ++k) {
    if (k > 0 && r[k].state == r[k - 1].state) continue;
    t.push_back(rounded(r[k].timestamp));
    s.push_back(stateIndex(r[k].state));
  }
  return {{"t", t}, {"s", s}};
}

nlohmann::json videoMap(const ReportContext& c) {
  if (c.video.empty() || c.video_anchors.empty()) return nullptr;
  nlohmann::json t = nlohmann::json::array(), v = nlohmann::json::array();
  for (const auto& [run, video] : c.video_anchors) {
    t.push_back(rounded(run));
    v.push_back(rounded(video));
  }
  return {{"t", t}, {"v", v}, {"frame_s", rounded(c.period)}};
}

}  // namespace

nlohmann::json reportData(const std::vector<FrameRecord>& r, const std::vector<ReportEvent>& ev,
                          const ReportContext& c, std::size_t max_points) {
  nlohmann::json names = nlohmann::json::array();
  for (SafetyState s : kStates) names.push_back(perception::toString(s));
  nlohmann::json events = nlohmann::json::array();
  for (const ReportEvent& e : ev)
    events.push_back({{"t", rounded(e.time)}, {"kind", e.kind}, {"label", e.label}});
  const bool live = std::any_of(r.begin(), r.end(),
                                [](const FrameRecord& f) { return std::isfinite(f.latency_ms); });
  auto distance = [](const FrameRecord& f) { return f.min_distance; };
  auto timing = [](const FrameRecord& f) { return f.evaluated ? f.times.total / 1000.0 : NAN; };
  auto latency = [](const FrameRecord& f) { return f.latency_ms; };
  return {
      {"t0", rounded(r.empty() ? 0.0 : r.front().timestamp)},
      {"t1", rounded(r.empty() ? 1.0 : r.back().timestamp + c.period)},
      {"state_names", names},
      {"state", states(r)},
      {"distance", series(r, max_points, "d", distance, true)},
      {"timing", series(r, max_points, "ms", timing, false)},
      {"latency", live ? series(r, max_points, "ms", latency, false) : nlohmann::json(nullptr)},
      {"zones", {{"omega", c.robot_margin}, {"delta", c.danger_margin}}},
      {"video_map", videoMap(c)},
      {"events", events},
  };
}

}  // namespace cellguard::run
