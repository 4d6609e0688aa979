#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "config/cell_config.hpp"
#include "config/scenario.hpp"
#include "geometry/robot_body.hpp"

namespace cellguard::app::coverage {

/// The robot poses a coverage map is computed over, with what the gripper holds at each.
struct CoveragePoses {
  geometry::JointVector rest{};          ///< the rest pose [rad] (the first of `q`)
  std::vector<geometry::JointVector> q;  ///< every pose [rad], rest first
  std::vector<std::string> carried;      ///< per pose: the cell object held, empty: none
  std::string description;               ///< one line for the terminal: where they came from
};

/// Shoulder-pan poses of the default sweep (one every 5° over a full turn, the rest pose's own
/// angle among them).
constexpr int kPanSamples = 72;
/// Poses sampled along a scenario's trajectory, evenly along its joint-space path.
constexpr int kTrajectorySamples = 50;

/// Without a scenario: the rest pose (the scenarios' default start, config::RobotScriptConfig:
/// q = [0, -π/2, π/2, -π/2, -π/2, 0], the arm folded above its base) and kPanSamples poses that
/// turn the shoulder pan (q1) over the full turn UR arms allow, the other joints as at rest.
/// Nothing carried.
CoveragePoses defaultPoses();

/// From a scenario: its robot.start as the rest pose, then kTrajectorySamples poses spread evenly
/// (by the largest joint change) along its trajectory, start to last waypoint, tool waypoints
/// solved as the simulator solves them (sim::resolveTrajectory). The object a waypoint attaches
/// is carried on the segments after it until a waypoint releases it. Throws config::ConfigError
/// like resolveTrajectory (a tool target out of reach).
CoveragePoses scenarioPoses(const config::ScenarioConfig& scenario,
                            const geometry::RobotModel& robot);

/// The bodies of the poses, each with its carried object (looked up by name in `cell.objects`;
/// an unknown name carries nothing).
std::vector<geometry::RobotBody> bodiesOf(const CoveragePoses& poses,
                                          const geometry::RobotModel& robot,
                                          const config::CellConfig& cell);

}  // namespace cellguard::app::coverage
