#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "app/sim/renderer.hpp"
#include "app/sim/scene.hpp"
#include "geometry/camera.hpp"

namespace cellguard::sim {

/// A projector in the simulated cell (a calibration scenario's, config::trueProjector): the image
/// it shows lights the scene, and the depth camera's amplitude (IR) image sees that light on the
/// surfaces it falls on, the way the projector calibration needs (the camera sees the projected
/// pattern on the printed board's plate). An undistorted pinhole; shadows from a depth map
/// rendered from the projector at a quarter of its resolution each lit frame; Lambertian
/// surfaces: the light is gain × shown/255 × cos(incidence) / distance².
class ProjectorLight {
 public:
  /// `config`: the projector's intrinsics (its image size) and pose (T_robot_camera is
  /// T_robot_projector); `gain` the amplitude of white on albedo 1 facing it at 1 m.
  ProjectorLight(const geometry::CameraConfig& config, double gain);
  ~ProjectorLight();

  /// What the projector shows from now on: `pixels` 8-bit grey, row-major, width × height of the
  /// projector. Throws std::invalid_argument for another size.
  void show(int width, int height, std::vector<std::uint8_t> pixels);
  /// True while the shown image has a lit pixel (a black image lights nothing).
  bool lit() const { return lit_; }

  /// Renders the shadow map for the scene as it is now; call once per frame before light().
  void prepare(const Scene& scene);
  /// Irradiance factor at camera pixel `i` of `render` (robot-frame rays of `camera`): the
  /// shown image averaged over the pixel's footprint in the projector, × gain × cos / d²; 0 in
  /// shadow, outside the image or where nothing is hit. Multiply by the surface's albedo.
  double light(const RenderImage& render, const geometry::PinholeCamera& camera, size_t i) const;

  const geometry::CameraConfig& config() const { return config_; }

 private:
  /// Projector pixel of a robot-frame point; false behind the projector.
  bool toPixel(const Eigen::Vector3d& p, Eigen::Vector2d& px) const;
  bool unshadowed(const Eigen::Vector3d& p) const;
  double shownAt(const Eigen::Vector2d& px) const;

  geometry::CameraConfig config_;
  double gain_;
  Eigen::Isometry3d T_projector_robot_;
  std::vector<std::uint8_t> image_;
  bool lit_ = false;
  std::unique_ptr<geometry::PinholeCamera> shadow_camera_;
  std::unique_ptr<Renderer> shadow_renderer_;
  RenderImage shadow_;
};

}  // namespace cellguard::sim
