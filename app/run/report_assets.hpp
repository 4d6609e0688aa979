#pragma once

#include <string_view>

namespace cellguard::run {

/// The report's web files, embedded into the program at build time from app/report/ (so that
/// report.html is self-contained and opens from disk with no network): "uPlot.iife.min.js",
/// "uPlot.min.css" (app/report/vendor/uplot/, uPlot 1.6.32, MIT), "charts.js", "report.js",
/// "report.css" (app/report/web/). Empty for any other name.
std::string_view reportAsset(std::string_view name);

}  // namespace cellguard::run
