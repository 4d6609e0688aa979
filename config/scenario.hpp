#pragma once

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "config/cell_config.hpp"
#include "geometry/kinematics.hpp"

namespace cellguard::config {

/// The table (its top is the robot's mounting surface, workspace.table_height) and the floor.
struct TableConfig {
  std::array<double, 2> center{0.0, 0.1};  ///< robot-frame (x, y) of the table top's centre [m]
  std::array<double, 2> size{2.0, 1.3};    ///< table top edges along x and y [m]
  double thickness = 0.05;                 ///< table top thickness [m]
  double floor_z = -0.75;                  ///< z of the floor in the robot frame [m]
};

/// A static or movable object of the scene: a box, a cylinder or a binary STL mesh.
struct SceneObjectConfig {
  std::string name;
  std::string shape = "box";                               ///< box, cylinder or mesh
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< object centre (mesh origin) [m]
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          ///< box edges [m]
  double radius = 0.0;                                     ///< cylinder radius [m]
  double length = 0.0;                                     ///< cylinder length along its z axis [m]
  std::filesystem::path mesh;      ///< mesh file, resolved against the scenario's folder
  std::string material = "matte";  ///< matte or dark
  bool movable = false;            ///< can be placed or taken by the person (a box only)
  /// A movable box that is not in the scene until the person's `install` action puts it at
  /// `pose` (a small part carried in the hand, e.g. a rocker arm).
  bool hidden = false;
};

/// A robot waypoint: joints, or a tool position with the tool pointing straight down.
struct WaypointConfig {
  bool has_q = false;
  geometry::JointVector q{};                       ///< joint target [rad] (key `q`)
  Eigen::Vector3d tool = Eigen::Vector3d::Zero();  ///< tool centre point target [m] (key `tool`)
  double tool_yaw = 0.0;  ///< rotation of the gripper about the vertical [rad]
  /// [rad] the tool tipped from straight down, about the robot's x then y axis (calibration
  /// poses); {0, 0}: straight down
  std::array<double, 2> tool_tilt{0.0, 0.0};
  double duration = 0.0;  ///< segment time [s]; give this or speed
  double speed = 0.0;     ///< peak joint speed of the segment [rad/s]
  double dwell = 0.0;     ///< wait after arrival [s]
  std::string attach;     ///< cell object grasped on arrival
  bool release = false;   ///< release the carried object on arrival
  std::string signal;     ///< raised on arrival (after attach or release), for a `wait`
  /// After arrival and dwell the arm stays here until this signal is raised (by the person's
  /// script, another waypoint, or a driver such as `cellguard study`)
  std::string wait;
};

/// Where one of the cell's objects lies before the robot picks it up.
struct PlacedObjectConfig {
  std::string name;                                        ///< a cell object
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< object centre [m]
  std::string material = "matte";
};

struct RobotScriptConfig {
  geometry::JointVector start{0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0};  ///< [rad]
  std::vector<WaypointConfig> trajectory;
  bool repeat = false;
  /// [s] full speed to standstill after a stop command; 0 = the cell's stopping time
  /// (separation.robot_stop_time, see sim::chainTiming)
  double stop_time = 0.0;
  double resume_time = 0.5;  ///< [s] standstill to full speed
  std::vector<PlacedObjectConfig> objects;
};

/// One scripted action of the person. Which keys apply depends on `type`: walk (to, speed),
/// reach (hand, to, speed), hold (duration), retract (hand, speed), place (object, to, speed),
/// take (object, speed), press (button, hand, with, duration, speed), leave (to, speed),
/// install (object, hand, duration, speed), signal (signal), wait (signal).
struct PersonActionConfig {
  std::string type;
  double at = 0.0;             ///< earliest start time [s]; the action waits for the previous one
  std::string hand = "right";  ///< left, right or both
  std::array<double, 2> to_xy{0.0, 0.0};         ///< walk / leave / place target (x, y) [m]
  Eigen::Vector3d to = Eigen::Vector3d::Zero();  ///< reach target, the hand's centre [m]
  double speed = 0.0;     ///< walking or hand speed [m/s]; 0 = the default of the action
  double duration = 0.0;  ///< hold time [s]; press: how long the button is held
  std::string object;     ///< place / take: a movable scene object
  std::string button;     ///< press: a cell button
  std::string with;       ///< press: a button pressed at the same time by the other hand
  std::string signal;     ///< signal: the signal raised; wait: the signal waited for
};

struct PersonScriptConfig {
  bool present = false;                   ///< false: nobody in the cell
  std::array<double, 2> start{0.0, 2.5};  ///< standing position (x, y) at t = 0 [m]
  double yaw = -1.5708;  ///< facing direction [rad] (−π/2 faces −y, towards the robot)
  std::string carrying;  ///< a movable object held at t = 0
  std::vector<PersonActionConfig> actions;
};

/// A fault injected into the sensor streams: dropped_frames, frozen_frames, invalid_depth,
/// camera_bump, joints_stop, joint_delay.
struct FaultConfig {
  std::string type;
  double start = 0.0;                        ///< [s]
  double duration = 0.0;                     ///< [s]; camera_bump is permanent
  std::array<double, 4> region{0, 0, 0, 0};  ///< invalid_depth: u0, v0, u1, v1 [px], half-open
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< camera_bump, robot frame [m]
  double rotation_deg = 0.0;  ///< camera_bump, about the camera's x axis [deg]
  double delay = 0.0;         ///< joint_delay: readings show the pose this long ago [s]
  /// Camera faults (dropped_frames, frozen_frames, invalid_depth, camera_bump): the name of the
  /// one cell camera it hits (key `camera`); empty: every camera.
  std::string camera;
};

/// Where the printed board lies in a calibration scenario with the board on the table, and for
/// how long.
struct BoardPlacementConfig {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< the print's centre, robot frame [m]
  double duration = 1.0;                                   ///< [s] it lies there
};

/// A calibration scenario's projector as it really is: a nominal projector calibration (the files
/// `cellguard calibrate projector` writes: intrinsics FILE and its FILE-stem_pose.yaml with
/// T_robot_projector) moved and rescaled by offsets, as the camera is. The simulator lights the
/// scene with what it shows (sim::ProjectorLight).
struct ProjectorTruthConfig {
  bool present = false;
  std::filesystem::path nominal;    ///< key `nominal`, resolved against the scenario's folder
  geometry::Intrinsics intrinsics;  ///< loaded from nominal
  Eigen::Isometry3d T_robot_projector = Eigen::Isometry3d::Identity();  ///< loaded [m]
  Eigen::Vector3d position_offset = Eigen::Vector3d::Zero();            ///< robot frame [m]
  Eigen::Vector3d rotation_offset_deg = Eigen::Vector3d::Zero();        ///< about its own x, y, z
  double fx_scale = 1.0;  ///< true fx = fx_scale × the nominal fx
  double fy_scale = 1.0;
  double cx_shift = 0.0;  ///< [px]
  double cy_shift = 0.0;
  /// Amplitude a full-white projector pixel gives on an albedo-1 surface facing the projector
  /// 1 m away (the IR image's units).
  double gain = 4000.0;
};

/// A calibration scenario: the printed board the camera sees in its IR image, and the truth the
/// calibration must recover (the camera as it really is, against the cell file's nominal one).
struct CalibrationConfig {
  bool present = false;
  /// Key `camera`: the name of the cell camera being calibrated, the one the offsets below move
  /// and whose IR (amplitude) images the simulator renders; empty: the cell's first camera.
  std::string camera;
  int board_cols = 9;             ///< inner corners along the board's x
  int board_rows = 6;             ///< inner corners along y
  double square = 0.04;           ///< [m]
  double margin = 0.03;           ///< white border [m]
  std::string mount = "gripper";  ///< gripper (on the tool, moved by robot.trajectory) or table
  /// mount gripper: the board frame (sim::PrintedBoard: z into the plate) in the tool frame [m].
  Eigen::Isometry3d board_in_tool = Eigen::Isometry3d::Identity();
  std::vector<BoardPlacementConfig> placements;  ///< mount table: one after the other
  Eigen::Vector3d camera_position_offset = Eigen::Vector3d::Zero();      ///< robot frame [m]
  Eigen::Vector3d camera_rotation_offset_deg = Eigen::Vector3d::Zero();  ///< about camera x, y, z
  double fx_scale = 1.0;  ///< true fx = fx_scale × the cell's fx
  double fy_scale = 1.0;
  double cx_shift = 0.0;  ///< true cx = the cell's cx + cx_shift [px]
  double cy_shift = 0.0;
  ProjectorTruthConfig projector;  ///< section `projector:`; absent: no projector in the scene
};

/// A simulation scenario: a cell plus the script of robot and person actions and the faults.
struct ScenarioConfig {
  std::string name;
  std::filesystem::path source;          ///< the scenario file (not a YAML key)
  std::filesystem::path cell_file;       ///< key `cell`, resolved against the scenario's folder
  CellConfig cell;                       ///< the loaded cell
  int seed = 1;                          ///< noise seed, >= 0
  double duration = 60.0;                ///< [s]
  std::string mode = "closed_loop";      ///< closed_loop or open_loop
  double joint_rate_hz = 125.0;          ///< joint-state rate [Hz]
  double detection_capability = 0.0025;  ///< smallest danger-zone overlap that counts [m²]
  TableConfig table;
  std::vector<SceneObjectConfig> objects;
  RobotScriptConfig robot;
  PersonScriptConfig person;
  std::vector<FaultConfig> faults;
  CalibrationConfig calibration;
};

/// The index into the cell's cameras of the calibrated camera (CalibrationConfig::camera; 0
/// without a calibration section or without the key).
int calibratedCamera(const ScenarioConfig& scenario);

/// The camera as it really is in a calibration scenario: the calibrated camera
/// (calibratedCamera) moved by the scenario's offsets (position in the robot frame, then
/// rotation about the camera's own axes) with the true intrinsics. Without a calibration
/// section, the cell's first camera.
geometry::CameraConfig trueCamera(const ScenarioConfig& scenario);

/// The projector as it really is in a calibration scenario with a `projector:` section: the
/// nominal one moved and rescaled like trueCamera (name "projector", no distortion, ranges
/// 0.1-10 m). Throws std::logic_error when the scenario has no projector.
geometry::CameraConfig trueProjector(const ScenarioConfig& scenario);

/// Loads a scenario and its cell strictly. Throws ConfigError ("file: key.path: reason") for a
/// missing file, bad YAML, unknown or missing keys, bad values, keys that do not apply to an
/// action's or fault's type, and names that are not in the cell or the scene.
ScenarioConfig loadScenario(const std::filesystem::path& path);

/// Parses scenario text; `base_dir` resolves the cell and mesh paths.
ScenarioConfig parseScenario(const std::string& yaml_text, const std::string& file_label,
                             const std::filesystem::path& base_dir);

}  // namespace cellguard::config
