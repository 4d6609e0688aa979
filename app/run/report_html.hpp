#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "app/run/event_log.hpp"
#include "app/run/frame_log.hpp"
#include "app/run/summary.hpp"

namespace cellguard::run {

/// An event the report lists: every HALT, confirm request, confirm, press, resume, stop,
/// refusal, fault and skipped frame, with its overlay when one was rendered.
struct ReportEvent {
  std::uint64_t frame = 0;
  double time = 0.0;              ///< run time [s]
  std::string kind;               ///< filter group: "halt", "confirm", "press", "fault" or "other"
  std::string label;              ///< e.g. "halt: change in danger zone"
  std::string png;                ///< overlay path relative to the report, empty when none
  double video_s = std::nan("");  ///< the frame's time in the overlay video [s]; NaN: not in it
};

/// The report's filter group of an event kind: halt; confirm (requests and confirms); press;
/// fault; other (resume, stop, refusal, transition).
const char* reportGroup(EventKind kind);

/// What the report shows besides the records.
struct ReportContext {
  std::string cell;             ///< cell name
  std::string source;           ///< dataset or scenario
  double robot_margin = 0.1;    ///< ω [m]
  double danger_margin = 0.25;  ///< Δω [m]
  double period = 1.0 / 30;     ///< nominal frame period [s]
  std::string video;            ///< overlay video path relative to the report, or empty
  std::string video_mime;       ///< its type for <video>, e.g. "video/webm"
  std::string video_note;       ///< why there is no video (shown instead), when `video` is empty
  /// Where run time meets video time: (run time [s], video time [s]) of the video's first frame
  /// and of each frame after a gap; in between, video time advances with run time. Clicking a
  /// chart seeks the video with it.
  std::vector<std::pair<double, double>> video_anchors;
};

/// Writes a self-contained report.html (docs/processing.md, "The report"): a one-sentence
/// verdict, the key figures and the truth figures with units, charts of the state with the
/// events marked, the closest cluster's distance with the zone edges and the time per frame
/// with its targets (and the live decision latency), drawn in the browser by uPlot and
/// app/report/web/charts.js, both embedded, the overlay video and the event table (filter by
/// kind, each event linked to its overlay and its time in the video). Long runs' series are
/// decimated to a few thousand points, keeping each bucket's smallest distance and longest time.
/// Throws std::runtime_error naming the file on failure.
void writeReport(const std::filesystem::path& path, const RunSummary& summary,
                 const std::vector<FrameRecord>& records, const std::vector<ReportEvent>& events,
                 const ReportContext& context);

/// Run time of a frame number: the record's timestamp, or extrapolated by `period` from the
/// nearest record (frames the camera dropped, frames before the kept records).
double frameTime(const std::vector<FrameRecord>& records, std::uint64_t frame, double period);

}  // namespace cellguard::run
