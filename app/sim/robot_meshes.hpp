#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "app/sim/scene.hpp"
#include "geometry/kinematics.hpp"
#include "geometry/ur_link_frames.hpp"

namespace cellguard::sim {

/// A UR arm drawn from its real collision meshes (ur_description's binary STLs) instead of
/// capsules: each link's mesh posed by geometry::urLinkFrames and urMeshPlacements. Only the
/// arm: the gripper and the carried object are drawn by the simulator as before.
class RobotMeshes {
 public:
  /// Loads base.stl, shoulder.stl, upperarm.stl, forearm.stl, wrist1.stl, wrist2.stl and
  /// wrist3.stl (metres) from `dir`, or from `dir/collision` when `dir` holds none of them (the
  /// layout of ur_description's meshes/<model>/ folder). Throws std::runtime_error naming the
  /// folder and the first missing or unreadable file, and std::invalid_argument for a model
  /// without tabulated placements (all but the UR5).
  RobotMeshes(const std::filesystem::path& dir, geometry::UrModel model,
              const geometry::DhTable& dh);

  /// Adds every link's mesh at joint state q [rad] to `scene` as part of object `id`, in the
  /// robot frame.
  void draw(Scene& scene, std::uint16_t id, const geometry::JointVector& q) const;

  /// The folder the meshes were read from.
  const std::filesystem::path& folder() const { return folder_; }
  /// Triangles of all links together.
  size_t triangleCount() const;

 private:
  std::filesystem::path folder_;
  geometry::DhTable dh_;
  std::vector<geometry::UrMeshPlacement> placements_;
  std::vector<TriangleMesh> meshes_;  ///< per placement, in the link's mesh frame
};

}  // namespace cellguard::sim
