#pragma once

// The PCL reference path of step 1 (tests and the benchmark only; the monitor never builds a
// cloud): an organized pcl::PointCloud from a depth frame. Part of cellguard_test_pcl, so that
// PCL stays out of cellguard_perception.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "geometry/camera.hpp"
#include "perception/depth_frame.hpp"
#include "perception/row_spans.hpp"

namespace cellguard::perception {

/// An organized cloud in the robot frame [m]: one point per pixel, NaN where the depth is invalid.
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/// What step 1 drops and which pixels it writes.
struct DeprojectOptions {
  /// Mixed-pixel gap [m] for flagMixedPixels (mixed_pixels.hpp); 0 keeps every pixel.
  double mixed_pixel_gap = 0.0;
  /// Only these pixels are deprojected (e.g. Rasteriser::rowSpans(): those whose ray can cross
  /// the workspace); the others stay NaN. Empty = every pixel.
  RowSpans spans;
};

/// Step 1: depth image → organized robot-frame cloud, from the camera's precomputed rays
/// (p = origin + z · ray(i)). No allocation after the first frame of a given size.
class Deprojector {
 public:
  /// Copies the rays and the valid range [min_range, max_range] of the camera. Throws
  /// std::invalid_argument when the spans do not fit the image or the gap is negative.
  explicit Deprojector(const geometry::PinholeCamera& camera, DeprojectOptions options = {});

  /// Fills `cloud` (width × height of the camera, is_dense = false). A depth of 0, outside the
  /// camera's valid range, a mixed pixel, or outside the spans gives a NaN point.
  /// Precondition: frame.width/height equal the camera's and depth_mm has width * height values
  /// (Monitor checks this before calling).
  void deproject(const DepthFrame& frame, Cloud& cloud) const;

  int width() const { return width_; }
  int height() const { return height_; }
  const Eigen::Vector3f& origin() const { return origin_; }
  const std::vector<Eigen::Vector3f>& rays() const { return rays_; }
  /// The valid depth range [mm]; a depth outside it (or 0) is no measurement.
  std::uint16_t minMillimetres() const { return min_mm_; }
  std::uint16_t maxMillimetres() const { return max_mm_; }

 private:
  int width_;
  int height_;
  Eigen::Vector3f origin_;
  std::vector<Eigen::Vector3f> rays_;
  void deprojectRow(const std::uint16_t* depth, int v, int first, int last,
                    pcl::PointXYZ* out) const;

  std::uint16_t min_mm_;
  std::uint16_t max_mm_;
  std::uint16_t gap_mm_;
  RowSpans spans_;
  mutable std::vector<std::uint8_t> mixed_;  // one row of flags
};

}  // namespace cellguard::perception
