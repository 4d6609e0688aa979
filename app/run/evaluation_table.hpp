#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/run/summary.hpp"

namespace cellguard::run {

/// One scenario's line of the evaluation table.
struct EvaluationRow {
  std::string scenario;
  std::string mode;  ///< closed_loop or open_loop
  RunSummary summary;
};

/// The table as Markdown: scenario, mode, frames, intrusions, missed, median/max detection
/// delay [frames], false halts, false halts/min, contacts (onsets of the person touching the
/// moving robot), the smallest 3-D person–robot distance after a HALT [m] ("-" without a HALT or
/// 3-D truth, "none" when nobody was in the cell after any HALT), idle fraction, timing
/// median/p99 [ms].
std::string markdownTable(const std::vector<EvaluationRow>& rows);

/// evaluation.json: {"scenarios": [{"scenario", "mode", "summary": summary.json}, ...]}.
nlohmann::json evaluationJson(const std::vector<EvaluationRow>& rows);

}  // namespace cellguard::run
