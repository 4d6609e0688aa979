#pragma once

// study.html: one self-contained page (no network, no other file needed) with the study's
// charts as inline SVG, its tables, and the ratios beside the paper's.

#include <string>

#include "app/study/study_result.hpp"

namespace cellguard::study {

/// The page. It links the PNGs that writeStudy() puts beside it, but shows everything without
/// them. Never throws (beyond std::bad_alloc).
std::string studyHtml(const StudyResult& result);

}  // namespace cellguard::study
