#pragma once

// The study's tables as rows of text, so that the Markdown summary (studyTable()) and the HTML
// page show the same cells.

#include <cstddef>
#include <string>
#include <vector>

#include "app/study/study_result.hpp"
#include "app/study/study_summary.hpp"

namespace cellguard::study {

/// One table: a heading, the column headers (with units) and the rows.
struct TextTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

/// The times, sub-tasks, events, ratios (beside the paper's ranges) and the two sweeps, in
/// that order (the ratios at kRatiosTable). Undefined numbers are "–".
constexpr size_t kRatiosTable = 3;
std::vector<TextTable> studyTables(const StudySummary& summary, const StudyInfo& info);

/// One line about the study's settings: seeds, cell, version, computing time.
std::string studyLine(const StudyInfo& info);

}  // namespace cellguard::study
