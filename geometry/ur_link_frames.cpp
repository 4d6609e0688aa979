#include "geometry/ur_link_frames.hpp"

#include <stdexcept>

namespace cellguard::geometry {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

Eigen::Isometry3d urdfOrigin(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = xyz;
  return t;
}

std::array<Eigen::Isometry3d, kUrLinkCount> urLinkFrames(const DhTable& dh, const JointVector& q) {
  std::array<Eigen::Isometry3d, kUrLinkCount> frames;
  frames[0] = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < 6; ++i) {
    const double a = i > 0 ? dh.a[i - 1] : 0.0;
    const double alpha = i > 0 ? dh.alpha[i - 1] : 0.0;
    frames[i + 1] = frames[i] * Eigen::Translation3d(a, 0.0, 0.0) *
                    Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()) *
                    Eigen::Translation3d(0.0, 0.0, dh.d[i]) *
                    Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ());
  }
  return frames;
}

std::vector<UrMeshPlacement> urMeshPlacements(UrModel model) {
  if (model != UrModel::kUR5) {
    throw std::invalid_argument("no collision-mesh placements for robot model '" + toString(model) +
                                "' (only ur5 is tabulated)");
  }
  // ur_description (ros-industrial/universal_robot): base and shoulder meshes turned by π; the
  // upper arm and forearm meshes lifted by shoulder_offset 0.13585 and elbow_offset 0.0165 m;
  // the wrists by their visual offsets -0.093, -0.095, -0.0818 m.
  const double h = kPi / 2;
  const auto at = [](double z, double roll, double yaw) {
    return urdfOrigin(Eigen::Vector3d(0.0, 0.0, z), Eigen::Vector3d(roll, 0.0, yaw));
  };
  return {
      {UrLink::kBase, "base.stl", at(0.0, 0.0, kPi)},
      {UrLink::kShoulder, "shoulder.stl", at(0.0, 0.0, kPi)},
      {UrLink::kUpperArm, "upperarm.stl", at(0.13585, h, -h)},
      {UrLink::kForearm, "forearm.stl", at(0.0165, h, -h)},
      {UrLink::kWrist1, "wrist1.stl", at(-0.093, h, 0.0)},
      {UrLink::kWrist2, "wrist2.stl", at(-0.095, 0.0, 0.0)},
      {UrLink::kWrist3, "wrist3.stl", at(-0.0818, h, 0.0)},
  };
}

}  // namespace cellguard::geometry
