#pragma once

#include <string>
#include <vector>

#include "geometry/camera_config.hpp"
#include "geometry/grid_config.hpp"
#include "geometry/robot_config.hpp"
#include "geometry/zone_config.hpp"
#include "perception/button_config.hpp"
#include "perception/change_detection_config.hpp"
#include "perception/separation_config.hpp"

namespace cellguard::perception {

/// How points of the robot are told from everything else (no ghosts of the robot, even with timing
/// skew). A point is the robot when it lies inside the body (links, gripper, carried object) grown
/// by
///   padding = base_padding + max_body_speed * max_joint_skew,
/// i.e. the sensor's noise plus the farthest the body can travel while the joint reading used for
/// the hull is older than the frame (FailSafeConfig::max_joint_skew caps that age).
struct SelfFilterConfig {
  double base_padding = 0.02;   ///< depth noise and calibration error at the robot's surface [m]
  double max_body_speed = 1.0;  ///< fastest any body point moves: the controller's safety-rated
                                ///< tool/elbow speed limit [m/s]
};

/// How the depth image is cleaned before anything looks at it (step 1).
struct DepthFilterConfig {
  double mixed_pixel_gap = 0.02;  ///< a pixel lying more than this [m] from both the nearest and
                                  ///< the farthest depth within 2 pixels along its row or column
                                  ///< is a mixed pixel at a depth edge and dropped; 0 = keep all
};

/// The fail-safe rules (docs/monitor.md). Each one halts the robot (camera moved: FAULT).
struct FailSafeConfig {
  double watchdog_periods = 2.0;    ///< no frame for this many frame periods → HALT [periods]
  int frozen_frames = 3;            ///< identical content or non-increasing timestamp this many
                                    ///< frames in a row → HALT [frames]
  double max_joint_skew = 0.02;     ///< joint reading older than the frame by more → HALT [s]
  double joint_period = 0.008;      ///< the controller's joint-state period (UR RTDE: 125 Hz) [s]
  double max_joint_gap = 3.0;       ///< two readings further apart than this many periods are
                                    ///< not interpolated across: stale joints → HALT [periods]
  double invalid_share = 0.05;      ///< share of the Z_d cells seen while learning that have no
                                    ///< valid depth now (not robot-hidden): "blind" (0, 1]
  int invalid_frames = 3;           ///< blind this many frames in a row → HALT [frames]
  double camera_moved_share = 0.5;  ///< share of the seen static scene (outside Z_r) changed at
                                    ///< once that means the camera moved (0, 1]
  int camera_moved_frames = 3;      ///< for this many frames in a row → FAULT [frames]
};

/// The start-up background (docs/monitor.md, "Background model").
struct BackgroundConfig {
  int frames = 30;               ///< frames of the empty cell, robot at rest, to build from
  double min_valid_share = 0.5;  ///< a cell needs valid depth in this share of them, (0, 1];
                                 ///< cells seen less often (under the resting robot, out of view)
                                 ///< are modelled as the table surface
};

/// When a change in the human zone may be offered for CONFIRM (paper, section 3.4).
struct ConfirmConfig {
  double still_time = 2.0;         ///< a region must have stayed put this long [s]
  double still_tolerance = 0.02;   ///< "put": each cell's height stays within this [m]
  double release_settle = 1.0;     ///< where an object was set down or picked up stays in Z_r
                                   ///< this long, so that the model takes what is there now [s]
  double max_object_height = 0.4;  ///< a region reaching higher above the table is no object
                                   ///< put down (an arm, a body) and is never offered [m]
};

/// Everything the monitor itself adds to the cell description (the `monitor:` config section).
struct MonitorConfig {
  DepthFilterConfig depth;
  SelfFilterConfig self_filter;
  FailSafeConfig fail_safe;
  BackgroundConfig background;
  ConfirmConfig confirm;
};

/// A virtual button with its label, as the monitor sees it.
struct NamedButtonConfig {
  std::string name;
  ButtonConfig button;
};

/// The cell as the monitor needs it; config::monitorSetup() fills it from a CellConfig.
struct MonitorSetup {
  geometry::CameraConfig camera;  ///< the first camera; its rate sets the frame period
  int camera_index = 0;           ///< its index among the cell's cameras (DepthFrame::camera)
  /// Further cameras watching the same workspace, DepthFrame::camera camera_index + 1, + 2, ...:
  /// the monitor fuses their frames into one height raster (docs/monitor.md, "Several cameras").
  std::vector<geometry::CameraConfig> more_cameras;
  /// The robot stops when this monitor says so (live, closed loop): then HALT and WAIT_CONFIRM
  /// mean it stands, and nothing in Z_r is its doing. False only to replay a recording whose
  /// robot obeyed no monitor (open loop): its joints alone say whether it works.
  bool robot_obeys = true;
  geometry::GridConfig grid;
  double table_height = 0.0;  ///< z of the table surface, robot frame [m]
  double max_height = 2.0;    ///< points higher above the table are ignored [m]
  geometry::RobotConfig robot;
  std::vector<geometry::ObjectConfig> objects;  ///< what RobotState::carried_object may name
  geometry::ZoneConfig zones;
  ChangeDetectionConfig detection;
  std::vector<NamedButtonConfig> buttons;
  MonitorConfig monitor;
  SeparationConfig separation;
};

/// Points this far below the table surface are dropped as sensor artefacts [m]. Anything less
/// deep is kept, so the floor around the table (where the operator stands) is modelled like any
/// other surface, and a table that reads lower than it is (a camera that moved) is a change.
constexpr double kBelowTableMargin = 1.5;

/// A reading this far below the table plane, in a cell whose surface stands at the table plane
/// or above, was seen under that surface [m]: a camera looking from the side sees the floor
/// under the table's top past its edge. It is no view of the cell's surface and counts as
/// unseen. Far more than a table that reads low (a camera that moved a few centimetres, which
/// the table check must see as a change) and far less than a table's height above the floor.
constexpr double kUnderSurfaceDepth = 0.25;

/// Self-filter padding [m] for a config (formula above).
inline double selfFilterPadding(const SelfFilterConfig& s, const FailSafeConfig& f) {
  return s.base_padding + s.max_body_speed * f.max_joint_skew;
}

}  // namespace cellguard::perception
