#pragma once

#include <string_view>

namespace cellguard::ui::web {

/// The dashboard's files (app/ui/web/page, the report's charts.js and the vendored uPlot),
/// embedded at build time by app/report/embed.cmake; found by file name ("dashboard.js").
/// Empty when there is no such file.
std::string_view webAsset(std::string_view name);

}  // namespace cellguard::ui::web
