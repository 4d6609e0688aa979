#pragma once

// Registration of the benchmarks (after the frames are rendered, so that iteration counts can
// follow the frame sets).

namespace cellguard::bench {

/// cellguard's per-frame path on each frame set, at 1/4 and 1/2 resolution, with 1, 2 and 4
/// cameras, and steps 1 and 2+3 alone.
void registerMonitorBenchmarks();
/// The PCL and OctoMap baselines on the same frames.
void registerBaselineBenchmarks();

}  // namespace cellguard::bench
