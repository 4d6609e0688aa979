#include "app/sim/scripted_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "app/sim/ik.hpp"
#include "config/config_error.hpp"

namespace cellguard::sim {
namespace {

std::string key(size_t i, const char* field) {
  return "robot.trajectory[" + std::to_string(i) + "]." + field;
}

double largestDelta(const geometry::JointVector& a, const geometry::JointVector& b) {
  double m = 0.0;
  for (size_t j = 0; j < 6; ++j) m = std::max(m, std::abs(a[j] - b[j]));
  return m;
}

}  // namespace

RobotMotionConfig resolveTrajectory(const config::ScenarioConfig& scenario,
                                    const geometry::RobotModel& robot) {
  const auto& script = scenario.robot;
  const std::string file = scenario.source.string();
  RobotMotionConfig m;
  m.start = script.start;
  m.repeat = script.repeat;
  m.stop_time = script.stop_time;
  m.resume_time = script.resume_time;
  const double vmax = robot.dimensions().max_joint_speed;
  geometry::JointVector prev = script.start;
  for (size_t i = 0; i < script.trajectory.size(); ++i) {
    const auto& w = script.trajectory[i];
    Waypoint wp;
    if (w.has_q) {
      wp.q = w.q;
    } else {
      const auto q =
          solveToolDown(robot, w.tool, w.tool_yaw, prev, {w.tool_tilt[0], w.tool_tilt[1]});
      if (!q) throw config::ConfigError(file, key(i, "tool"), "out of reach of the arm");
      wp.q = *q;
    }
    const double delta = largestDelta(prev, wp.q);
    if (w.speed > 0.0) {
      if (w.speed > vmax)
        throw config::ConfigError(file, key(i, "speed"),
                                  "above the arm's joint speed limit of " + std::to_string(vmax));
      wp.duration = std::max(delta / (w.speed * (1.0 - m.accel_fraction)), 0.05);
    } else {
      wp.duration = w.duration;
      const double peak = peakJointSpeed(prev, wp.q, wp.duration, m.accel_fraction);
      if (peak > vmax)
        throw config::ConfigError(file, key(i, "duration"),
                                  "too short: peak joint speed " + std::to_string(peak) +
                                      " rad/s exceeds the limit of " + std::to_string(vmax));
    }
    wp.dwell = w.dwell;
    wp.attach = w.attach;
    wp.release = w.release;
    wp.signal = w.signal;
    wp.wait = w.wait;
    m.waypoints.push_back(wp);
    prev = wp.q;
  }
  if (m.repeat && !m.waypoints.empty() &&
      peakJointSpeed(prev, m.waypoints[0].q, m.waypoints[0].duration, m.accel_fraction) > vmax)
    throw config::ConfigError(file, key(0, "duration"),
                              "too short for the repeat segment from the last waypoint");
  return m;
}

}  // namespace cellguard::sim
