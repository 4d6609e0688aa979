#pragma once

// A table slab and a robot's capsules rendered exactly (no noise) as a camera's depth image, for
// the calibration checks' tests. Needs cellguard_sim.

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "app/sim/renderer.hpp"
#include "app/sim/scene.hpp"
#include "geometry/camera.hpp"
#include "geometry/robot_body.hpp"

namespace cellguard::test {

/// Depth [mm, 0 = no hit] of a box `table_size` [m] centred at `table_center` (robot frame) and
/// the body's links, seen by `camera`.
inline std::vector<std::uint16_t> exactDepth(const geometry::CameraConfig& camera,
                                             const geometry::RobotBody& body,
                                             const Eigen::Vector3d& table_center,
                                             const Eigen::Vector3d& table_size) {
  sim::Scene scene;
  const auto table = scene.addObject("table", sim::ObjectKind::kBackground, sim::Material::kMatte);
  scene.addBox(table,
               sim::makeBox(Eigen::Isometry3d(Eigen::Translation3d(table_center)), table_size));
  const auto robot = scene.addObject("robot", sim::ObjectKind::kRobot, sim::Material::kMatte);
  for (const auto& c : body.links) scene.addCapsule(robot, c);
  const geometry::PinholeCamera pinhole(camera);
  sim::RenderImage img;
  sim::Renderer(pinhole).render(scene, img);
  std::vector<std::uint16_t> mm(img.depth.size());
  for (size_t i = 0; i < mm.size(); ++i)
    mm[i] = static_cast<std::uint16_t>(std::lround(img.depth[i] * 1000.0f));
  return mm;
}

}  // namespace cellguard::test
