#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "geometry/kinematics.hpp"

namespace cellguard::geometry {

/// The links of a UR arm, named as in ROS-Industrial's ur_description, base to flange.
enum class UrLink { kBase, kShoulder, kUpperArm, kForearm, kWrist1, kWrist2, kWrist3 };
constexpr size_t kUrLinkCount = 7;

/// A URDF origin: translation `xyz` [m] after the fixed-axis rotation `rpy` [rad] (roll about
/// x, then pitch about y, then yaw about z: R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Isometry3d urdfOrigin(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

/// The link frames of ur_description (the ROS robot description) at joint state q, in the
/// robot base frame (UR's DH base frame, which is ROS's `base_link_inertia`; ROS's `base_link`
/// is it turned by π about z). Index by UrLink: [kBase] is `base_link_inertia` (the identity),
/// [kShoulder] ... [kWrist3] are `shoulder_link` ... `wrist_3_link`, each the frame that joint
/// i turns. Metres, radians.
///
/// Built from the DH table as ur_description's `default_kinematics.yaml` is: joint i's origin
/// in its parent link is Tx(a_{i-1}) Rx(α_{i-1}) Tz(d_i) (a_0 = α_0 = 0), then Rz(q_i). Hence
/// frames[i] = F_i · (Tx(a_i) Rx(α_i))⁻¹ for the DH frames F_i of UrKinematics::linkFrames:
/// the same origin as F_i where a_i = 0, the origin of F_{i-1} for the upper arm and forearm
/// (a_2, a_3 ≠ 0), and frames[kWrist3] = F_6, the flange. Works for every UR model (the DH
/// table decides); tests check it against the UR5's default_kinematics.yaml. No failure modes.
std::array<Eigen::Isometry3d, kUrLinkCount> urLinkFrames(const DhTable& dh, const JointVector& q);

/// Where one link's collision mesh sits: the STL file name (as in ur_description's
/// `meshes/<model>/collision/`) and T_link_mesh, the URDF collision origin of that link.
struct UrMeshPlacement {
  UrLink link = UrLink::kBase;
  std::string file;
  Eigen::Isometry3d T_link_mesh = Eigen::Isometry3d::Identity();
};

/// ur_description's collision-mesh placements of `model`, base to wrist 3, from its
/// `ur.urdf.xacro` with the model's `physical_parameters.yaml` (shoulder_offset, elbow_offset)
/// and `visual_parameters.yaml` (wrist visual offsets). Only the UR5 (CB3) is tabulated (the
/// only model whose meshes were checked, tests/geometry/ur5_mesh_test.cpp); any other model
/// throws std::invalid_argument naming it.
std::vector<UrMeshPlacement> urMeshPlacements(UrModel model);

}  // namespace cellguard::geometry
