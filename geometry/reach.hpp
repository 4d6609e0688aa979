#pragma once

#include <vector>

#include "geometry/grid.hpp"
#include "geometry/robot_body.hpp"

namespace cellguard::geometry {

/// How far any point of the robot (arm, gripper, carried object) can be horizontally from the
/// base axis, whatever the joint state. All [m].
///
/// The DH chain of a UR arm puts a2, a3 and d5 in the vertical plane through the base axis and
/// the shoulder (their horizontal parts add up to at most |a2| + |a3| + d5), d4 across that plane
/// and d6 in any direction, so the flange stays within
///   arm = sqrt((|a2| + |a3| + d5)² + d4²) + d6
/// of the base axis (RobotConfig::max_reach, when > 0, caps it at what the controller enforces).
/// Beyond the flange reach the gripper (length + radius), the wrist capsule (radius + overhang)
/// and each object at its grasp (|T_flange_tool.t| + |T_tool_object.t| + half the box diagonal);
/// the upper arm's capsule (sqrt(a2² + shoulder_offset²) + radius + overhang) is checked on its
/// own.
struct Reach {
  double arm = 0.0;            ///< flange bound used (full or capped by max_reach)
  double arm_full = 0.0;       ///< the flange bound from the DH table
  double beyond_flange = 0.0;  ///< largest extent past the flange (gripper, wrist, objects)
  double total = 0.0;          ///< the farthest any body point reaches horizontally
};

/// The reach of `robot` with any of `objects` held. Throws std::invalid_argument for an unknown
/// model (as RobotModel does).
Reach horizontalReach(const RobotConfig& robot, const std::vector<ObjectConfig>& objects);

/// The part of the disk of `radius` [m] around the base axis (x = y = 0) that the grid does not
/// hold: returns "" when the grid holds all of it, else which side is short ("origin" for the
/// min x or y side, "width" for max x, "height" for max y).
const char* diskOutsideGrid(const GridConfig& grid, double radius);

}  // namespace cellguard::geometry
