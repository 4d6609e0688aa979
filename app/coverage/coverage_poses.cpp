#include "app/coverage/coverage_poses.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/sim/scripted_trajectory.hpp"

namespace cellguard::app::coverage {
namespace {

constexpr double kPi = 3.14159265358979323846;

double jointStep(const geometry::JointVector& a, const geometry::JointVector& b) {
  double step = 0.0;
  for (size_t j = 0; j < a.size(); ++j) step = std::max(step, std::abs(b[j] - a[j]));
  return step;
}

geometry::JointVector lerp(const geometry::JointVector& a, const geometry::JointVector& b,
                           double t) {
  geometry::JointVector q{};
  for (size_t j = 0; j < a.size(); ++j) q[j] = a[j] + t * (b[j] - a[j]);
  return q;
}

std::string formatJoints(const geometry::JointVector& q) {
  std::ostringstream out;
  out.precision(3);
  out << "[";
  for (size_t j = 0; j < q.size(); ++j) out << (j ? ", " : "") << q[j];
  out << "]";
  return out.str();
}

}  // namespace

CoveragePoses defaultPoses() {
  CoveragePoses out;
  out.rest = config::RobotScriptConfig{}.start;
  out.q.push_back(out.rest);
  out.carried.emplace_back();
  for (int i = 0; i < kPanSamples; ++i) {
    geometry::JointVector q = out.rest;
    q[0] = out.rest[0] - kPi + 2.0 * kPi * i / kPanSamples;
    out.q.push_back(q);
    out.carried.emplace_back();
  }
  out.description = "rest " + formatJoints(out.rest) + " rad (the scenarios' default start) + " +
                    std::to_string(kPanSamples) +
                    " poses turning the shoulder pan over 360° in 5° steps, the arm in its rest "
                    "bend, nothing carried (give --scenario FILE to use a robot program)";
  return out;
}

CoveragePoses scenarioPoses(const config::ScenarioConfig& scenario,
                            const geometry::RobotModel& robot) {
  const sim::RobotMotionConfig motion = sim::resolveTrajectory(scenario, robot);
  CoveragePoses out;
  out.rest = motion.start;
  out.q.push_back(out.rest);
  out.carried.emplace_back();
  // The path start -> waypoint 0 -> ..., with what the gripper holds on each segment.
  std::vector<geometry::JointVector> nodes{motion.start};
  std::vector<std::string> held;
  std::vector<double> length{0.0};
  std::string carrying;
  for (const sim::Waypoint& w : motion.waypoints) {
    held.push_back(carrying);
    length.push_back(length.back() + jointStep(nodes.back(), w.q));
    nodes.push_back(w.q);
    if (w.release) carrying.clear();
    if (!w.attach.empty()) carrying = w.attach;
  }
  const double total = length.back();
  if (total > 0.0) {
    size_t seg = 0;
    for (int i = 0; i < kTrajectorySamples; ++i) {
      const double s = total * i / (kTrajectorySamples - 1);
      while (seg + 2 < length.size() && length[seg + 1] < s) ++seg;
      const double span = length[seg + 1] - length[seg];
      const double t = span > 0.0 ? std::clamp((s - length[seg]) / span, 0.0, 1.0) : 1.0;
      out.q.push_back(lerp(nodes[seg], nodes[seg + 1], t));
      out.carried.push_back(held[seg]);
    }
  }
  std::ostringstream d;
  d << "rest " << formatJoints(out.rest) << " rad (robot.start of " << scenario.source.string()
    << ") + " << out.q.size() - 1 << " poses along its " << motion.waypoints.size()
    << " waypoints, evenly spaced in joint space, with the objects the robot carries";
  out.description = d.str();
  return out;
}

std::vector<geometry::RobotBody> bodiesOf(const CoveragePoses& poses,
                                          const geometry::RobotModel& robot,
                                          const config::CellConfig& cell) {
  std::vector<geometry::RobotBody> out;
  out.reserve(poses.q.size());
  for (size_t i = 0; i < poses.q.size(); ++i) {
    const geometry::ObjectConfig* object = nullptr;
    for (const auto& o : cell.objects) {
      if (i < poses.carried.size() && o.name == poses.carried[i]) object = &o;
    }
    out.push_back(robot.bodyAt(poses.q[i], object));
  }
  return out;
}

}  // namespace cellguard::app::coverage
