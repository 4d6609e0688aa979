#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "app/run/frame_log.hpp"
#include "app/run/report_html.hpp"

namespace cellguard::run {

/// The series report.html draws (window.CELLGUARD_REPORT, read by app/report/web/report.js):
/// {t0, t1 [s], state_names, state {t, s}: the state at each change, distance {t, d [m], null
/// without a cluster}, timing {t, ms, null for frames not evaluated}, latency {t, ms} or null
/// (offline), zones {omega, delta} [m], events [{t, kind, label}], video_map {t, v [s],
/// frame_s} (ReportContext::video_anchors) or null without video}. With more than
/// `max_points` records, distance and timing are decimated into `max_points` buckets of
/// consecutive records, each keeping its smallest distance and its longest time (the values a
/// safety reader looks for). Numbers are rounded to 4 decimals.
nlohmann::json reportData(const std::vector<FrameRecord>& records,
                          const std::vector<ReportEvent>& events, const ReportContext& context,
                          std::size_t max_points = 3000);

}  // namespace cellguard::run
