#include "app/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/sim/scripted_trajectory.hpp"
#include "app/sim/stl.hpp"
#include "config/config_error.hpp"

namespace cellguard::sim {
namespace {

constexpr double kHistory = 2.0;  // joint history kept for delayed readings [s]

Material materialOf(const std::string& name) {
  return name == "dark" ? Material::kDark : Material::kMatte;
}

// Camera k's depth-noise seed: camera 0 keeps the scenario's seed, so its frames are those of a
// one-camera cell; the others are spread by a large odd constant (2^64 / golden ratio).
std::uint64_t cameraSeed(int seed, size_t k) {
  return static_cast<std::uint64_t>(seed) + 0x9E3779B97F4A7C15ull * k;
}

}  // namespace

std::vector<perception::DepthFrame> takeFrames(SimFrame& frame) {
  std::vector<perception::DepthFrame> out;
  out.reserve(1 + frame.more_cameras.size());
  out.push_back(std::move(frame.depth));
  for (auto& f : frame.more_cameras) out.push_back(std::move(f));
  frame.depth = {};
  frame.more_cameras.clear();
  return out;
}

Simulator::Simulator(const config::ScenarioConfig& scenario, const SimOptions& options)
    : scenario_(scenario),
      options_(options),
      camera_config_(scenario.cell.cameras.front()),
      grid_(scenario.cell.workspace.grid),
      model_(scenario.cell.robot),
      ir_rng_(static_cast<std::uint32_t>(scenario.seed) + 7919u) {
  const auto& cameras = scenario_.cell.cameras;
  views_.resize(cameras.size());
  for (size_t k = 0; k < cameras.size(); ++k) {
    CameraView& v = views_[k];
    v.config = cameras[k];
    v.camera = std::make_unique<geometry::PinholeCamera>(v.config);
    v.renderer = std::make_unique<Renderer>(*v.camera);
    v.noise = std::make_unique<DepthNoise>(options.noise, v.config.min_range, v.config.max_range);
    v.rng.seed(cameraSeed(scenario.seed, k));
  }
  if (scenario_.calibration.present) {
    ir_camera_ = config::calibratedCamera(scenario_);
    true_camera_ = std::make_unique<geometry::PinholeCamera>(config::trueCamera(scenario_));
    views_[static_cast<size_t>(ir_camera_)].renderer = std::make_unique<Renderer>(*true_camera_);
    if (scenario_.calibration.projector.present) {
      projector_ = std::make_unique<ProjectorLight>(config::trueProjector(scenario_),
                                                    scenario_.calibration.projector.gain);
    }
  }
  const double cs = grid_.cellSize();
  capability_cells_ =
      std::max(1, static_cast<int>(std::lround(scenario_.detection_capability / (cs * cs))));
  frame_count_ = std::max<std::uint64_t>(
      1,
      static_cast<std::uint64_t>(std::floor(scenario_.duration * camera_config_.rate_hz + 1e-9)));
  chain_ = chainTiming(scenario_.cell.separation);
  if (scenario_.robot.stop_time > 0.0) chain_.stop_time = scenario_.robot.stop_time;
  RobotMotionConfig motion = resolveTrajectory(scenario_, model_);
  motion.stop_time = chain_.stop_time;
  motion_ = std::make_unique<RobotMotion>(motion, &signals_);
  buildStaticScene();
  initObjects();
  if (!options_.robot_meshes.empty()) {
    robot_meshes_ = std::make_unique<RobotMeshes>(options_.robot_meshes, model_.model(),
                                                  model_.dimensions().dh);
  }
  if (scenario_.person.present) {
    person_ = std::make_unique<PersonScript>(scenario_.person, scenario_.cell, options_.body,
                                             scenario_.table.floor_z,
                                             scenario_.cell.workspace.table_height, &signals_);
  }
  history_.push_back({0.0, motion_->q(), motion_->carried()});
}

Simulator::~Simulator() = default;

const Person* Simulator::person() const {
  return person_ && person_->present() ? &person_->person() : nullptr;
}

const geometry::ObjectConfig* Simulator::cellObject(const std::string& name) const {
  for (const auto& o : scenario_.cell.objects)
    if (o.name == name) return &o;
  return nullptr;
}

void Simulator::buildStaticScene() {
  const auto& t = scenario_.table;
  const double top = scenario_.cell.workspace.table_height;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.0, 0.0, t.floor_z - 0.01);
  const auto floor = static_scene_.addObject("floor", ObjectKind::kBackground, Material::kMatte);
  static_scene_.addBox(floor, makeBox(pose, Eigen::Vector3d(12.0, 12.0, 0.02)));
  pose.translation() = Eigen::Vector3d(t.center[0], t.center[1], top - t.thickness / 2);
  const auto table = static_scene_.addObject("table", ObjectKind::kBackground, Material::kMatte);
  static_scene_.addBox(table, makeBox(pose, Eigen::Vector3d(t.size[0], t.size[1], t.thickness)));
  for (const auto& o : scenario_.objects) {
    if (o.movable) continue;
    const auto id =
        static_scene_.addObject(o.name, ObjectKind::kBackground, materialOf(o.material));
    if (o.shape == "box") {
      static_scene_.addBox(id, makeBox(o.pose, o.size));
    } else if (o.shape == "cylinder") {
      static_scene_.addCylinder(id, {o.pose, o.radius, o.length / 2});
    } else {
      static_scene_.addMesh(id, loadBinaryStl(o.mesh), o.pose);
    }
  }
}

