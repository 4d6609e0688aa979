#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "app/study/operator_model.hpp"
#include "app/study/study_result.hpp"
#include "config/scenario.hpp"
#include "geometry/robot_body.hpp"

namespace cellguard::study {

/// Where things are in the study's engine-assembly cell (robot frame, metres), taken from the
/// shipped engine_assembly scenario's table, engine block, tray and buttons.
struct AssemblyLayout {
  Eigen::Vector2d entrance{0.30, 2.20};     ///< where the operator comes from
  Eigen::Vector2d work{0.30, 1.50};         ///< standing at the engine's far end
  Eigen::Vector2d press{-0.86, 1.72};       ///< in front of ENABLE, GO and CONFIRM
  Eigen::Vector2d wait{0.30, 1.95};         ///< outside the danger zone of the robot at the engine
  Eigen::Vector2d station{0.30, 4.00};      ///< fenced: the dead man's switch, 4 m from the robot
  Eigen::Vector3d tray{-0.10, 1.15, 0.08};  ///< the hand's centre over the parts tray
  Eigen::Vector3d shaft_hands{0.30, 0.73, 0.34};  ///< both hands on the held shaft (Task 4)
  std::array<Eigen::Vector3d, 4> screws;          ///< Task 3's hand targets
  std::array<Eigen::Vector3d, 4> nuts;            ///< Task 5's hand targets
  std::array<std::string, 8> rocker_arms;         ///< the hidden scene boxes of Task 1
};

/// The robot's signals and the operator's, shared by the programs and the operator model.
namespace signal {
inline constexpr const char* kTask1Done = "task1_done";  ///< the operator: the arms are in
inline constexpr const char* kTask2Done = "task2_done";  ///< the robot: frame down, at standby
inline constexpr const char* kTask3Done = "task3_done";  ///< the operator: the screws are in
inline constexpr const char* kShaftHeld = "shaft_held";  ///< the robot holds the shaft in place
inline constexpr const char* kShaftPositioned = "shaft_positioned";  ///< the operator
inline constexpr const char* kShaftReleased = "shaft_released";      ///< the robot let go
inline constexpr const char* kTask4Done = "task4_done";  ///< the robot is back at standby
}  // namespace signal

/// One run's cell: the mode, the robot's speed as a share of the cell's speed limit, and Δω.
struct RunSpec {
  Mode mode = Mode::kShared;
  int seed = 1;
  std::string variant = "nominal";
  double speed_scale = 1.0;     ///< the program is timed for speed_scale × max_tool_speed
  double danger_margin = 0.0;   ///< Δω [m]; 0 = the cell's
  double max_duration = 400.0;  ///< [s] a run that has not finished by then failed
};

/// The study's scenario for one run: the shipped engine_assembly scenario's cell and scene (the
/// cell's Δω replaced when the spec gives one), eight hidden rocker arms on the engine block,
/// the mode's robot program (below) and a person at the entrance with no actions (the operator
/// model adds them as the run goes). Throws config::ConfigError when the shipped files are
/// missing or a pose is out of the arm's reach.
///
/// The robot program: shared modes fetch the motor frame during Task 1 and the shaft during
/// Task 3 and wait with it at standby (`wait` on the operator's signals), hold the shaft over the
/// engine until the operator has positioned it, then let go and go back; fenced runs the same
/// moves without fetching ahead, and sets the shaft down for the operator to position by hand.
/// Every segment is timed (trapezoidal, 25 % ramps) so that no control point of the arm or
/// corner of its load exceeds speed_scale × the cell's `separation.max_tool_speed`.
config::ScenarioConfig studyScenario(const RunSpec& spec, AssemblyLayout& layout);

/// The segment time [s] for a joint move from `from` to `to` so that no point of `body_points`
/// (control points and load corners, as a function of q) moves faster than `speed_limit` [m/s]
/// under trapezoidal timing with `accel_fraction` ramps; at least 0.3 s.
double segmentTime(const geometry::RobotModel& model, const geometry::JointVector& from,
                   const geometry::JointVector& to, const geometry::ObjectConfig* carried,
                   double speed_limit, double accel_fraction);

}  // namespace cellguard::study
