#pragma once

// The Rasteriser's PCL cloud entry point (tests and the benchmark only): the reference path
// "Deprojector, then rasterise the cloud", which the fused per-frame pass
// (Rasteriser::rasterise(frame, ...)) must match bit for bit. Part of cellguard_test_pcl.

#include "perception/depth_frame.hpp"
#include "perception/height_raster.hpp"
#include "perception/self_filter.hpp"
#include "tests/support/deprojector.hpp"

namespace cellguard::perception {

/// Resets and fills `out` from `cloud` (organized, the camera's size), dropping robot points.
/// With the depth frame the cloud came from, also fills `occluded` (else it stays all 0).
/// Only the pixels of rasteriser.rowSpans() are read (Rasteriser::rasterisePoints).
void rasterise(const Rasteriser& rasteriser, const Cloud& cloud, const SelfFilter& filter,
               HeightRaster& out, const DepthFrame* frame = nullptr);

}  // namespace cellguard::perception
