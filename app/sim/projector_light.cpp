#include "app/sim/projector_light.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cellguard::sim {
namespace {

constexpr int kShadowScale = 4;       // the shadow map has a quarter of the projector's pixels
constexpr double kShadowBias = 0.01;  // [m] a surface this much behind the map's is still lit

geometry::CameraConfig shadowConfig(const geometry::CameraConfig& c) {
  geometry::CameraConfig s = c;
  auto& k = s.intrinsics;
  k.width = std::max(1, k.width / kShadowScale);
  k.height = std::max(1, k.height / kShadowScale);
  k.fx /= kShadowScale, k.fy /= kShadowScale;
  k.cx = (k.cx + 0.5) / kShadowScale - 0.5;
  k.cy = (k.cy + 0.5) / kShadowScale - 0.5;
  k.distortion = {};
  return s;
}

}  // namespace

ProjectorLight::ProjectorLight(const geometry::CameraConfig& config, double gain)
    : config_(config),
      gain_(gain),
      T_projector_robot_(config.T_robot_camera.inverse()),
      image_(static_cast<size_t>(config.intrinsics.width) * config.intrinsics.height, 0),
      shadow_camera_(std::make_unique<geometry::PinholeCamera>(shadowConfig(config))),
      shadow_renderer_(std::make_unique<Renderer>(*shadow_camera_)) {}

ProjectorLight::~ProjectorLight() = default;

void ProjectorLight::show(int width, int height, std::vector<std::uint8_t> pixels) {
  const auto& k = config_.intrinsics;
  if (width != k.width || height != k.height ||
      pixels.size() != static_cast<size_t>(width) * static_cast<size_t>(height)) {
    throw std::invalid_argument("projector image is " + std::to_string(width) + "x" +
                                std::to_string(height) + ", the projector has " +
                                std::to_string(k.width) + "x" + std::to_string(k.height));
  }
  image_ = std::move(pixels);
  lit_ = std::any_of(image_.begin(), image_.end(), [](std::uint8_t v) { return v > 0; });
}

void ProjectorLight::prepare(const Scene& scene) {
  if (lit_) shadow_renderer_->render(scene, shadow_);
}

bool ProjectorLight::toPixel(const Eigen::Vector3d& p, Eigen::Vector2d& px) const {
  const Eigen::Vector3d q = T_projector_robot_ * p;
  if (q.z() <= 1e-6) return false;
  const auto& k = config_.intrinsics;
  px = {k.fx * q.x() / q.z() + k.cx, k.fy * q.y() / q.z() + k.cy};
  return true;
}

bool ProjectorLight::unshadowed(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d q = T_projector_robot_ * p;
  const auto& k = shadow_camera_->config().intrinsics;
  const double u = k.fx * q.x() / q.z() + k.cx, v = k.fy * q.y() / q.z() + k.cy;
  const int u0 = static_cast<int>(std::floor(u)), v0 = static_cast<int>(std::floor(v));
  // The farthest of the four nearest map samples: a surface at the edge of a shadow is lit.
  double farthest = 0.0;
  for (int dv = 0; dv <= 1; ++dv) {
    for (int du = 0; du <= 1; ++du) {
      const int uu = u0 + du, vv = v0 + dv;
      if (uu < 0 || vv < 0 || uu >= k.width || vv >= k.height) continue;
      const float d = shadow_.depth[static_cast<size_t>(vv) * k.width + uu];
      if (!(d > 0.0f)) return true;
      farthest = std::max(farthest, static_cast<double>(d));
    }
  }
  return farthest == 0.0 || q.z() <= farthest + kShadowBias;
}

double ProjectorLight::shownAt(const Eigen::Vector2d& px) const {
  // Pixel centres at integers (OpenCV's convention, as the calibration's).
  const int u = static_cast<int>(std::floor(px.x() + 0.5));
  const int v = static_cast<int>(std::floor(px.y() + 0.5));
  const auto& k = config_.intrinsics;
  if (u < 0 || v < 0 || u >= k.width || v >= k.height) return 0.0;
  return image_[static_cast<size_t>(v) * k.width + u] / 255.0;
}

double ProjectorLight::light(const RenderImage& render, const geometry::PinholeCamera& camera,
                             size_t i) const {
  if (!lit_ || !(render.depth[i] > 0.0f) || render.id[i] == 0) return 0.0;
  const auto& rays = camera.robotRays();
  const Eigen::Vector3d& o = camera.origin();
  const auto point = [&](size_t j) { return o + double(render.depth[j]) * rays[j].cast<double>(); };
  const Eigen::Vector3d p = point(i);
  Eigen::Vector2d c;
  if (!toPixel(p, c) || !unshadowed(p)) return 0.0;
  const Eigen::Vector3d to_projector = config_.T_robot_camera.translation() - p;
  const double d2 = std::max(to_projector.squaredNorm(), 0.01);
  // The pixel's footprint from its right and lower neighbours on the same surface: the shown
  // image averaged over it (4 x 4 samples), and the surface normal for the incidence.
  const size_t w = static_cast<size_t>(render.width);
  const bool right =
      (i + 1) % w != 0 && render.id[i + 1] == render.id[i] && render.depth[i + 1] > 0;
  const bool down =
      i + w < render.depth.size() && render.id[i + w] == render.id[i] && render.depth[i + w] > 0;
  Eigen::Vector2d cu, cv;
  if (!right || !down) return gain_ * shownAt(c) * render.cos_incidence[i] / d2;
  const Eigen::Vector3d pu = point(i + 1), pv = point(i + w);
  if (!toPixel(pu, cu) || !toPixel(pv, cv))
    return gain_ * shownAt(c) * render.cos_incidence[i] / d2;
  const Eigen::Vector3d n = (pu - p).cross(pv - p);
  const double cos = n.norm() > 0 ? std::abs(n.normalized().dot(to_projector.normalized())) : 0;
  cu -= c, cv -= c;
  double sum = 0.0;
  for (int sy = 0; sy < 4; ++sy)
    for (int sx = 0; sx < 4; ++sx)
      sum += shownAt(c + ((sx + 0.5) / 4.0 - 0.5) * cu + ((sy + 0.5) / 4.0 - 0.5) * cv);
  return gain_ * sum / 16.0 * cos / d2;
}

}  // namespace cellguard::sim
