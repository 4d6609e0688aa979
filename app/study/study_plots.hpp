#pragma once

// The study's four charts (total and idle time, sub-tasks, ratios, sensitivity), each drawn
// once on a Canvas so that it comes out as a PNG and as the page's inline SVG alike.

#include <string>
#include <vector>

#include "app/study/study_canvas.hpp"
#include "app/study/study_result.hpp"
#include "app/study/study_summary.hpp"

namespace cellguard::study {

/// One chart: its PNG's file name, its title, and how it is drawn.
struct StudyChart {
  const char* file;   ///< e.g. "total_idle.png"
  const char* title;  ///< the chart's heading (also the SVG's accessible name)
  void (*draw)(Canvas& canvas, const StudySummary& summary, const StudyInfo& info);
};

/// The charts, in the order the page shows them: total_idle.png, subtasks.png, ratios.png,
/// sensitivity.png.
const std::vector<StudyChart>& studyCharts();

/// The chart as PNG bytes (Canvas::kWidth × kHeight); throws std::runtime_error if OpenCV
/// cannot encode it.
std::vector<unsigned char> chartPng(const StudyChart& chart, const StudySummary& summary,
                                    const StudyInfo& info);

/// The chart as an <svg> element that scales to its container.
std::string chartSvg(const StudyChart& chart, const StudySummary& summary, const StudyInfo& info);

}  // namespace cellguard::study
