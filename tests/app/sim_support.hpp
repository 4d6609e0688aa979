#pragma once

#include <Eigen/Geometry>
#include <string>

#include "config/cell_config.hpp"
#include "config/scenario.hpp"
#include "tests/support/data.hpp"

namespace cellguard::test {

/// The reference cell shipped with cellguard.
inline config::CellConfig referenceCell() {
  return config::loadCellConfig(config::shippedConfig("cells/engine_assembly.yaml"));
}

/// A shipped scenario, e.g. scenario("buttons").
inline config::ScenarioConfig scenario(const std::string& name) {
  return config::loadScenario(sourcePath("datasets/scenarios/" + name + ".yaml"));
}

/// A second camera for `cell`, a copy of its first one named `name` at `position` [m] (robot
/// frame) looking at `target` [m], its image x axis horizontal.
inline geometry::CameraConfig lookingAt(const config::CellConfig& cell, const std::string& name,
                                        const Eigen::Vector3d& position,
                                        const Eigen::Vector3d& target) {
  geometry::CameraConfig c = cell.cameras.front();
  c.name = name;
  const Eigen::Vector3d z = (target - position).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Matrix3d R;
  R << x, z.cross(x), z;
  c.T_robot_camera = Eigen::Isometry3d::Identity();
  c.T_robot_camera.linear() = R;
  c.T_robot_camera.translation() = position;
  return c;
}

/// A shipped scenario whose cell gets a second camera "side" at (0.9, 1.2, 2.2) looking at the
/// table centre (0, 0.4, 0).
inline config::ScenarioConfig twoCameraScenario(const std::string& name) {
  config::ScenarioConfig s = scenario(name);
  s.cell.cameras.push_back(lookingAt(s.cell, "side", {0.9, 1.2, 2.2}, {0.0, 0.4, 0.0}));
  return s;
}

}  // namespace cellguard::test
