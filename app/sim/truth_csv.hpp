#pragma once

#include <cstdio>

#include "app/sim/truth.hpp"

namespace cellguard::sim {

/// truth.csv's header line (with its newline), the columns docs/simulator.md lists.
const char* truthCsvHeader();

/// Writes one truth.csv row for `truth`, with `frame` and `timestamp` [s] in place of the
/// truth's own (the live monitor numbers frames over repeated cycles and keeps its own clock).
/// Returns false when the write fails.
bool writeTruthRow(std::FILE* file, const FrameTruth& truth, std::uint64_t frame, double timestamp);

}  // namespace cellguard::sim
