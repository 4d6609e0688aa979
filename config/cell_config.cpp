#include "config/cell_config.hpp"

#include <set>

#include "config/camera_file.hpp"
#include "config/extrinsics_file.hpp"
#include "config/live_describe.hpp"
#include "config/monitor_describe.hpp"
#include "config/separation_check.hpp"
#include "config/yaml_io.hpp"
#include "geometry/kinematics.hpp"

namespace cellguard::config {
namespace {

template <class V>
void describeIntrinsics(V& v, geometry::Intrinsics& k) {
  v.field("width", k.width, betweenInt(1, 100000), "px", true);
  v.field("height", k.height, betweenInt(1, 100000), "px", true);
  v.field("fx", k.fx, greaterThan(0), "px", true);
  v.field("fy", k.fy, greaterThan(0), "px", true);
  v.field("cx", k.cx, {}, "px", true);
  v.field("cy", k.cy, {}, "px", true);
  v.field("distortion", k.distortion, "k1, k2, p1, p2, k3 (OpenCV plumb-bob)");
}

// Intrinsics come inline or from an OpenCV / ROS calibration file next to the cell file; the
// resolved printout always inlines them. A file that names the camera it calibrates (key
// `camera`, as cellguard's calibration writes it) must name this one.
void readCameraIntrinsics(Reader& r, geometry::Intrinsics& k, const std::string& camera) {
  const bool inline_given = r.has("intrinsics");
  if (inline_given == r.has("intrinsics_file"))
    r.error("intrinsics", "give exactly one of 'intrinsics' and 'intrinsics_file'");
  if (inline_given) {
    r.section(
        "intrinsics", [&](Reader& s) { describeIntrinsics(s, k); }, true);
    return;
  }
  std::string file;
  std::array<double, 2> size{0, 0};
  r.field("intrinsics_file", file, nonEmpty(), "", true);
  r.field("image_size", size, "px, needed when the file has no image size");
  std::filesystem::path path = file;
  if (path.is_relative()) path = r.baseDir() / path;
  CameraFile cam = loadCameraFile(path);
  if (!cam.camera.empty() && cam.camera != camera) {
    r.error("intrinsics_file", path.string() + " is the calibration of camera '" + cam.camera +
                                   "', not of this camera '" + camera +
                                   "': a calibration for another camera is refused");
  }
  if (size[0] > 0 && size[1] > 0) {
    cam.intrinsics.width = static_cast<int>(size[0]);
    cam.intrinsics.height = static_cast<int>(size[1]);
  } else if (!cam.has_image_size) {
    r.error("image_size", "the intrinsics file has no image size: add image_size: [w, h]");
  }
  k = cam.intrinsics;
}

// The pose comes inline or from a calibration's extrinsics file (T_robot_camera, as `cellguard
// calibrate extrinsics` writes it) next to the cell file; the resolved printout inlines it.
// A file that names the camera it calibrates must name this one: a calibration for another
// camera is refused.
void readCameraPose(Reader& r, Eigen::Isometry3d& T, const std::string& camera) {
  const bool inline_given = r.has("pose");
  if (inline_given == r.has("extrinsics_file"))
    r.error("pose", "give exactly one of 'pose' and 'extrinsics_file'");
  if (inline_given) {
    r.pose("pose", T, "", true);
    return;
  }
  std::string file;
  r.field("extrinsics_file", file, nonEmpty(), "", true);
  std::filesystem::path path = file;
  if (path.is_relative()) path = r.baseDir() / path;
  const ExtrinsicsFile e = loadExtrinsicsFile(path);
  if (!e.metadata.camera.empty() && e.metadata.camera != camera) {
    r.error("extrinsics_file", path.string() + " is the calibration of camera '" +
                                   e.metadata.camera + "', not of this camera '" + camera +
                                   "': a calibration for another camera is refused");
  }
  T = e.transform;
}

template <class V>
void describeCamera(V& v, geometry::CameraConfig& c) {
  v.field("name", c.name, nonEmpty(), "label in messages and events");
  if constexpr (V::kReading) {
    readCameraIntrinsics(v, c.intrinsics, c.name);
  } else {
    v.section("intrinsics", [&](V& s) { describeIntrinsics(s, c.intrinsics); });
  }
  if constexpr (V::kReading) {
    readCameraPose(v, c.T_robot_camera, c.name);
  } else {
    v.pose("pose", c.T_robot_camera, "T_robot_camera: camera (x right, y down, z forward) to robot",
           true);
  }
  v.field("min_range", c.min_range, greaterThan(0), "m, nearest valid depth");
  v.field("max_range", c.max_range, between(0, 32.767),
          "m, farthest valid depth (at most 32.767: depths are compared as 16-bit mm)");
  v.field("rate_hz", c.rate_hz, between(1, 1000), "Hz, nominal frame rate");
}

template <class V>
void describeRobot(V& v, geometry::RobotConfig& r) {
  v.field("model", r.model, oneOf(geometry::urModelNames()), "UR arm", true);
  v.field("base_radius", r.base_radius, atLeast(0), "m, base and shoulder capsules; 0 = default");
  v.field("upper_arm_radius", r.upper_arm_radius, atLeast(0), "m; 0 = model default");
  v.field("forearm_radius", r.forearm_radius, atLeast(0), "m; 0 = model default");
  v.field("wrist_radius", r.wrist_radius, atLeast(0), "m; 0 = model default");
  v.field("gripper_length", r.gripper_length, atLeast(0), "m, flange to fingertips");
  v.field("gripper_radius", r.gripper_radius, atLeast(0), "m");
  v.pose("tool", r.T_flange_tool, "T_flange_tool: tool centre point in the flange frame");
  v.field("max_joint_speed", r.max_joint_speed, atLeast(0), "rad/s; 0 = model default");
  v.field("max_reach", r.max_reach, atLeast(0),
          "m, farthest horizontal flange distance from the base axis that the controller's "
          "safety planes / joint limits enforce; 0 = the arm's full reach");
}

template <class V>
void describeWorkspace(V& v, WorkspaceConfig& w) {
  std::array<double, 2> origin{w.grid.origin_x, w.grid.origin_y};
  v.field("origin", origin, "m, robot-frame (x, y) of the grid's min corner", true);
  w.grid.origin_x = origin[0];
  w.grid.origin_y = origin[1];
  v.field("cell_size", w.grid.cell_size, between(0.001, 0.2), "m, edge of a square cell");
  v.field("width", w.grid.width, betweenInt(1, 10000), "cells along x", true);
  v.field("height", w.grid.height, betweenInt(1, 10000), "cells along y", true);
  v.field("table_height", w.table_height, {}, "m, z of the table surface in the robot frame");
  v.field("max_height", w.max_height, greaterThan(0), "m above the table; higher is ignored");
}

template <class V>
void describeZones(V& v, geometry::ZoneConfig& z, perception::ChangeDetectionConfig& d,
                   perception::ZoneMode& mode) {
  std::string mode_name = perception::toString(mode);
  v.field("mode", mode_name, oneOf({"fixed", "speed_separation"}),
          "fixed: anything in Z_d halts; speed_separation: and the ISO/TS 15066 speed fraction");
  perception::parseZoneMode(mode_name, mode);
  v.field("robot_margin", z.robot_margin, greaterThan(0), "m, ω: robot zone around the body");
  v.field("danger_margin", z.danger_margin, greaterThan(0), "m, Δω: danger ring width");
  v.field("disk_segments", z.disk_segments, betweenInt(8, 256), "sides per control-point disk");
  v.field("change_threshold", d.change_threshold, greaterThan(0),
          "m, τ: |I_S − I| >= τ is a change");
  v.field("cluster_tolerance", d.cluster_tolerance, greaterThan(0),
          "m, largest 3-D gap within one change cluster");
  v.field("min_cluster_size", d.min_cluster_size, atLeastInt(1), "cells; smaller is noise");
  v.field("min_change_width", d.min_change_width, between(0, 0.2),
          "m, changes holding no square this wide (edge flicker) are dropped; 0 keeps all");
}

template <class V>
void describeButton(V& v, NamedButton& b) {
  v.field("name", b.name, nonEmpty(), "label", true);
  std::string kind = perception::toString(b.button.kind);
  v.field("kind", kind, oneOf({"go", "stop", "confirm", "enable"}), "", true);
  perception::parseButtonKind(kind, b.button.kind);
  std::array<double, 2> center{b.button.x, b.button.y};
  v.field("center", center, "m, robot-frame (x, y)", true);
  b.button.x = center[0];
  b.button.y = center[1];
  v.field("radius", b.button.radius, greaterThan(0), "m");
  v.field("min_height", b.button.min_height, atLeast(0), "m above the table");
  v.field("max_height", b.button.max_height, greaterThan(0), "m above the table");
  v.field("debounce", b.button.debounce, atLeast(0), "s a press must be held");
  v.field("min_coverage", b.button.min_coverage, between(0.01, 1), "share of button cells");
  v.field("obstruction_time", b.button.obstruction_time, greaterThan(0),
          "s covered before the button counts as obstructed (gives no command)");
}

template <class V>
void describeObject(V& v, geometry::ObjectConfig& o) {
  v.field("name", o.name, nonEmpty(), "", true);
  v.field("size", o.size, greaterThan(0), "m, box edges x, y, z", true);
  v.field("mass", o.mass, atLeast(0), "kg");
  v.pose("grasp", o.T_tool_object, "T_tool_object: object centre in the tool frame", true);
}

template <class V>
void describeCell(V& v, CellConfig& c) {
  v.field("name", c.name, nonEmpty(), "cell name", true);
  v.section(
      "robot", [&](V& s) { describeRobot(s, c.robot); }, true);
  v.list(
      "cameras", c.cameras, [](V& s, geometry::CameraConfig& cam) { describeCamera(s, cam); },
      true);
  v.section(
      "workspace", [&](V& s) { describeWorkspace(s, c.workspace); }, true);
  v.section("zones", [&](V& s) { describeZones(s, c.zones, c.detection, c.separation.mode); });
  v.list("buttons", c.buttons, [](V& s, NamedButton& b) { describeButton(s, b); });
  v.list("objects", c.objects, [](V& s, geometry::ObjectConfig& o) { describeObject(s, o); });
  v.section("monitor", [&](V& s) { describeMonitor(s, c.monitor); });
  v.section("separation", [&](V& s) { describeSeparation(s, c.separation); });
  v.section("live", [&](V& s) { describeLive(s, c.live); });
}

void checkUnique(const std::vector<std::string>& names, const std::string& file, const char* list) {
  std::set<std::string> seen;
  for (size_t i = 0; i < names.size(); ++i)
    if (!seen.insert(names[i]).second)
      throw ConfigError(file, std::string(list) + "[" + std::to_string(i) + "].name",
                        "duplicate name '" + names[i] + "'");
}

// "0 = the model's default" is a file convenience; the loaded config carries the values in use.
void resolveRobotDefaults(geometry::RobotConfig& r, const std::string& file) {
  try {
    const geometry::RobotModel model(r);
    const geometry::UrDimensions& d = model.dimensions();
    r.base_radius = d.base_radius;
    r.upper_arm_radius = d.upper_arm_radius;
    r.forearm_radius = d.forearm_radius;
    r.wrist_radius = d.wrist_radius;
    r.max_joint_speed = d.max_joint_speed;
  } catch (const std::invalid_argument& e) {
    throw ConfigError(file, "robot", e.what());
  }
}

// Cross-field rules that no single key can check.
void checkLive(const LiveConfig& l, const std::string& file) {
  if (l.reconnect_max < l.reconnect_min)
    throw ConfigError(file, "live.reconnect_max", "is smaller than live.reconnect_min");
  const UrLinkConfig& u = l.ur;
  if (u.halt_register == u.heartbeat_register)
    throw ConfigError(file, "live.ur.heartbeat_register", "is the same as live.ur.halt_register");
}

void checkCell(const CellConfig& c, const std::string& file) {
  if (c.cameras.empty()) throw ConfigError(file, "cameras", "needs at least one camera");
  checkLive(c.live, file);
  std::vector<std::string> names;
  for (size_t i = 0; i < c.cameras.size(); ++i) {
    const auto& cam = c.cameras[i];
    const std::string key = "cameras[" + std::to_string(i) + "]";
    const std::string why = geometry::validate(cam.intrinsics);
    if (!why.empty()) throw ConfigError(file, key + ".intrinsics", why);
    if (cam.max_range <= cam.min_range)
      throw ConfigError(file, key + ".max_range", "must be greater than min_range");
    names.push_back(cam.name);
  }
  checkUnique(names, file, "cameras");
  names.clear();
  // The rasteriser computes cell indices in floats, exact below 2^24.
  const long long cells = static_cast<long long>(c.workspace.grid.width) * c.workspace.grid.height;
  if (cells >= (1LL << 24)) {
    throw ConfigError(
        file, "workspace.height",
        "width × height is " + std::to_string(cells) + " cells; at most 16777215 are supported");
  }
  const geometry::WorkspaceGrid grid(c.workspace.grid);
  for (size_t i = 0; i < c.buttons.size(); ++i) {
    const auto& b = c.buttons[i].button;
    const std::string key = "buttons[" + std::to_string(i) + "]";
    if (b.max_height <= b.min_height)
      throw ConfigError(file, key + ".max_height", "must be greater than min_height");
    if (!grid.cellOf(b.x, b.y))
      throw ConfigError(file, key + ".center", "lies outside the workspace grid");
    names.push_back(c.buttons[i].name);
  }
  checkUnique(names, file, "buttons");
  names.clear();
  for (const auto& o : c.objects) names.push_back(o.name);
  checkUnique(names, file, "objects");
  const double padding = perception::selfFilterPadding(c.monitor.self_filter, c.monitor.fail_safe);
  if (padding > c.zones.robot_margin) {
    throw ConfigError(file, "monitor.self_filter",
                      "padding base_padding + max_body_speed * fail_safe.max_joint_skew = " +
                          std::to_string(padding) + " m exceeds zones.robot_margin");
  }
  requireGridHoldsReach(c, file);
  try {
    separationReport(c);  // a robot without stopping data needs the cell to state it
  } catch (const ConfigError& e) {
    throw ConfigError(file, e.keyPath(), e.reason());
  }
}

}  // namespace

namespace {

// `root` by value: a handle to the tree that the overrides write into.
// NOLINTNEXTLINE(performance-unnecessary-value-param)
CellConfig parseNode(YAML::Node root, const std::string& file_label,
                     const std::filesystem::path& base_dir,
                     const std::vector<std::string>& overrides) {
  if (!root.IsMap()) throw ConfigError(file_label, "", "expected a map of cell keys");
  auto overridden = std::make_shared<std::set<std::string>>();
  for (const std::string& o : overrides) {
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(file_label, o, "override must look like key.path=value");
    setKeyPath(root, o.substr(0, eq), o.substr(eq + 1), file_label);
    overridden->insert(o);
  }
  CellConfig config;
  Reader reader(root, file_label, "", base_dir, overridden);
  describeCell(reader, config);
  reader.finish();
  resolveRobotDefaults(config.robot, file_label);
  checkCell(config, file_label);
  return config;
}

}  // namespace

CellConfig parseCellConfig(const std::string& yaml_text, const std::string& file_label,
                           const std::filesystem::path& base_dir,
                           const std::vector<std::string>& overrides) {
  YAML::Node root = parseYamlText(yaml_text, file_label);
  return parseNode(root, file_label, base_dir, overrides);
}

CellConfig loadCellConfig(const std::filesystem::path& path,
                          const std::vector<std::string>& overrides) {
  CellConfig config = parseNode(loadYamlFile(path), path.string(), path.parent_path(), overrides);
  config.source = path;
  return config;
}

int cameraIndex(const CellConfig& config, const std::string& name) {
  for (size_t k = 0; k < config.cameras.size(); ++k)
    if (config.cameras[k].name == name) return static_cast<int>(k);
  return -1;
}

std::string cameraNames(const CellConfig& config) {
  std::string names;
  for (const auto& c : config.cameras) names += (names.empty() ? "'" : ", '") + c.name + "'";
  return names;
}

std::string toYaml(const CellConfig& config) {
  CellConfig copy = config;
  YAML::Emitter out;
  out << YAML::BeginMap;
  Writer writer(out);
  describeCell(writer, copy);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string calibratedCellYaml(const CellConfig& config, size_t camera,
                               const std::string& intrinsics_file,
                               const std::string& extrinsics_file) {
  YAML::Node root = YAML::Load(toYaml(config));
  YAML::Node cam = root["cameras"][camera];
  cam.remove("intrinsics");
  cam.remove("pose");
  cam["intrinsics_file"] = intrinsics_file;
  cam["extrinsics_file"] = extrinsics_file;
  YAML::Emitter out;
  out << root;
  return "# Written by `cellguard calibrate wizard`: the cell with its camera's calibration.\n" +
         std::string(out.c_str()) + "\n";
}

perception::MonitorSetup monitorSetup(const CellConfig& config) {
  perception::MonitorSetup s = monitorSetup(config, 0);
  s.more_cameras.assign(config.cameras.begin() + 1, config.cameras.end());
  return s;
}

perception::MonitorSetup monitorSetup(const CellConfig& config, size_t camera) {
  perception::MonitorSetup s;
  s.camera = config.cameras.at(camera);
  s.camera_index = static_cast<int>(camera);
  s.grid = config.workspace.grid;
  s.table_height = config.workspace.table_height;
  s.max_height = config.workspace.max_height;
  s.robot = config.robot;
  s.objects = config.objects;
  s.zones = config.zones;
  s.detection = config.detection;
  for (const NamedButton& b : config.buttons) s.buttons.push_back({b.name, b.button});
  s.monitor = config.monitor;
  s.separation = config.separation;
  return s;
}

std::filesystem::path shippedConfig(const std::string& relative) {
  return std::filesystem::path(CELLGUARD_CONFIG_DIR) / relative;
}

}  // namespace cellguard::config
