#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "geometry/robot_body.hpp"

namespace cellguard::sim {

/// Joint state that puts the tool centre point at `tool_xyz` [m] with the tool's z axis
/// pointing straight down and the gripper turned by `yaw` [rad] about the vertical. Damped
/// least squares from `seed`, so a chain of waypoints solved from each other stays on one
/// branch. nullopt when it does not converge to 0.1 mm / 0.01° (out of reach).
/// `tilt` [rad] (about the robot's x, then y axis, applied after the yaw) tips the tool away
/// from straight down, as calibration poses need.
std::optional<geometry::JointVector> solveToolDown(const geometry::RobotModel& robot,
                                                   const Eigen::Vector3d& tool_xyz, double yaw,
                                                   const geometry::JointVector& seed,
                                                   const Eigen::Vector2d& tilt = {0.0, 0.0});

}  // namespace cellguard::sim
