#include "app/sim/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "app/sim/depth_noise.hpp"
#include "geometry/robot_body.hpp"
#include "tests/app/sim_support.hpp"

namespace cellguard::sim {
namespace {

class RendererTest : public ::testing::Test {
 protected:
  RendererTest()
      : cell_(test::referenceCell()), camera_(cell_.cameras.front()), renderer_(camera_) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.0, 0.1, -0.025);
    table_ = scene_.addObject("table", ObjectKind::kBackground, Material::kMatte);
    scene_.addBox(table_, makeBox(pose, Eigen::Vector3d(2.2, 1.3, 0.05)));
  }
  std::vector<std::uint16_t> noisy(const Scene& scene, std::uint64_t seed,
                                   RenderImage* img = nullptr) {
    RenderImage local;
    RenderImage& image = img ? *img : local;
    renderer_.render(scene, image);
    std::mt19937_64 rng(seed);
    std::vector<std::uint16_t> out;
    noise_.apply(image, scene, rng, out);
    return out;
  }
  int index(int u, int v) const { return v * camera_.width() + u; }

  config::CellConfig cell_;
  geometry::PinholeCamera camera_;
  Renderer renderer_;
  DepthNoise noise_{DepthNoiseConfig{}, 0.5, 4.5};
  Scene scene_;
  std::uint16_t table_ = 0;
};

TEST_F(RendererTest, BareTableDepthIsGeometricWithinNoise) {
  RenderImage image;
  const auto depth = noisy(scene_, 3, &image);
  // The camera is 2.5 m above the table looking straight down: depth 2.5 m at the centre.
  const auto p = camera_.project(Eigen::Vector3d(0.0, 0.1, 0.0));
  ASSERT_TRUE(p);
  const int c = index(static_cast<int>(std::lround(p->x())), static_cast<int>(std::lround(p->y())));
  EXPECT_NEAR(image.depth[c], 2.5, 1e-5);
  EXPECT_EQ(image.id[c], table_);
  const double sigma_mm = noise_.axialSigma(2.5, 0.0) * 1000.0;
  int within = 0, total = 0;
  for (int v = 192; v < 232; ++v)
    for (int u = 236; u < 276; ++u, ++total) {
      const int i = index(u, v);
      within += std::abs(depth[i] - image.depth[i] * 1000.0) <= 3 * sigma_mm + 0.5;
    }
  EXPECT_GE(within, 0.99 * total);
}

TEST_F(RendererTest, TableNoiseOver100FramesMatchesModelAndFankhauser) {
  // Fankhauser et al. 2015: σ_z = 1.5 − 0.5·2.5 + 0.3·2.5² = 2.125 mm at 2.5 m, frontal.
  EXPECT_NEAR(noise_.axialSigma(2.5, 0.0), 2.125e-3, 1e-9);
  RenderImage image;
  renderer_.render(scene_, image);
  std::mt19937_64 rng(11);
  std::vector<double> sum(100, 0.0), sum2(100, 0.0);
  std::vector<std::uint16_t> out;
  for (int f = 0; f < 100; ++f) {
    noise_.apply(image, scene_, rng, out);
    for (int k = 0; k < 100; ++k) {
      const double z = out[index(250 + k % 10, 206 + k / 10)];
      sum[k] += z;
      sum2[k] += z * z;
    }
  }
  double mean_sd = 0.0;
  for (int k = 0; k < 100; ++k) mean_sd += std::sqrt(sum2[k] / 100 - std::pow(sum[k] / 100, 2));
  mean_sd /= 100;
  RecordProperty("table_sigma_mm", std::to_string(mean_sd));
  EXPECT_NEAR(mean_sd, 2.125, 0.2 * 2.125);
}

TEST_F(RendererTest, CullingChangesNothing) {
  Scene s = scene_;
  const auto id = s.addObject("things", ObjectKind::kBackground, Material::kMatte);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.4, 0.3, 0.1);
  pose.linear() = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized()).matrix();
  s.addBox(id, makeBox(pose, Eigen::Vector3d(0.3, 0.2, 0.1)));
  s.addCylinder(id, {pose * Eigen::Translation3d(-0.8, -0.5, 0.1), 0.06, 0.2});
  s.addCapsule(id, {Eigen::Vector3d(-0.9, 0.6, 0.2), Eigen::Vector3d(-0.3, -0.4, 0.6), 0.05});
  s.addCapsule(id, {Eigen::Vector3d(0.9, 0.6, 0.2), Eigen::Vector3d(0.9, 0.6, 0.9), 0.07});
  RenderImage a, b;
  renderer_.render(s, a);
  renderer_.renderUnculled(s, b);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.id, b.id);
}

