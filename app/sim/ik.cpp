#include "app/sim/ik.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace cellguard::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d& target,
                                      const Eigen::Isometry3d& current) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd aa(target.linear() * current.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

std::optional<geometry::JointVector> solveFrom(const geometry::RobotModel& robot,
                                               const Eigen::Isometry3d& target,
                                               geometry::JointVector q) {
  constexpr double kStep = 1e-6, kDamping = 1e-4;
  for (int iter = 0; iter < 300; ++iter) {
    const Eigen::Matrix<double, 6, 1> e = poseError(target, robot.tool(q));
    if (e.head<3>().norm() < 1e-4 && e.tail<3>().norm() < 1.7e-4) return q;
    Eigen::Matrix<double, 6, 6> J;
    for (int j = 0; j < 6; ++j) {
      geometry::JointVector qp = q;
      qp[static_cast<size_t>(j)] += kStep;
      J.col(j) = poseError(robot.tool(qp), robot.tool(q)) / kStep;
    }
    const Eigen::Matrix<double, 6, 6> A =
        J.transpose() * J + kDamping * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, 6, 1> dq = A.ldlt().solve(J.transpose() * e);
    const double scale = std::min(1.0, 0.5 / std::max(dq.cwiseAbs().maxCoeff(), 1e-12));
    for (int j = 0; j < 6; ++j) q[static_cast<size_t>(j)] += scale * dq[j];
  }
  return std::nullopt;
}

}  // namespace

std::optional<geometry::JointVector> solveToolDown(const geometry::RobotModel& robot,
                                                   const Eigen::Vector3d& tool_xyz, double yaw,
                                                   const geometry::JointVector& seed,
                                                   const Eigen::Vector2d& tilt) {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear() = (Eigen::AngleAxisd(tilt.y(), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(tilt.x(), Eigen::Vector3d::UnitX()) *
                     Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  target.translation() = tool_xyz;
  // A far target can trap damped least squares; base rotations of the seed towards it help.
  const double toward =
      std::atan2(tool_xyz.y(), tool_xyz.x()) -
      std::atan2(robot.tool(seed).translation().y(), robot.tool(seed).translation().x());
  for (double turn : {0.0, toward, toward / 2, kPi / 4, -kPi / 4, kPi / 2, -kPi / 2}) {
    geometry::JointVector q = seed;
    q[0] += turn;
    if (auto solved = solveFrom(robot, target, q)) return solved;
  }
  return std::nullopt;
}

}  // namespace cellguard::sim
