// Step 1's Deprojector and its options (mixed-pixel gap, row spans), on the shipped camera.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "perception/mixed_pixels.hpp"
#include "tests/perception/monitor_fixture.hpp"
#include "tests/support/deprojector.hpp"

namespace cellguard::perception {
namespace {

// The Deprojector with a mixed-pixel gap: exactly the pixels flagMixedPixels flags come out NaN,
// every other pixel equals the unfiltered output; with row spans, pixels outside the spans are
// NaN in both overloads (also when the caller's cloud held finite points before), pixels inside
// equal the full deprojection.
class DeprojectorOptions : public ::testing::Test {
 protected:
  MonitorSetup setup = test::engineSetup();
  geometry::PinholeCamera camera{setup.camera};

  /// A table at 2500 mm with a raised block at 2000 mm whose left and top edges have a one-pixel
  /// in-between ring at 2250 mm, and a dropout pixel.
  DepthFrame frame(std::uint16_t table = 2500) const {
    DepthFrame f;
    f.width = camera.width();
    f.height = camera.height();
    f.depth_mm.assign(static_cast<size_t>(f.width * f.height), table);
    for (int v = 100; v < 200; ++v)
      for (int u = 150; u < 300; ++u) f.depth_mm[static_cast<size_t>(v * f.width + u)] = 2000;
    for (int v = 99; v < 200; ++v) f.depth_mm[static_cast<size_t>(v * f.width + 149)] = 2250;
    for (int u = 149; u < 300; ++u) f.depth_mm[static_cast<size_t>(99 * f.width + u)] = 2250;
    f.depth_mm[static_cast<size_t>(300 * f.width + 40)] = 0;
    return f;
  }
};

bool sameOrBothNaN(const pcl::PointXYZ& a, const pcl::PointXYZ& b) {
  auto eq = [](float x, float y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  return eq(a.x, b.x) && eq(a.y, b.y) && eq(a.z, b.z);
}

TEST_F(DeprojectorOptions, MixedPixelsComeOutNaNAndEverythingElseIsUnchanged) {
  const DepthFrame f = frame();
  Cloud plain, filtered;
  Deprojector(camera).deproject(f, plain);
  Deprojector(camera, {0.02, {}}).deproject(f, filtered);
  std::vector<std::uint8_t> flags(f.depth_mm.size());
  for (int v = 0; v < f.height; ++v) {
    flagMixedPixels(f.depth_mm.data(), f.width, f.height, v, 20,
                    flags.data() + static_cast<size_t>(v) * static_cast<size_t>(f.width));
  }
  int mixed = 0;
  for (size_t i = 0; i < flags.size(); ++i) {
    if (flags[i]) {
      ++mixed;
      EXPECT_TRUE(std::isnan(filtered.points[i].z)) << "pixel " << i;
      EXPECT_FALSE(std::isnan(plain.points[i].z)) << "pixel " << i;
    } else {
      ASSERT_TRUE(sameOrBothNaN(filtered.points[i], plain.points[i])) << "pixel " << i;
    }
  }
  // The in-between ring: column 149 beside the block (v 100-199) and row 99 above it (u
  // 150-299); its corner pixel has only 2250s and 2500s around it.
  EXPECT_EQ(mixed, 100 + 150);
  for (int v = 100; v < 200; ++v) EXPECT_TRUE(flags[static_cast<size_t>(v * f.width + 149)]);
  // Fg and bg at the edge survive.
  EXPECT_FALSE(std::isnan(filtered.at(150, 150).z));
  EXPECT_FALSE(std::isnan(filtered.at(148, 150).z));
}

TEST_F(DeprojectorOptions, PixelsOutsideTheSpansAreNaN) {
  RowSpans spans(static_cast<size_t>(camera.height()));
  for (int v = 0; v < camera.height(); ++v) {
    spans[static_cast<size_t>(v)] = v % 7 == 3 ? std::pair{0, -1}  // some rows: no pixel
                                               : std::pair{(v * 3) % 200, 250 + (v * 5) % 262};
  }
  auto inside = [&](int u, int v) {
    const auto [a, b] = spans[static_cast<size_t>(v)];
    return u >= a && u <= b;
  };
  const DepthFrame f1 = frame(2500), f2 = frame(2600);
  for (const double gap : {0.0, 0.02}) {
    Cloud full;
    Deprojector(camera, {gap, {}}).deproject(f2, full);
    // Caller's cloud, already the right size and full of finite points.
    Cloud cloud;
    Deprojector(camera).deproject(f1, cloud);
    Deprojector spanned(camera, {gap, spans});
    spanned.deproject(f2, cloud);
    int in = 0;
    for (int v = 0; v < camera.height(); ++v) {
      for (int u = 0; u < camera.width(); ++u) {
        const size_t i = static_cast<size_t>(v * camera.width() + u);
        if (inside(u, v)) {
          ++in;
          ASSERT_TRUE(sameOrBothNaN(cloud.points[i], full.points[i])) << u << "," << v;
        } else {
          ASSERT_TRUE(std::isnan(cloud.points[i].x) && std::isnan(cloud.points[i].z))
              << u << "," << v << " gap " << gap;
        }
      }
    }
    EXPECT_GT(in, 50000);
  }
}

TEST_F(DeprojectorOptions, RejectsBadOptions) {
  EXPECT_THROW(Deprojector(camera, {-0.01, {}}), std::invalid_argument);
  EXPECT_THROW(Deprojector(camera, {0.0, RowSpans(3, {0, 10})}), std::invalid_argument);
  RowSpans outside(static_cast<size_t>(camera.height()), {0, camera.width() - 1});
  outside[5] = {0, camera.width()};
  EXPECT_THROW(Deprojector(camera, {0.0, outside}), std::invalid_argument);
  outside[5] = {-1, 10};
  EXPECT_THROW(Deprojector(camera, {0.0, outside}), std::invalid_argument);
  outside[5] = {0, -1};  // an empty row is fine
  EXPECT_NO_THROW(Deprojector(camera, {0.0, outside}));
}

}  // namespace
}  // namespace cellguard::perception
