#pragma once

// The sensitivity chart (sensitivity.png): the ratios against the robot's speed scale and
// against the danger margin Δω, two panels side by side.

#include "app/study/study_canvas.hpp"
#include "app/study/study_result.hpp"
#include "app/study/study_summary.hpp"

namespace cellguard::study {

/// The chart's title.
constexpr const char* kSensitivityTitle =
    "Sensitivity of the ratios to the robot's speed and the danger margin";

/// Draws the chart: per panel the shared and shared_ideal ratios of total time (solid, discs)
/// and idle time (dashed, squares) at each sweep point, the paper's ranges as shaded bands,
/// the fenced level 1 and the nominal point marked. Missing points are left out.
void drawSensitivity(Canvas& canvas, const StudySummary& summary, const StudyInfo& info);

}  // namespace cellguard::study
