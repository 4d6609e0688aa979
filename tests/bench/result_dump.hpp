#pragma once

// An optional record of every cellguard result the benchmark produces, for proving that a change
// to the per-frame path leaves its results as they were: with CELLGUARD_BENCH_RESULTS=PATH set,
// cellguard_bench writes one line per Monitor::process call (every field of the FrameResult but
// the step times, and checksums of the monitor's views of the frame). Two runs' files are equal
// exactly when the monitor computed the same things (`cmp a.txt b.txt`).

#include <cstddef>
#include <string>

#include "perception/monitor.hpp"

namespace cellguard::bench {

/// True when CELLGUARD_BENCH_RESULTS names a file to write.
bool resultDumpEnabled();

/// Appends one line for result `r` of call `i` of `pipeline` on `set`, with checksums of
/// `monitor`'s views (zones, heights, robot-hidden, M_h, clusters) after that call.
void dumpResult(const std::string& pipeline, const std::string& set, std::size_t i,
                const perception::FrameResult& r, const perception::Monitor& monitor);

}  // namespace cellguard::bench