void Simulator::initObjects() {
  for (const auto& o : scenario_.objects)
    if (o.movable) {
      objects_.push_back({o.name, makeBox(o.pose, o.size), materialOf(o.material)});
      objects_.back().in_scene = !o.hidden;
    }
  for (const auto& c : scenario_.cell.objects) {
    MovableObject m{c.name, makeBox(Eigen::Isometry3d::Identity(), c.size), Material::kMatte};
    m.in_scene = false;
    for (const auto& p : scenario_.robot.objects) {
      if (p.name != c.name) continue;
      m.box.pose = p.pose;
      m.material = materialOf(p.material);
      m.in_scene = true;
    }
    objects_.push_back(m);
  }
}

void Simulator::handleGripper() {
  for (const GripperEvent& e : motion_->takeEvents()) {
    for (auto& o : objects_) {
      if (o.name != e.object) continue;
      if (e.attach) {
        o.holder = Holder::kRobot;
        o.in_scene = true;
      } else {
        o.holder = Holder::kNone;
        o.box.pose = model_.bodyAt(e.q, cellObject(o.name)).object->pose;
      }
    }
  }
}

void Simulator::advanceWorld(double t_end, SimFrame& frame) {
  const double t_start = time_;
  while (time_ < t_end - 1e-12) {
    const double dt = std::min(options_.substep, t_end - time_);
    if (external_q_) {
      motion_->follow(dt, *external_q_);
    } else {
      motion_->advance(dt, commands_.at(time_));
      handleGripper();
    }
    if (person_) person_->advance(time_, dt, objects_);
    time_ += dt;
    history_.push_back({time_, motion_->q(), motion_->carried()});
  }
  while (history_.size() > 2 && history_[1].t < time_ - kHistory) history_.pop_front();
  emitReadings(t_start, t_end, frame);
}

Simulator::Sample Simulator::sampleAt(double t) const {
  if (t <= history_.front().t) return history_.front();
  for (size_t i = 1; i < history_.size(); ++i) {
    const Sample& b = history_[i];
    if (b.t < t) continue;
    const Sample& a = history_[i - 1];
    const double w = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
    Sample s = a;
    s.t = t;
    for (size_t j = 0; j < 6; ++j) s.q[j] = a.q[j] + w * (b.q[j] - a.q[j]);
    return s;
  }
  return history_.back();
}

void Simulator::emitReadings(double /*t_from*/, double t_to, SimFrame& frame) {
  for (;;) {
    const double t = static_cast<double>(reading_count_) / scenario_.joint_rate_hz;
    if (t > t_to + 1e-9) break;
    ++reading_count_;
    if (faultActive("joints_stop", t)) continue;
    double delay = 0.0;
    for (const auto& f : scenario_.faults)
      if (f.type == "joint_delay" && t >= f.start && t < f.start + f.duration) delay = f.delay;
    const Sample s = sampleAt(t - delay);
    perception::RobotState r;
    r.timestamp = t;
    r.q = s.q;
    r.carried_object = s.carried;
    r.gripper = s.carried.empty() ? 0.0 : 1.0;
    r.valid = true;
    frame.joint_readings.push_back(r);
    last_reading_ = r;
  }
  frame.robot_state = last_reading_;
}

bool Simulator::hits(const config::FaultConfig& f, int k) const {
  return f.camera.empty() || f.camera == view(k).config.name;
}

bool Simulator::faultActive(const std::string& type, double t) const {
  for (int k = 0; k < cameraCount(); ++k)
    if (faultActive(type, t, k)) return true;
  return false;
}

bool Simulator::faultActive(const std::string& type, double t, int k) const {
  for (const auto& f : scenario_.faults) {
    if (f.type != type || t < f.start || !hits(f, k)) continue;
    if (type == "camera_bump" || t < f.start + f.duration) return true;
  }
  return false;
}

std::string Simulator::activeFaults(double t) const {
  std::string out;
  for (const char* type : {"dropped_frames", "frozen_frames", "invalid_depth", "camera_bump",
                           "joints_stop", "joint_delay"})
    if (faultActive(type, t)) out += (out.empty() ? "" : "+") + std::string(type);
  return out;
}