TEST_F(RendererTest, DarkAndSteepSurfacesDropPixels) {
  Scene s = scene_;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(-0.4, 0.1, 0.05);
  const auto dark = s.addObject("dark", ObjectKind::kBackground, Material::kDark);
  s.addBox(dark, makeBox(pose, Eigen::Vector3d(0.3, 0.3, 0.1)));
  // A plate tilted by 80° right under the camera: its face meets the vertical rays at 80°.
  pose.translation() = Eigen::Vector3d(0.05, 0.1, 0.2);
  pose.linear() = Eigen::AngleAxisd(80.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()).matrix();
  const auto steep = s.addObject("steep", ObjectKind::kBackground, Material::kMatte);
  s.addBox(steep, makeBox(pose, Eigen::Vector3d(0.4, 0.3, 0.01)));
  RenderImage image;
  const auto depth = noisy(s, 5, &image);
  std::array<int, 3> hits{}, drops{};
  for (size_t i = 0; i < depth.size(); ++i) {
    const int k = image.id[i] == dark     ? 0
                  : image.id[i] == steep  ? 1
                  : image.id[i] == table_ ? 2
                                          : -1;
    if (k < 0 || (k == 2 && std::abs(image.depth[i] - 2.5) > 0.05)) continue;
    ++hits[k];
    drops[k] += depth[i] == 0;
  }
  ASSERT_GT(hits[0], 500);
  ASSERT_GT(hits[1], 50);
  EXPECT_NEAR(static_cast<double>(drops[0]) / hits[0], DepthNoiseConfig{}.dark_dropout, 0.05);
  EXPECT_GT(static_cast<double>(drops[1]) / hits[1], 0.4);
  EXPECT_LT(static_cast<double>(drops[2]) / hits[2], 0.01);
}

TEST_F(RendererTest, FlyingPixelsOnlyNearDepthEdges) {
  Scene s = scene_;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.2, 0.2, 0.2);
  s.addBox(s.addObject("box", ObjectKind::kBackground, Material::kMatte),
           makeBox(pose, Eigen::Vector3d(0.3, 0.3, 0.4)));
  RenderImage image;
  const auto depth = noisy(s, 9, &image);
  const int w = image.width, h = image.height, band = DepthNoiseConfig{}.flying_band_px;
  int flying = 0;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int i = index(u, v);
      if (depth[i] == 0 || std::abs(depth[i] - image.depth[i] * 1000.0) < 15.0) continue;
      ++flying;
      float lo = 1e9f, hi = 0.0f;
      for (int dv = -band; dv <= band; ++dv)
        for (int du = -band; du <= band; ++du) {
          const int uu = std::clamp(u + du, 0, w - 1), vv = std::clamp(v + dv, 0, h - 1);
          const float z = image.depth[index(uu, vv)];
          if (z > 0) lo = std::min(lo, z), hi = std::max(hi, z);
        }
      EXPECT_GT(hi - lo, DepthNoiseConfig{}.edge_threshold_m) << "pixel " << u << "," << v;
    }
  EXPECT_GT(flying, 50);
}

TEST_F(RendererTest, RobotRendersWhereKinematicsPutIt) {
  const geometry::RobotModel model(cell_.robot);
  const geometry::JointVector q{0.3, -1.2, 1.4, -1.77, -1.57, 0.0};
  Scene s = scene_;
  const auto robot = s.addObject("robot", ObjectKind::kRobot, Material::kMatte);
  for (const auto& c : model.bodyAt(q).links) s.addCapsule(robot, c);
  RenderImage image;
  renderer_.render(s, image);
  const Eigen::Vector3d flange = model.kinematics().flange(q).translation();
  const auto p = camera_.project(flange);
  ASSERT_TRUE(p);
  const int i = index(static_cast<int>(std::lround(p->x())), static_cast<int>(std::lround(p->y())));
  EXPECT_EQ(image.id[i], robot);
  const double flange_depth = 2.5 - flange.z();  // the camera looks straight down from 2.5 m
  EXPECT_LE(image.depth[i], flange_depth + 1e-3);
  // The first surface above the flange is the top of the wrist links stacked over it (UR5: d5
  // 0.095 m plus the wrist capsule radius, well under 0.16 m).
  EXPECT_GE(image.depth[i], flange_depth - 0.16);
}

}  // namespace
}  // namespace cellguard::sim
