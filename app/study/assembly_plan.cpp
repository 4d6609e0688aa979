#include "app/study/assembly_plan.hpp"

#include <algorithm>
#include <cmath>

#include "app/sim/robot_motion.hpp"
#include "app/sim/scripted_trajectory.hpp"
#include "app/study/operator_model.hpp"
#include "geometry/robot_body.hpp"
#include "geometry/zones.hpp"

namespace cellguard::study {
namespace {

constexpr double kAccelFraction = 0.25;  // RobotMotionConfig's default ramps

// One move of a robot program: a tool position (pointing down) with what happens on arrival.
struct Move {
  Eigen::Vector3d tool;
  std::string attach;
  bool release = false;
  std::string signal;
  std::string wait;
  double dwell = 0.0;
};

Move mv(const Eigen::Vector3d& tool, const std::string& attach = "", bool release = false,
        const std::string& signal = "", const std::string& wait = "", double dwell = 0.0) {
  Move m;
  m.tool = tool;
  m.attach = attach;
  m.release = release;
  m.signal = signal;
  m.wait = wait;
  m.dwell = dwell;
  return m;
}

const Eigen::Vector3d kStandby(-0.15, -0.45, 0.40);
const Eigen::Vector3d kFixtureAbove(-0.50, 0.10, 0.35), kFixturePick(-0.50, 0.10, 0.10),
    kFixtureLift(-0.50, 0.10, 0.40);
// The engine block is larger here than in the demo scene (0.60 x 0.58 m against 0.25 x 0.50 m),
// spanning x 0-0.60 and y 0.49-1.07: its far end, where the operator works, stays where the
// demo has it, outside the danger zone of the robot at standby, and the parts the robot sets
// down rest on its top (z 0.20 m) with nothing overhanging a drop: the motor frame (0.40 x 0.30
// x 0.08 m, hanging 0.04 m below the tool) 3 cm in from its near end, within the arm's reach,
// and the shaft (0.56 m long, 0.045 m thick, held at its middle) on the frame. A part left
// floating, or overhanging a drop, shows a flickering edge that the monitor cannot take as still.
const Eigen::Vector3d kEngineCentre(0.30, 0.78, 0.10), kEngineSize(0.60, 0.58, 0.20);
const Eigen::Vector3d kEngineApproach(0.29, 0.63, 0.42), kEnginePlace(0.30, 0.67, 0.28),
    kShaftHold(0.30, 0.67, 0.305);
const Eigen::Vector3d kShaftAbove(-0.20, -0.40, 0.30), kShaftPick(-0.20, -0.40, 0.065),
    kShaftLift(-0.20, -0.40, 0.40), kHome(0.10, -0.10, 0.50);

std::vector<Move> fetchFrame() {
  return {mv(kFixtureAbove), mv(kFixturePick, "motor_frame", false, "", "", 0.5), mv(kFixtureLift)};
}
std::vector<Move> placeFrame() {
  return {mv(kEngineApproach), mv(kEnginePlace, "", true, "", "", 0.5), mv(kEngineApproach),
          mv(kStandby, "", false, signal::kTask2Done)};
}
std::vector<Move> fetchShaft() {
  return {mv(kShaftAbove), mv(kShaftPick, "rocker_shaft", false, "", "", 0.5), mv(kShaftLift)};
}
std::vector<Move> leaveShaft(bool shared) {
  std::vector<Move> m{mv(kEngineApproach)};
  if (shared) {
    // Held in place (force mode in the paper) until the operator has positioned it.
    m.push_back(mv(kShaftHold, "", false, signal::kShaftHeld, signal::kShaftPositioned));
    m.push_back(mv(kShaftHold, "", true, signal::kShaftReleased, "", 0.3));
  } else {
    m.push_back(mv(kShaftHold, "", true, signal::kShaftReleased, "", 0.3));
  }
  m.push_back(mv(kEngineApproach));
  m.push_back(mv(kHome));
  m.push_back(mv(kStandby, "", false, signal::kTask4Done));
  return m;
}

std::vector<Move> program(Mode mode) {
  std::vector<Move> m{mv(kStandby)};
  auto add = [&](const std::vector<Move>& more) { m.insert(m.end(), more.begin(), more.end()); };
  if (mode == Mode::kFenced) {
    // Nothing moves before the operator has left (the switch gates every motion); the robot's
    // work starts on the operator's signal and runs in one go.
    m.front().wait = signal::kTask1Done;
    add(fetchFrame());
    add(placeFrame());
    m.back().wait = signal::kTask3Done;
    add(fetchShaft());
    add(leaveShaft(false));
    return m;
  }
  add(fetchFrame());
  m.push_back(mv(kStandby, "", false, "", signal::kTask1Done));  // the frame fetched ahead
  add(placeFrame());
  add(fetchShaft());
  m.back().wait = signal::kTask3Done;  // the shaft fetched ahead, held up at its rest
  add(leaveShaft(true));
  return m;
}

const geometry::ObjectConfig* object(const config::CellConfig& cell, const std::string& name) {
  for (const auto& o : cell.objects)
    if (o.name == name) return &o;
  return nullptr;
}

// Tool moves to joint waypoints, timed for the speed limit.
std::vector<config::WaypointConfig> timedWaypoints(const config::ScenarioConfig& base,
                                                   const std::vector<Move>& moves,
                                                   double speed_limit) {
  config::ScenarioConfig s = base;
  s.robot.trajectory.clear();
  for (const Move& m : moves) {
    config::WaypointConfig w;
    w.tool = m.tool;
    w.duration = 60.0;  // only to solve the poses; the real timing follows
    s.robot.trajectory.push_back(w);
  }
  const geometry::RobotModel model(base.cell.robot);
  const sim::RobotMotionConfig solved = sim::resolveTrajectory(s, model);
  std::vector<config::WaypointConfig> out;
  geometry::JointVector prev = base.robot.start;
  std::string carried;
  for (size_t i = 0; i < moves.size(); ++i) {
    const Move& m = moves[i];
    config::WaypointConfig w;
    w.has_q = true;
    w.q = solved.waypoints[i].q;
    w.duration =
        segmentTime(model, prev, w.q, object(base.cell, carried), speed_limit, kAccelFraction);
    w.attach = m.attach;
    w.release = m.release;
    w.signal = m.signal;
    w.wait = m.wait;
    w.dwell = m.dwell;
    if (m.release) carried.clear();
    if (!m.attach.empty()) carried = m.attach;
    out.push_back(w);
    prev = w.q;
  }
  return out;
}

// The person's waiting spot: 0.45 m (half a body and a hand's breadth) beyond the farthest
// danger-zone cell in front of the engine of the robot's poses there.
double waitY(const config::ScenarioConfig& s, const std::vector<config::WaypointConfig>& path,
             const AssemblyLayout& layout) {
  const geometry::RobotModel model(s.cell.robot);
  const geometry::WorkspaceGrid grid(s.cell.workspace.grid);
  double far = 0.0;
  std::string carried;
  for (const auto& w : path) {
    if (w.release) carried.clear();
    if (!w.attach.empty()) carried = w.attach;
    const geometry::Zones z =
        geometry::computeZones(grid, model.bodyAt(w.q, object(s.cell, carried)), s.cell.zones);
    for (int i = 0; i < grid.width() * grid.height(); ++i) {
      if (!z.danger.at(i) && !z.robot.at(i)) continue;
      const Eigen::Vector2d c = grid.center(grid.cellAt(i));
      if (std::abs(c.x() - layout.work.x()) < 0.6) far = std::max(far, c.y());
    }
  }
  return std::max(1.95, far + 0.45);
}

void addRockerArms(config::ScenarioConfig& s, AssemblyLayout& layout) {
  for (int i = 0; i < kRockerArms; ++i) {
    config::SceneObjectConfig o;
    o.name = "rocker_arm_" + std::to_string(i + 1);
    o.shape = "box";
    // 3 cm wide side by side: from the second on they form one row, wider than the monitor's
    // 4 cm detection capability, 6 cm tall (the change threshold τ is 4 cm).
    o.size = Eigen::Vector3d(0.03, 0.10, 0.06);
    o.pose.translation() = Eigen::Vector3d(0.195 + 0.03 * i, 1.00, 0.20 + 0.03);
    o.movable = true;
    o.hidden = true;
    s.objects.push_back(o);
    layout.rocker_arms[static_cast<size_t>(i)] = o.name;
  }
}

}  // namespace

double segmentTime(const geometry::RobotModel& model, const geometry::JointVector& from,
                   const geometry::JointVector& to, const geometry::ObjectConfig* carried,
                   double speed_limit, double accel_fraction) {
  constexpr int kSamples = 40;
  auto points = [&](double s) {
    geometry::JointVector q;
    for (size_t j = 0; j < 6; ++j) q[j] = from[j] + s * (to[j] - from[j]);
    const geometry::RobotBody body = model.bodyAt(q, carried);
    std::vector<Eigen::Vector3d> p = body.controlPoints();
    const auto corners = body.objectControlPoints();
    p.insert(p.end(), corners.begin(), corners.end());
    return p;
  };
  // The largest |dp/ds| over the path: the peak speed is that times ds/dt's peak, 1/(T(1-f)).
  double largest = 0.0;
  std::vector<Eigen::Vector3d> prev = points(0.0);
  for (int k = 1; k <= kSamples; ++k) {
    const std::vector<Eigen::Vector3d> next = points(static_cast<double>(k) / kSamples);
    for (size_t i = 0; i < next.size() && i < prev.size(); ++i)
      largest = std::max(largest, (next[i] - prev[i]).norm() * kSamples);
    prev = next;
  }
  return std::max(0.3, largest / ((1.0 - accel_fraction) * speed_limit));
}

config::ScenarioConfig studyScenario(const RunSpec& spec, AssemblyLayout& layout) {
  config::ScenarioConfig s =
      config::loadScenario(config::shippedConfig("../datasets/scenarios/engine_assembly.yaml"));
  s.name = std::string("study_") + modeName(spec.mode) + "_seed" + std::to_string(spec.seed);
  s.seed = spec.seed;
  s.duration = spec.max_duration;
  s.mode = "closed_loop";
  if (spec.danger_margin > 0.0) s.cell.zones.danger_margin = spec.danger_margin;
  for (config::SceneObjectConfig& o : s.objects)
    if (o.name == "engine_block") {
      o.pose.translation() = kEngineCentre;
      o.size = kEngineSize;
    }
  addRockerArms(s, layout);
  const double limit = spec.speed_scale * s.cell.separation.max_tool_speed;
  s.robot.trajectory = timedWaypoints(s, program(spec.mode), limit);
  s.robot.repeat = false;
  layout.wait.y() = waitY(s, s.robot.trajectory, layout);
  layout.screws = {Eigen::Vector3d(0.20, 1.04, 0.30), Eigen::Vector3d(0.40, 1.04, 0.30),
                   Eigen::Vector3d(0.40, 1.01, 0.30), Eigen::Vector3d(0.20, 1.01, 0.30)};
  layout.nuts = {Eigen::Vector3d(0.22, 1.04, 0.30), Eigen::Vector3d(0.40, 1.04, 0.30),
                 Eigen::Vector3d(0.24, 1.02, 0.30), Eigen::Vector3d(0.38, 1.02, 0.30)};
  s.person = config::PersonScriptConfig{};
  s.person.present = true;
  s.person.start = {layout.entrance.x(), layout.entrance.y()};
  s.person.yaw = -1.5708;
  s.faults.clear();
  return s;
}

}  // namespace cellguard::study
