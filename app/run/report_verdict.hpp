#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/run/summary.hpp"

namespace cellguard::run {

/// How the report's first line judges a run.
enum class VerdictLevel {
  kSafe,     ///< truth: no intrusion missed and no contact
  kNotSafe,  ///< truth: a missed intrusion or a contact
  kNoTruth,  ///< no truth: the line says what the monitor did
};

struct Verdict {
  VerdictLevel level = VerdictLevel::kNoTruth;
  std::string text;  ///< one plain sentence, e.g. "Safe: 8 of 8 intrusions halted, each ..."
};

/// Maps a frame number to the run's time [s] (for "missed intrusion at 12.3 s").
using FrameTime = std::function<double(std::uint64_t frame)>;

/// The verdict of a run. Against truth the run is safe when no intrusion was missed and (when the
/// truth has 3-D geometry) the person never touched the moving robot; false halts cost time, not
/// safety, and are named in the sentence either way. Without truth the sentence counts halts,
/// time halted, idle share, confirm requests, presses and faults.
Verdict verdictOf(const RunSummary& summary, const FrameTime& time_of);

/// One line of a figures table: what, its value with unit, and what it means.
struct Figure {
  std::string name;
  std::string value;
  std::string meaning;
};

/// The run's key figures (length, frames, halts, time halted, idle, confirm requests, presses,
/// faults, time per frame, live decision latency when present, wall time).
std::vector<Figure> keyFigures(const RunSummary& summary);

/// The truth figures (intrusions, missed, detection delay in frames and ms, false halts, idle,
/// contacts and distance after halts when the truth has 3-D geometry). Empty without truth.
/// `period` is the nominal frame period [s], for the delay in ms.
std::vector<Figure> truthFigures(const RunSummary& summary, double period,
                                 const FrameTime& time_of);

/// "at 12.3 s, 20.1 s and 2 more": the times of up to three frames.
std::string atTimes(const std::vector<std::uint64_t>& frames, const FrameTime& time_of);

}  // namespace cellguard::run
