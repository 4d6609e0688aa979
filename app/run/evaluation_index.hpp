#pragma once

#include <filesystem>

#include "app/run/evaluation_table.hpp"

namespace cellguard::run {

/// Writes `cellguard evaluate`'s index.html into the output folder: one line that says whether
/// every scenario was safe, then a table of the scenarios (each linked to its run's
/// `<scenario>/report.html`, relative to the index) with its mode, verdict sentence
/// (verdictOf()), intrusions, missed, false halts, contacts, idle share and time per frame.
/// Self-contained like the reports (styles embedded, no scripts, no network). Throws
/// std::runtime_error naming the file when it cannot write it.
void writeEvaluationIndex(const std::filesystem::path& path,
                          const std::vector<EvaluationRow>& rows);

}  // namespace cellguard::run
