#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "geometry/kinematics.hpp"
#include "geometry/robot_config.hpp"

namespace cellguard::geometry {

/// A segment a-b swept by a sphere of the given radius. Metres, robot frame.
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// A box: pose maps box coordinates (centred, axis-aligned) to the robot frame. Metres.
struct OrientedBox {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

/// The robot's shape at one joint state: the arm's links and gripper as capsules, and the
/// carried object, if any. All in the robot frame.
struct RobotBody {
  std::vector<Capsule> links;         ///< base ... wrist 3, then the gripper
  std::optional<OrientedBox> object;  ///< the carried object

  /// A copy grown by `margin` [m] in every direction (capsule radii and box half extents).
  RobotBody inflated(double margin) const;
  /// Distance [m] from p to the nearest surface of the body, negative inside; +inf if empty.
  double signedDistance(const Eigen::Vector3d& p) const;
  /// The capsule end points: the paper's control points C_r.
  std::vector<Eigen::Vector3d> controlPoints() const;
  /// The 8 corners of the carried object: the paper's C_obj (empty without an object).
  std::vector<Eigen::Vector3d> objectControlPoints() const;
};

/// Builds the robot's body for a joint state from its kinematics and dimensions.
class RobotModel {
 public:
  /// Throws std::invalid_argument for an unknown model or a negative dimension.
  explicit RobotModel(const RobotConfig& config);

  /// Body at q, with `carried` attached at the tool when given.
  RobotBody bodyAt(const JointVector& q, const ObjectConfig* carried = nullptr) const;
  /// T_base_tool at q.
  Eigen::Isometry3d tool(const JointVector& q) const;

  const RobotConfig& config() const { return config_; }
  UrModel model() const { return model_; }
  const UrKinematics& kinematics() const { return kinematics_; }
  /// Radii in effect (config value or the model's default) [m].
  const UrDimensions& dimensions() const { return dims_; }

 private:
  RobotConfig config_;
  UrModel model_;
  UrDimensions dims_;
  UrKinematics kinematics_;
};

}  // namespace cellguard::geometry