void Simulator::buildScene(std::vector<bool>& person_ids) {
  scene_ = static_scene_;
  const MovableObject* carried = nullptr;
  for (const auto& o : objects_) {
    if (!o.in_scene) continue;
    if (o.holder == Holder::kRobot) {
      carried = &o;
      continue;
    }
    scene_.addBox(scene_.addObject(o.name, ObjectKind::kMovable, o.material), o.box);
  }
  const auto robot = scene_.addObject("robot", ObjectKind::kRobot, Material::kMatte);
  const geometry::ObjectConfig* held = carried ? cellObject(carried->name) : nullptr;
  const geometry::RobotBody body = model_.bodyAt(motion_->q(), held);
  if (robot_meshes_) {
    robot_meshes_->draw(scene_, robot, motion_->q());
    scene_.addCapsule(robot, body.links.back());  // the gripper
  } else {
    for (const auto& c : body.links) scene_.addCapsule(robot, c);
  }
  if (carried && body.object)
    scene_.addBox(scene_.addObject(carried->name, ObjectKind::kMovable, carried->material),
                  *body.object);
  placeBoard();
  if (const Person* p = person()) {
    const auto id = scene_.addObject("person", ObjectKind::kPerson, Material::kMatte);
    for (const auto& c : p->capsules()) scene_.addCapsule(id, c);
  }
  person_ids.assign(static_cast<size_t>(scene_.objectCount()) + 1, false);
  for (int id = 1; id <= scene_.objectCount(); ++id)
    person_ids[static_cast<size_t>(id)] =
        scene_.info(static_cast<std::uint16_t>(id)).kind == ObjectKind::kPerson;
}

void Simulator::placeBoard() {
  const config::CalibrationConfig& c = scenario_.calibration;
  if (!c.present) return;
  PrintedBoard b;
  b.cols = c.board_cols;
  b.rows = c.board_rows;
  b.square = c.square;
  b.margin = c.margin;
  if (c.mount == "gripper") {
    b.T_robot_board = model_.tool(motion_->q()) * c.board_in_tool;
  } else {
    double end = 0.0;
    for (const config::BoardPlacementConfig& p : c.placements) {
      b.T_robot_board = p.pose;  // after the last placement the board stays there
      end += p.duration;
      if (time_ < end) break;
    }
  }
  b.id = scene_.addObject("board", ObjectKind::kMovable, Material::kMatte);
  scene_.addBox(b.id, b.plate());
  board_ = b;
}

void Simulator::computeTruth(const std::vector<bool>& person_ids, SimFrame& frame) const {
  FrameTruth& t = frame.truth;
  t.frame = next_frame_;
  t.timestamp = time_;
  t.carried_object = motion_->carried();
  t.robot_moving = motion_->moving();
  t.fault = activeFaults(time_);
  const geometry::RobotBody body = model_.bodyAt(
      motion_->q(), t.carried_object.empty() ? nullptr : cellObject(t.carried_object));
  const geometry::Zones zones = geometry::computeZones(grid_, body, scenario_.cell.zones);
  const Person* p = person();
  t.person_present = p != nullptr;
  const std::vector<geometry::Capsule> capsules =
      p ? p->capsules() : std::vector<geometry::Capsule>{};
  dangerTruth(grid_, zones, capsules, capability_cells_, scenario_.cell.workspace.table_height, t);
  t.min_distance_xy_m = distanceXY(capsules, body);
  t.min_distance_m = distance3D(capsules, body);
  t.contact = p && t.robot_moving && t.min_distance_m <= 0.0;
  t.person_visible_cells = 0;
  if (p && options_.render) {
    geometry::Mask seen(grid_.width(), grid_.height());
    for (int k = 0; k < cameraCount(); ++k)
      markVisibleCells(grid_, seenFrom(k), view(k).render, person_ids, seen);
    t.person_visible_cells = seen.count();
  }
  if (p)
    buttonTruth(grid_, scenario_.cell.buttons, scenario_.cell.workspace.table_height,
                seenFrom(0).origin(), {p->handPosition(Hand::kLeft), p->handPosition(Hand::kRight)},
                capsules, t);
  t.objects_mask = geometry::Mask(grid_.width(), grid_.height());
  for (const auto& o : objects_)
    if (o.in_scene && o.holder == Holder::kNone) rasteriseBoxXY(grid_, o.box, t.objects_mask);
}

SimFrame Simulator::step(const RobotCommand& command) {
  SimFrame frame;
  const double t = static_cast<double>(next_frame_) / camera_config_.rate_hz;
  if (next_frame_ == 0)
    commands_ = CommandPipe(chain_.command_delay, command.may_move);
  else
    commands_.push(static_cast<double>(next_frame_ - 1) / camera_config_.rate_hz, command.may_move);
  advanceWorld(t, frame);
  std::vector<bool> person_ids;
  buildScene(person_ids);
  if (options_.render) renderDepth(t, frame);
  computeTruth(person_ids, frame);
  frame.more_cameras.resize(views_.size() - 1);
  for (int k = 0; k < cameraCount(); ++k) {
    perception::DepthFrame& out = k == 0 ? frame.depth : frame.more_cameras[k - 1];
    out.index = next_frame_;
    out.timestamp = t;
    out.camera = k;
    // Before the first rendered step the size is 0, as it always was for camera 0.
    out.width = view(k).render.width;
    out.height = view(k).render.height;
  }
  ++next_frame_;
  return frame;
}

}  // namespace cellguard::sim
