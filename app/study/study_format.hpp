#pragma once

// Number and text formatting shared by the study's table, page and plots.

#include <string>
#include <vector>

#include "app/study/study_result.hpp"
#include "app/study/study_stats.hpp"
#include "app/study/study_summary.hpp"

namespace cellguard::study {

/// `v` with `digits` decimals; "–" when not finite.
std::string fixed(double v, int digits);
/// "mean ± sd" with `digits` decimals; "–" without data.
std::string meanSd(const Summary& s, int digits);
/// "[low, high]"; "–" when undefined (fewer than two values).
std::string interval(const Summary& s, int digits);
/// "0.76–0.79".
std::string rangeText(const PaperRange& r);
/// One sentence saying what the mode is.
const char* modeDescription(Mode mode);
/// The seeds as "1, 2, 3".
std::string seedList(const std::vector<int>& seeds);

/// A Markdown table with the columns padded to equal width (in code points, so "±" and "Δ"
/// count once).
std::string markdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows);

}  // namespace cellguard::study
