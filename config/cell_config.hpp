#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "config/live_config.hpp"
#include "geometry/camera_config.hpp"
#include "geometry/grid_config.hpp"
#include "geometry/robot_config.hpp"
#include "geometry/zone_config.hpp"
#include "perception/button_config.hpp"
#include "perception/change_detection_config.hpp"
#include "perception/monitor_config.hpp"
#include "perception/separation_config.hpp"

namespace cellguard::config {

/// The workspace raster and the table it lies on.
struct WorkspaceConfig {
  geometry::GridConfig grid;
  double table_height = 0.0;  ///< z of the table surface in the robot frame [m]
  double max_height = 2.0;    ///< points higher than this above the table are ignored [m]
};

/// A virtual button with its label.
struct NamedButton {
  std::string name;  ///< label drawn on the table, unique within the cell
  perception::ButtonConfig button;
};

/// Everything about one cell: the robot, its cameras, the workspace, the zones and the UI.
/// A config that loads is complete and consistent; loading never leaves a half-filled struct.
struct CellConfig {
  std::string name;              ///< cell name, for reports
  std::filesystem::path source;  ///< the file it came from (not a YAML key)
  geometry::RobotConfig robot;
  std::vector<geometry::CameraConfig> cameras;  ///< at least one
  WorkspaceConfig workspace;
  geometry::ZoneConfig zones;
  perception::ChangeDetectionConfig detection;
  std::vector<NamedButton> buttons;
  std::vector<geometry::ObjectConfig> objects;  ///< what the robot handles, by name
  perception::MonitorConfig monitor;            ///< self-filter, fail-safe, background, confirm
  perception::SeparationConfig separation;      ///< zone sizing: timing and stopping data
  LiveConfig live;                              ///< `cellguard monitor`: links and reconnects
};

/// Loads a cell config strictly. `overrides` are "key.path=value" strings applied on top of
/// the file (e.g. "zones.danger_margin=0.75", "cameras.0.rate_hz=15"), each checked like the file.
/// Throws ConfigError ("file: key.path: reason") on a missing file, a YAML syntax error, an
/// unknown or missing key, a wrong type, an out-of-range value or an inconsistent cell.
CellConfig loadCellConfig(const std::filesystem::path& path,
                          const std::vector<std::string>& overrides = {});

/// Parses config text; `file_label` names it in errors, `base_dir` resolves relative paths.
CellConfig parseCellConfig(const std::string& yaml_text, const std::string& file_label,
                           const std::filesystem::path& base_dir = ".",
                           const std::vector<std::string>& overrides = {});

/// The fully resolved config as YAML (defaults filled in, intrinsics inlined), with units as
/// comments. Parsing the output gives the same config.
std::string toYaml(const CellConfig& config);

/// The cell as toYaml writes it (everything resolved and inline), except that camera `camera`
/// takes its intrinsics and its pose from calibration files (`intrinsics_file:`,
/// `extrinsics_file:`, paths as given: relative ones resolve against the folder the YAML is
/// saved in). What the calibration wizard writes.
std::string calibratedCellYaml(const CellConfig& config, size_t camera,
                               const std::string& intrinsics_file,
                               const std::string& extrinsics_file);

/// What the safety monitor needs from the cell: every camera, fused (MonitorSetup::camera is
/// the first, more_cameras the others).
perception::MonitorSetup monitorSetup(const CellConfig& config);
/// The same for camera `camera` (an index into config.cameras) alone, as if it were the cell's
/// only camera (its frames keep DepthFrame::camera = `camera`). Throws std::out_of_range for a
/// camera index that does not exist.
perception::MonitorSetup monitorSetup(const CellConfig& config, size_t camera);

/// The index into config.cameras of the camera named `name`, or -1 when the cell has none.
int cameraIndex(const CellConfig& config, const std::string& name);
/// The cameras' names for a message: 'a', 'b'.
std::string cameraNames(const CellConfig& config);

/// Path of a config shipped with cellguard, e.g. shippedConfig("cells/engine_assembly.yaml").
std::filesystem::path shippedConfig(const std::string& relative);

}  // namespace cellguard::config
