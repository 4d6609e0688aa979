#pragma once

#include "app/sim/robot_motion.hpp"
#include "config/scenario.hpp"
#include "geometry/robot_body.hpp"

namespace cellguard::sim {

/// The robot script of a scenario as a joint trajectory: tool waypoints solved by inverse
/// kinematics (each from the previous joint target), `speed` turned into a segment duration,
/// and every segment checked against the arm's joint speed limit (`robot` gives both). Throws
/// config::ConfigError naming the scenario file and the waypoint's key
/// (robot.trajectory[i].tool, .speed or .duration) for a target out of reach or a segment too
/// fast for the arm, including the repeat segment from the last waypoint back to the first.
RobotMotionConfig resolveTrajectory(const config::ScenarioConfig& scenario,
                                    const geometry::RobotModel& robot);

}  // namespace cellguard::sim
