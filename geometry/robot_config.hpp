#pragma once

// The robot's and its objects' configuration, plain data (cellguard_config_types):
// geometry/robot_body.hpp holds the body and model built from them.

#include <Eigen/Geometry>
#include <string>

namespace cellguard::geometry {

/// The arm, its gripper and what they look like, for hulls and zones.
struct RobotConfig {
  std::string model = "ur5";  ///< one of urModelNames()
  /// Capsule radii [m]; a value <= 0 means "the model's published default" (dimensionsOf()).
  double base_radius = 0.0;
  double upper_arm_radius = 0.0;
  double forearm_radius = 0.0;
  double wrist_radius = 0.0;
  /// Gripper: a capsule from the flange along the flange's z axis.
  double gripper_length = 0.15;  ///< flange to fingertips [m]
  double gripper_radius = 0.05;  ///< [m]
  /// Tool centre point in the flange frame: T_flange_tool [m]. Grasp poses are relative to it.
  Eigen::Isometry3d T_flange_tool = Eigen::Isometry3d::Identity();
  /// Fastest joint speed [rad/s]; <= 0 means the model's default. Used to size timing padding.
  double max_joint_speed = 0.0;
  /// Farthest horizontal distance of the tool flange from the base axis that the controller's
  /// safety configuration enforces (safety planes, joint position limits) [m]; <= 0 means the
  /// arm's full reach from its DH table. Only sizes the reachable zone (geometry/reach.hpp).
  double max_reach = 0.0;
};

/// An object the robot handles: a box held at a grasp pose.
struct ObjectConfig {
  std::string name;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box edge lengths x, y, z [m]
  double mass = 0.0;                               ///< [kg], for reports
  /// Object centre in the tool frame while grasped: T_tool_object [m].
  Eigen::Isometry3d T_tool_object = Eigen::Isometry3d::Identity();
};

}  // namespace cellguard::geometry
