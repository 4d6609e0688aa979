#include "app/run/report_html.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/run/report_assets.hpp"
#include "app/run/report_data.hpp"
#include "app/run/report_format.hpp"
#include "app/run/report_verdict.hpp"

namespace cellguard::run {

namespace {

using fmt::escapeHtml;

const char* verdictClass(VerdictLevel level) {
  switch (level) {
    case VerdictLevel::kSafe:
      return "safe";
    case VerdictLevel::kNotSafe:
      return "unsafe";
    default:
      return "notruth";
  }
}

void figuresTable(std::ostream& o, const std::vector<Figure>& figures) {
  o << "<table class='figures'><thead><tr><th>figure</th><th>value</th><th>what it means</th>"
       "</tr></thead><tbody>";
  for (const Figure& f : figures) {
    o << "<tr><td>" << escapeHtml(f.name) << "</td><td class='value'>" << escapeHtml(f.value)
      << "</td><td class='meaning'>" << escapeHtml(f.meaning) << "</td></tr>";
  }
  o << "</tbody></table>";
}

void charts(std::ostream& o, bool live, bool video) {
  o << "<h2>Charts</h2><p class='note'>Hover to read the values; drag across a chart to zoom "
       "into that time, double-click to zoom out"
    << (video ? "; click to see that moment in the overlay video" : "")
    << ". The charts share their cursor and zoom.</p>"
       "<div id='chart-state' class='chart'></div><div id='chart-distance' class='chart'></div>"
       "<div id='chart-timing' class='chart'></div>";
  if (live) o << "<div id='chart-latency' class='chart'></div>";
}

void video(std::ostream& o, const ReportContext& c) {
  o << "<h2>Overlay video</h2>";
  if (c.video.empty()) {
    o << "<p class='note'>" << escapeHtml(c.video_note) << "</p>";
    return;
  }
  o << "<p class='note'>The workspace from above, one video frame per camera frame: model grey "
       "by height, Z_r blue, Z_d red, unseen cells purple, clusters orange (red in Z_d), confirm "
       "regions cyan, buttons as circles; the banner gives state, frame, time and reasons. "
       "A time in the event table seeks the video there.</p>"
       "<video id='overlay-video' controls preload='auto' width='640'><source src='"
    << escapeHtml(c.video) << "' type='" << escapeHtml(c.video_mime) << "'>Your browser cannot "
    << "play this video; open <a href='" << escapeHtml(c.video) << "'>" << escapeHtml(c.video)
    << "</a>.</video>";
}

void eventFilters(std::ostream& o, const std::vector<ReportEvent>& events) {
  o << "<div id='event-filters'>";
  const char* groups[] = {"all", "halt", "confirm", "press", "fault", "other"};
  for (const char* g : groups) {
    const auto n = std::string(g) == "all"
                       ? static_cast<long>(events.size())
                       : std::count_if(events.begin(), events.end(),
                                       [&](const ReportEvent& e) { return e.kind == g; });
    o << "<button data-filter='" << g << "'" << (std::string(g) == "all" ? " class='active'" : "")
      << ">" << g << " (" << n << ")</button>";
  }
  o << "</div>";
}

void eventRow(std::ostream& o, const ReportEvent& e) {
  const std::string time = fmt::fixed(e.time, 2) + " s";
  o << "<tr data-kind='" << escapeHtml(e.kind) << "'><td class='num'>";
  if (std::isfinite(e.video_s)) {
    o << "<a href='#overlay-video' data-video='" << fmt::fixed(e.video_s, 3) << "' data-time='"
      << fmt::fixed(e.time, 3) << "' title='show in the video'>" << time << "</a>";
  } else {
    o << time;
  }
  o << "</td><td class='num'>" << e.frame << "</td><td><span class='kind " << escapeHtml(e.kind)
    << "'>" << escapeHtml(e.kind) << "</span></td><td>" << escapeHtml(e.label) << "</td><td>";
  if (!e.png.empty()) {
    o << "<a href='" << escapeHtml(e.png) << "'><img class='thumb' loading='lazy' alt='overlay of "
      << "frame " << e.frame << "' src='" << escapeHtml(e.png) << "'></a>";
  }
  o << "</td></tr>";
}

void eventTable(std::ostream& o, const std::vector<ReportEvent>& events) {
  o << "<h2>Events</h2>";
  if (events.empty()) {
    o << "<p class='note'>No events.</p>";
    return;
  }
  o << "<p class='note'>Every halt, confirm request, confirm, button press, resume, stop, refusal "
       "and fault (events.jsonl has them all). A time seeks the overlay video and zooms the "
       "charts there; a thumbnail opens the overlay of that frame.</p>";
  eventFilters(o, events);
  o << "<table class='events' id='events'><thead><tr><th>time</th><th>frame</th><th>kind</th>"
       "<th>what</th><th>overlay</th></tr></thead><tbody>";
  for (const ReportEvent& e : events) eventRow(o, e);
  o << "</tbody></table>";
}

/// JSON inside <script>: "</" would end the element early.
std::string scriptSafe(std::string s) {
  for (size_t k = s.find("</"); k != std::string::npos; k = s.find("</", k + 3))
    s.replace(k, 2, "<\\/");
  return s;
}

void head(std::ostream& o, const RunSummary& s) {
  o << "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
       "<meta name='viewport' content='width=device-width, initial-scale=1'>"
       "<title>cellguard: "
    << escapeHtml(s.name) << "</title><style>" << reportAsset("uPlot.min.css") << "\n"
    << reportAsset("report.css") << "</style></head><body>";
}

void scripts(std::ostream& o, const nlohmann::json& data) {
  o << "<script>" << reportAsset("uPlot.iife.min.js") << "</script><script>"
    << reportAsset("charts.js")
    << "</script><script>window.CELLGUARD_REPORT = " << scriptSafe(data.dump())
    << ";</script><script>" << reportAsset("report.js") << "</script>";
}

}  // namespace

const char* reportGroup(EventKind kind) {
  switch (kind) {
    case EventKind::kHalt:
      return "halt";
    case EventKind::kConfirmRequest:
    case EventKind::kConfirm:
      return "confirm";
    case EventKind::kButton:
      return "press";
    case EventKind::kFault:
      return "fault";
    default:
      return "other";
  }
}

double frameTime(const std::vector<FrameRecord>& r, std::uint64_t frame, double period) {
  if (r.empty()) return static_cast<double>(frame) * period;
  auto it = std::lower_bound(r.begin(), r.end(), frame,
                             [](const FrameRecord& f, std::uint64_t n) { return f.index < n; });
  if (it == r.end()) --it;
  const double frames = static_cast<double>(frame) - static_cast<double>(it->index);
  return it->timestamp + frames * period;
}

void writeReport(const std::filesystem::path& path, const RunSummary& s,
                 const std::vector<FrameRecord>& r, const std::vector<ReportEvent>& events,
                 const ReportContext& c) {
  const FrameTime time_of = [&](std::uint64_t f) { return frameTime(r, f, c.period); };
  const Verdict verdict = verdictOf(s, time_of);
  std::ostringstream o;
  head(o, s);
  o << "<h1>cellguard run: " << escapeHtml(s.name) << "</h1><p class='subtitle'>cell <b>"
    << escapeHtml(c.cell) << "</b>, source <code>"
    << escapeHtml(std::filesystem::path(c.source).lexically_normal().string()) << "</code></p>"
    << "<section id='summary'><p class='verdict " << verdictClass(verdict.level)
    << "' id='verdict'>" << escapeHtml(verdict.text) << "</p><h2>Key figures</h2>";
  figuresTable(o, keyFigures(s));
  if (s.truth) {
    o << "<h2>Against the truth</h2>";
    figuresTable(o, truthFigures(s, c.period, time_of));
  }
  o << "</section>";
  charts(o, s.latency_ms.has_value(), !c.video.empty());
  video(o, c);
  eventTable(o, events);
  o << "<p class='note'>Files beside this report: events.jsonl, frames.csv, clusters.csv, "
       "summary.json, background.bt, keyframes/ (docs/processing.md).</p>";
  scripts(o, reportData(r, events, c));
  o << "</body></html>\n";
  std::ofstream out(path);
  out << o.str();
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace cellguard::run
