#include "geometry/reach.hpp"

#include <algorithm>
#include <cmath>

namespace cellguard::geometry {

Reach horizontalReach(const RobotConfig& robot, const std::vector<ObjectConfig>& objects) {
  const RobotModel model(robot);
  const UrDimensions& d = model.dimensions();
  const DhTable& dh = d.dh;
  Reach r;
  const double in_plane = std::abs(dh.a[1]) + std::abs(dh.a[2]) + std::abs(dh.d[4]);
  r.arm_full = std::hypot(in_plane, dh.d[3]) + std::abs(dh.d[5]);
  r.arm = robot.max_reach > 0.0 ? std::min(robot.max_reach, r.arm_full) : r.arm_full;
  r.beyond_flange =
      std::max(robot.gripper_length + robot.gripper_radius, d.wrist_radius + d.wrist_overhang);
  const double tcp = robot.T_flange_tool.translation().norm();
  for (const ObjectConfig& o : objects) {
    const double corner = o.size.cwiseAbs().norm() / 2.0;
    r.beyond_flange =
        std::max(r.beyond_flange, tcp + o.T_tool_object.translation().norm() + corner);
  }
  const double upper_arm =
      std::hypot(dh.a[1], d.shoulder_offset) + d.upper_arm_radius + d.joint_overhang;
  r.total = std::max(r.arm + r.beyond_flange, upper_arm);
  return r;
}

const char* diskOutsideGrid(const GridConfig& grid, double radius) {
  const double x1 = grid.origin_x + grid.width * grid.cell_size;
  const double y1 = grid.origin_y + grid.height * grid.cell_size;
  constexpr double kSlack = 1e-9;
  if (grid.origin_x > -radius + kSlack || grid.origin_y > -radius + kSlack) return "origin";
  if (x1 < radius - kSlack) return "width";
  if (y1 < radius - kSlack) return "height";
  return "";
}

}  // namespace cellguard::geometry
