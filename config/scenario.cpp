#include "config/scenario.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "config/camera_file.hpp"
#include "config/extrinsics_file.hpp"
#include "config/yaml_io.hpp"

namespace cellguard::config {
namespace {

// Keys that only some types of an action, fault or object accept: a key given for another type
// is an error that says which types take it.
void rejectInapplicable(const Reader& r, const std::string& type,
                        const std::map<std::string, std::set<std::string>>& allowed_types) {
  for (const auto& [key, types] : allowed_types) {
    if (!r.has(key.c_str()) || types.count(type)) continue;
    std::string list;
    for (const auto& t : types) list += (list.empty() ? "" : ", ") + t;
    r.error(key.c_str(), "does not apply to '" + type + "' (only to: " + list + ")");
  }
}

template <class V>
void describeTable(V& v, TableConfig& t) {
  v.field("center", t.center, "m, robot-frame (x, y) of the table top's centre");
  v.field("size", t.size, "m, table top edges along x and y");
  v.field("thickness", t.thickness, greaterThan(0), "m");
  v.field("floor_z", t.floor_z, {}, "m, z of the floor (below the table top)");
}

void describeObject(Reader& v, SceneObjectConfig& o) {
  v.field("name", o.name, nonEmpty(), "", true);
  v.field("shape", o.shape, oneOf({"box", "cylinder", "mesh"}), "box, cylinder or mesh");
  v.pose("pose", o.pose, "object centre (mesh origin) in the robot frame", true);
  v.field("material", o.material, oneOf({"matte", "dark"}), "matte or dark");
  rejectInapplicable(v, o.shape,
                     {{"size", {"box"}},
                      {"movable", {"box"}},
                      {"hidden", {"box"}},
                      {"radius", {"cylinder"}},
                      {"length", {"cylinder"}},
                      {"mesh", {"mesh"}}});
  if (o.shape == "box") {
    v.field("size", o.size, greaterThan(0), "m, box edges", true);
    v.field("movable", o.movable, "the person can place or take it");
    v.field("hidden", o.hidden, "not in the scene until a person's install action puts it there");
    if (o.hidden && !o.movable) v.error("hidden", "only a movable box can be hidden");
  } else if (o.shape == "cylinder") {
    v.field("radius", o.radius, greaterThan(0), "m", true);
    v.field("length", o.length, greaterThan(0), "m, along the cylinder's z axis", true);
  } else {
    std::string mesh;
    v.field("mesh", mesh, nonEmpty(), "binary STL in metres, relative to the scenario", true);
    o.mesh = std::filesystem::path(mesh).is_relative() ? v.baseDir() / mesh
                                                       : std::filesystem::path(mesh);
  }
}

void describeWaypoint(Reader& v, WaypointConfig& w) {
  w.has_q = v.has("q");
  if (w.has_q == v.has("tool")) v.error("q", "give exactly one of 'q' (joints) and 'tool'");
  if (w.has_q) {
    if (v.has("tool_yaw")) v.error("tool_yaw", "applies only with 'tool'");
    if (v.has("tool_tilt")) v.error("tool_tilt", "applies only with 'tool'");
    v.field("q", w.q, "rad, joint targets q1..q6", true);
  } else {
    v.field("tool", w.tool, {}, "m, tool centre point target; the tool points down", true);
    v.field("tool_yaw", w.tool_yaw, {}, "rad, gripper rotation about the vertical");
    v.field("tool_tilt", w.tool_tilt, "rad, the tool tipped from straight down about x, then y");
  }
  if (v.has("duration") == v.has("speed"))
    v.error("duration", "give exactly one of 'duration' and 'speed'");
  v.field("duration", w.duration, greaterThan(0), "s, segment time");
  v.field("speed", w.speed, greaterThan(0), "rad/s, peak joint speed of the segment");
  v.field("dwell", w.dwell, atLeast(0), "s, wait after arrival");
  v.field("attach", w.attach, nonEmpty(), "cell object grasped on arrival");
  v.field("release", w.release, "release the carried object on arrival");
  v.field("signal", w.signal, nonEmpty(), "raised on arrival");
  v.field("wait", w.wait, nonEmpty(), "stay after arrival and dwell until this signal is raised");
}

void describeRobot(Reader& v, RobotScriptConfig& r) {
  v.field("start", r.start, "rad, joint state at t = 0");
  v.list("trajectory", r.trajectory, [](Reader& s, WaypointConfig& w) { describeWaypoint(s, w); });
  v.field("repeat", r.repeat, "loop the trajectory");
  v.field("stop_time", r.stop_time, atLeast(0),
          "s, full speed to standstill; 0 = the cell's separation.robot_stop_time");
  v.field("resume_time", r.resume_time, greaterThan(0), "s, standstill to full speed");
  v.list("objects", r.objects, [](Reader& s, PlacedObjectConfig& o) {
    s.field("name", o.name, nonEmpty(), "a cell object", true);
    s.pose("pose", o.pose, "object centre before the robot picks it up", true);
    s.field("material", o.material, oneOf({"matte", "dark"}), "matte or dark");
  });
}

void describeAction(Reader& v, PersonActionConfig& a) {
  v.field("type", a.type,
          oneOf({"walk", "reach", "hold", "retract", "place", "take", "press", "leave", "install",
                 "signal", "wait"}),
          "", true);
  const std::set<std::string> moving{"walk", "reach", "retract", "place",
                                     "take", "press", "leave",   "install"};
  rejectInapplicable(v, a.type,
                     {{"hand", {"reach", "retract", "press", "install"}},
                      {"to", {"walk", "reach", "place", "leave"}},
                      {"speed", moving},
                      {"duration", {"hold", "press", "install"}},
                      {"object", {"place", "take", "install"}},
                      {"button", {"press"}},
                      {"with", {"press"}},
                      {"signal", {"signal", "wait"}}});
  v.field("at", a.at, atLeast(0), "s, earliest start");
  v.field("hand", a.hand, oneOf({"left", "right", "both"}), "left, right or both");
  if ((a.type == "press" || a.type == "install") && a.hand == "both")
    v.error("hand", "a " + a.type + " uses one hand");
  if (a.type == "reach")
    v.field("to", a.to, {}, "m, target of the hand's centre", true);
  else
    v.field("to", a.to_xy, "m, target (x, y)", a.type == "walk" || a.type == "place");
  v.field("speed", a.speed, greaterThan(0), "m/s");
  v.field("duration", a.duration, greaterThan(0), "s", a.type == "hold");
  v.field("object", a.object, nonEmpty(), "a movable scene object",
          a.type == "place" || a.type == "take" || a.type == "install");
  v.field("button", a.button, nonEmpty(), "a cell button", a.type == "press");
  v.field("with", a.with, nonEmpty(), "a button pressed at once by the other hand");
  v.field("signal", a.signal, nonEmpty(), "signal: raised; wait: waited for",
          a.type == "signal" || a.type == "wait");
}

void describePerson(Reader& v, PersonScriptConfig& p) {
  p.present = true;
  v.field("start", p.start, "m, standing position (x, y) at t = 0", true);
  v.field("yaw", p.yaw, {}, "rad, facing direction");
  v.field("carrying", p.carrying, nonEmpty(), "a movable object held at t = 0");
  v.list("actions", p.actions, [](Reader& s, PersonActionConfig& a) { describeAction(s, a); });
}

void describeFault(Reader& v, FaultConfig& f) {
  v.field("type", f.type,
          oneOf({"dropped_frames", "frozen_frames", "invalid_depth", "camera_bump", "joints_stop",
                 "joint_delay"}),
          "", true);
  rejectInapplicable(
      v, f.type,
      {{"duration",
        {"dropped_frames", "frozen_frames", "invalid_depth", "joints_stop", "joint_delay"}},
       {"region", {"invalid_depth"}},
       {"translation", {"camera_bump"}},
       {"rotation_deg", {"camera_bump"}},
       {"delay", {"joint_delay"}},
       {"camera", {"dropped_frames", "frozen_frames", "invalid_depth", "camera_bump"}}});
  v.field("start", f.start, atLeast(0), "s", true);
  v.field("duration", f.duration, greaterThan(0), "s", f.type != "camera_bump");
  v.field("region", f.region, "px, u0, v0, u1, v1 (half-open)", f.type == "invalid_depth");
  v.field("translation", f.translation, {}, "m, camera shift in the robot frame");
  v.field("rotation_deg", f.rotation_deg, {}, "deg, camera tilt about its x axis");
  v.field("delay", f.delay, greaterThan(0), "s, age of the reported pose", f.type == "joint_delay");
  v.field("camera", f.camera, nonEmpty(), "the one cell camera it hits (default: every camera)");
}

// A true device's intrinsics against its nominal ones (`of`: "the cell's", "the nominal").
void describeIntrinsicOffsets(Reader& v, double& fx_scale, double& fy_scale, double& cx_shift,
                              double& cy_shift, double max_shift, const std::string& of) {
  const std::string over = "true fx over " + of, over_y = "true fy over " + of;
  const std::string minus = "px, true cx minus " + of, minus_y = "px, true cy minus " + of;
  v.field("fx_scale", fx_scale, between(0.5, 2.0), over.c_str());
  v.field("fy_scale", fy_scale, between(0.5, 2.0), over_y.c_str());
  v.field("cx_shift", cx_shift, between(-max_shift, max_shift), minus.c_str());
  v.field("cy_shift", cy_shift, between(-max_shift, max_shift), minus_y.c_str());
}

void describeProjectorTruth(Reader& v, ProjectorTruthConfig& p) {
  p.present = true;
  std::string nominal;
  v.field("nominal", nominal, nonEmpty(),
          "the nominal projector's intrinsics file (its _pose.yaml beside it)", true);
  p.nominal = std::filesystem::path(nominal).is_relative() ? v.baseDir() / nominal
                                                           : std::filesystem::path(nominal);
  v.field("position_offset", p.position_offset, {}, "m, the true projector's shift, robot frame");
  v.field("rotation_offset_deg", p.rotation_offset_deg, between(-20, 20),
          "deg, the true projector's turn about its own x, y, z axes");
  describeIntrinsicOffsets(v, p.fx_scale, p.fy_scale, p.cx_shift, p.cy_shift, 200, "the nominal");
  v.field("gain", p.gain, greaterThan(0), "IR amplitude of full white at 1 m on albedo 1");
  p.intrinsics = loadCameraFile(p.nominal).intrinsics;
  std::filesystem::path pose = p.nominal;
  pose.replace_filename(p.nominal.stem().string() + "_pose.yaml");
  p.T_robot_projector = loadExtrinsicsFile(pose, "T_robot_projector").transform;
}

void describeCalibration(Reader& v, CalibrationConfig& c) {
  c.present = true;
  v.field("camera", c.camera, nonEmpty(),
          "the cell camera calibrated: moved by the offsets, its IR rendered (default: the first)");
  v.field("board_cols", c.board_cols, betweenInt(3, 40), "inner corners along the board's x");
  v.field("board_rows", c.board_rows, betweenInt(3, 40), "inner corners along the board's y");
  v.field("square", c.square, between(0.005, 0.2), "m, square side");
  v.field("margin", c.margin, between(0.0, 0.2), "m, white border beyond the squares");
  v.field("mount", c.mount, oneOf({"gripper", "table"}), "gripper or table");
  rejectInapplicable(v, c.mount, {{"board_in_tool", {"gripper"}}, {"placements", {"table"}}});
  v.pose("board_in_tool", c.board_in_tool, "the print's centre in the tool frame (mount gripper)");
  v.list(
      "placements", c.placements,
      [](Reader& s, BoardPlacementConfig& p) {
        s.pose("pose", p.pose, "the print's centre in the robot frame", true);
        s.field("duration", p.duration, greaterThan(0), "s it lies there");
      },
      c.mount == "table");
  v.field("camera_position_offset", c.camera_position_offset, {},
          "m, the true camera's shift from the cell's, robot frame");
  v.field("camera_rotation_offset_deg", c.camera_rotation_offset_deg, between(-20, 20),
          "deg, the true camera's turn about its own x, y, z axes");
  describeIntrinsicOffsets(v, c.fx_scale, c.fy_scale, c.cx_shift, c.cy_shift, 100, "the cell's");
  v.section("projector", [&](Reader& r) { describeProjectorTruth(r, c.projector); });
}

void describeScenario(Reader& v, ScenarioConfig& s) {
  v.field("name", s.name, nonEmpty(), "scenario name", true);
  std::string cell;
  v.field("cell", cell, nonEmpty(), "cell config, relative to the scenario file", true);
  s.cell_file =
      std::filesystem::path(cell).is_relative() ? v.baseDir() / cell : std::filesystem::path(cell);
  s.cell = loadCellConfig(s.cell_file);
  v.field("seed", s.seed, atLeastInt(0), "noise seed");
  v.field("duration", s.duration, between(0.1, 86400), "s");
  v.field("mode", s.mode, oneOf({"closed_loop", "open_loop"}), "closed_loop or open_loop");
  v.field("joint_rate_hz", s.joint_rate_hz, between(1, 1000), "Hz, joint-state rate");
  v.field("detection_capability", s.detection_capability, greaterThan(0),
          "m², smallest danger-zone overlap that counts as an intrusion");
  v.section("table", [&](Reader& t) { describeTable(t, s.table); });
  v.list("objects", s.objects, [](Reader& r, SceneObjectConfig& o) { describeObject(r, o); });
  v.section("robot", [&](Reader& r) { describeRobot(r, s.robot); });
  v.section("person", [&](Reader& r) { describePerson(r, s.person); });
  v.list("faults", s.faults, [](Reader& r, FaultConfig& f) { describeFault(r, f); });
  v.section("calibration", [&](Reader& r) { describeCalibration(r, s.calibration); });
}

std::string indexed(const char* list, size_t i, const char* key) {
  return std::string(list) + "[" + std::to_string(i) + "]." + key;
}

void checkNames(const ScenarioConfig& s, const std::string& file) {
  std::set<std::string> cell_objects, buttons, movable, scene;
  for (const auto& o : s.cell.objects) cell_objects.insert(o.name);
  for (const auto& b : s.cell.buttons) buttons.insert(b.name);
  for (size_t i = 0; i < s.objects.size(); ++i) {
    if (!scene.insert(s.objects[i].name).second || cell_objects.count(s.objects[i].name))
      throw ConfigError(file, indexed("objects", i, "name"),
                        "duplicate name '" + s.objects[i].name + "' (scene and cell objects)");
    if (s.objects[i].movable) movable.insert(s.objects[i].name);
  }
  auto need = [&](const std::set<std::string>& names, const std::string& name,
                  const std::string& key, const char* what) {
    if (!name.empty() && !names.count(name))
      throw ConfigError(file, key, "'" + name + "' is not " + what);
  };
  const auto& traj = s.robot.trajectory;
  for (size_t i = 0; i < traj.size(); ++i)
    need(cell_objects, traj[i].attach, indexed("robot.trajectory", i, "attach"),
         "an object of the cell");
  for (size_t i = 0; i < s.robot.objects.size(); ++i)
    need(cell_objects, s.robot.objects[i].name, indexed("robot.objects", i, "name"),
         "an object of the cell");
  need(movable, s.person.carrying, "person.carrying", "a movable scene object");
  std::set<std::string> hidden, signals;
  for (const auto& o : s.objects)
    if (o.hidden) hidden.insert(o.name);
  for (const auto& w : traj)
    if (!w.signal.empty()) signals.insert(w.signal);
  for (const auto& a : s.person.actions)
    if (a.type == "signal") signals.insert(a.signal);
  for (size_t i = 0; i < traj.size(); ++i)
    need(signals, traj[i].wait, indexed("robot.trajectory", i, "wait"),
         "raised by any waypoint's or action's signal");
  for (size_t i = 0; i < s.person.actions.size(); ++i) {
    const auto& a = s.person.actions[i];
    if (a.type == "wait")
      need(signals, a.signal, indexed("person.actions", i, "signal"),
           "raised by any waypoint's or action's signal");
    if (a.type == "install")
      need(hidden, a.object, indexed("person.actions", i, "object"), "a hidden movable box");
    need(movable, a.object, indexed("person.actions", i, "object"), "a movable scene object");
    need(buttons, a.button, indexed("person.actions", i, "button"), "a button of the cell");
    need(buttons, a.with, indexed("person.actions", i, "with"), "a button of the cell");
  }
}

void checkFaults(const ScenarioConfig& s, const std::string& file) {
  const auto& cameras = s.cell.cameras;
  for (size_t i = 0; i < s.faults.size(); ++i) {
    const FaultConfig& f = s.faults[i];
    bool known = f.camera.empty();
    for (const auto& c : cameras) known = known || c.name == f.camera;
    if (!known)
      throw ConfigError(
          file, indexed("faults", i, "camera"),
          "'" + f.camera + "' is not a camera of the cell (" + cameraNames(s.cell) + ")");
    if (f.type != "invalid_depth") continue;
    const auto& r = f.region;
    for (const auto& c : cameras) {
      const auto& k = c.intrinsics;
      if (!f.camera.empty() && c.name != f.camera) continue;
      if (!(r[0] >= 0 && r[1] >= 0 && r[0] < r[2] && r[1] < r[3] && r[2] <= k.width &&
            r[3] <= k.height))
        throw ConfigError(file, indexed("faults", i, "region"),
                          "must satisfy 0 <= u0 < u1 <= width and 0 <= v0 < v1 <= height (camera " +
                              c.name + ")");
    }
  }
}

ScenarioConfig parseNode(const YAML::Node& root, const std::string& file,
                         const std::filesystem::path& base_dir) {
  if (!root.IsMap()) throw ConfigError(file, "", "expected a map of scenario keys");
  ScenarioConfig s;
  Reader reader(root, file, "", base_dir);
  describeScenario(reader, s);
  reader.finish();
  checkNames(s, file);
  checkFaults(s, file);
  if (calibratedCamera(s) < 0)
    throw ConfigError(
        file, "calibration.camera",
        "'" + s.calibration.camera + "' is not a camera of the cell (" + cameraNames(s.cell) + ")");
  return s;
}

}  // namespace

ScenarioConfig parseScenario(const std::string& yaml_text, const std::string& file_label,
                             const std::filesystem::path& base_dir) {
  YAML::Node root = parseYamlText(yaml_text, file_label);
  return parseNode(root, file_label, base_dir);
}

namespace {

// Moves a device by a position offset (robot frame) and a turn about its own axes (z, y, x).
void offsetPose(Eigen::Isometry3d& T, const Eigen::Vector3d& position,
                const Eigen::Vector3d& rotation_deg) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  T.translation() += position;
  T.linear() = T.linear() * (Eigen::AngleAxisd(rotation_deg.z() * kDeg, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(rotation_deg.y() * kDeg, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rotation_deg.x() * kDeg, Eigen::Vector3d::UnitX()))
                                .matrix();
}

void offsetIntrinsics(geometry::Intrinsics& k, double fx_scale, double fy_scale, double cx_shift,
                      double cy_shift) {
  k.fx *= fx_scale;
  k.fy *= fy_scale;
  k.cx += cx_shift;
  k.cy += cy_shift;
}

}  // namespace

int calibratedCamera(const ScenarioConfig& scenario) {
  const std::string& name = scenario.calibration.camera;
  if (!scenario.calibration.present || name.empty()) return 0;
  return cameraIndex(scenario.cell, name);  // -1: parseNode refuses such a scenario
}

geometry::CameraConfig trueCamera(const ScenarioConfig& scenario) {
  const CalibrationConfig& c = scenario.calibration;
  geometry::CameraConfig camera =
      scenario.cell.cameras.at(static_cast<size_t>(std::max(0, calibratedCamera(scenario))));
  if (!c.present) return camera;
  offsetPose(camera.T_robot_camera, c.camera_position_offset, c.camera_rotation_offset_deg);
  offsetIntrinsics(camera.intrinsics, c.fx_scale, c.fy_scale, c.cx_shift, c.cy_shift);
  return camera;
}

geometry::CameraConfig trueProjector(const ScenarioConfig& scenario) {
  const ProjectorTruthConfig& p = scenario.calibration.projector;
  if (!p.present) throw std::logic_error("trueProjector: the scenario has no projector");
  geometry::CameraConfig c;
  c.name = "projector";
  c.intrinsics = p.intrinsics;
  c.intrinsics.distortion = {};
  offsetIntrinsics(c.intrinsics, p.fx_scale, p.fy_scale, p.cx_shift, p.cy_shift);
  c.T_robot_camera = p.T_robot_projector;
  offsetPose(c.T_robot_camera, p.position_offset, p.rotation_offset_deg);
  c.min_range = 0.1;
  c.max_range = 10.0;
  return c;
}

ScenarioConfig loadScenario(const std::filesystem::path& path) {
  ScenarioConfig s = parseNode(loadYamlFile(path), path.string(), path.parent_path());
  s.source = path;
  return s;
}

}  // namespace cellguard::config
