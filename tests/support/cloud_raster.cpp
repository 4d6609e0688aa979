#include "tests/support/cloud_raster.hpp"

#include <type_traits>

namespace cellguard::perception {

// pcl::PointXYZ is data[4] = x, y, z and a padding float (PCL_ADD_POINT4D), so the cloud's points
// read as floats with a stride of four (as PCL's own getMatrixXfMap reads them).
static_assert(std::is_standard_layout_v<pcl::PointXYZ>);
static_assert(sizeof(pcl::PointXYZ) % sizeof(float) == 0);

void rasterise(const Rasteriser& rasteriser, const Cloud& cloud, const SelfFilter& filter,
               HeightRaster& out, const DepthFrame* frame) {
  const float* xyz = cloud.points.empty() ? nullptr : cloud.points.front().data;
  rasteriser.rasterisePoints(xyz, sizeof(pcl::PointXYZ) / sizeof(float), filter, out, frame);
}

}  // namespace cellguard::perception
