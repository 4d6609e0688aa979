#include "app/live/factory.hpp"

#include <algorithm>
#include <stdexcept>

#include "app/live/replay_source.hpp"
#include "app/live/sim_source.hpp"

#ifdef CELLGUARD_HAVE_UR
#include "app/robot/ur/ur_link.hpp"
#endif
#ifdef CELLGUARD_HAVE_MODBUS
#include "app/robot/modbus/modbus_link.hpp"
#endif
#ifdef CELLGUARD_HAVE_ROS1
#include "app/ros1/ros1_link.hpp"
#include "app/ros1/ros1_source.hpp"
#endif
#ifdef CELLGUARD_HAVE_ROS2
#include "app/ros2/ros2_link.hpp"
#include "app/ros2/ros2_source.hpp"
#endif
#ifdef CELLGUARD_HAVE_OPENNI2
#include "app/sensors/openni2/openni2_source.hpp"
#endif

namespace cellguard::live {
namespace {

/// "kind:rest" split at the first colon; rest may be empty.
std::pair<std::string, std::string> split(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return {spec, ""};
  return {spec.substr(0, colon), spec.substr(colon + 1)};
}

/// "PATH@max" -> (PATH, unpaced).
std::pair<std::string, bool> pacing(const std::string& rest) {
  const std::string suffix = "@max";
  if (rest.size() > suffix.size() &&
      rest.compare(rest.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return {rest.substr(0, rest.size() - suffix.size()), false};
  }
  return {rest, true};
}

// Unused when the build has every optional part.
[[noreturn, maybe_unused]] void missing(const std::string& spec, const char* what,
                                        const char* packages) {
  throw std::invalid_argument("'" + spec + "': this build of cellguard has no " + what +
                              " support; install " + packages +
                              " (scripts/setup does) and rebuild");
}

int port(const std::string& spec, const std::string& text) {
  std::size_t used = 0;
  int p = -1;
  try {
    p = std::stoi(text, &used);
  } catch (const std::exception&) {
  }
  if (used != text.size() || p < 1 || p > 65535) {
    throw std::invalid_argument("'" + spec + "': expected a port 1..65535, got '" + text + "'");
  }
  return p;
}

}  // namespace

std::string sourceForms() {
  return "replay:DATASET[@max], sim:SCENARIO[@max], openni2[:URI], ros1:DEPTH_TOPIC, "
         "ros2:DEPTH_TOPIC";
}

std::string linkForms() {
  return "none, ur:HOST[:RTDE_PORT[:DASHBOARD_PORT]], modbus:PORT, ros1, ros2";
}

std::unique_ptr<FrameSource> makeSource(const std::string& spec, const config::CellConfig& cell,
                                        const MonitorClock& clock, double run_duration) {
  const auto [kind, rest] = split(spec);
  if ((kind == "replay" || kind == "sim") && !rest.empty()) {
    const auto [path, paced] = pacing(rest);
    if (kind == "replay") return std::make_unique<ReplaySource>(path, cell, paced, clock);
    return std::make_unique<SimSource>(path, cell, paced, clock, run_duration);
  }
  if (kind == "openni2") {
#ifdef CELLGUARD_HAVE_OPENNI2
    return sensors::makeOpenNi2Source(rest, cell.cameras.at(0), cell.live, clock);
#else
    missing(spec, "OpenNI2", "libopenni2-dev");
#endif
  }
  if (kind == "ros1" && !rest.empty()) {
#ifdef CELLGUARD_HAVE_ROS1
    return ros1::makeRos1Source(rest, cell.cameras.at(0), cell.live, clock);
#else
    missing(spec, "ROS 1", "ros-core-dev libroscpp-dev libsensor-msgs-dev");
#endif
  }
  if (kind == "ros2" && !rest.empty()) {
#ifdef CELLGUARD_HAVE_ROS2
    return ros2::makeRos2Source(rest, cell.cameras.at(0), cell.live, clock);
#else
    missing(spec, "ROS 2", "cyclonedds-dev cyclonedds-tools");
#endif
  }
  throw std::invalid_argument("--source '" + spec + "': expected one of " + sourceForms());
}

std::unique_ptr<RobotLink> makeLink(const std::string& spec, const config::CellConfig& cell,
                                    const MonitorClock& clock) {
  const auto [kind, rest] = split(spec);
  if (spec == "none") return nullptr;
  if (kind == "ur" && !rest.empty()) {
#ifdef CELLGUARD_HAVE_UR
    return robot::makeUrLink(robot::parseUrAddress(rest), cell.live, clock);
#else
    missing(spec, "Universal Robots", "(nothing: a configuration error)");
#endif
  }
  if (kind == "modbus" && !rest.empty()) {
    const int p = port(spec, rest);
#ifdef CELLGUARD_HAVE_MODBUS
    return robot::makeModbusLink(p, cell.live, clock);
#else
    (void)p;
    missing(spec, "Modbus", "libmodbus-dev");
#endif
  }
  if (spec == "ros1") {
#ifdef CELLGUARD_HAVE_ROS1
    return ros1::makeRos1Link(cell.live, clock, cell.workspace.grid);
#else
    missing(spec, "ROS 1", "ros-core-dev libroscpp-dev libsensor-msgs-dev");
#endif
  }
  if (spec == "ros2") {
#ifdef CELLGUARD_HAVE_ROS2
    return ros2::makeRos2Link(cell.live, clock, cell.workspace.grid);
#else
    missing(spec, "ROS 2", "cyclonedds-dev cyclonedds-tools");
#endif
  }
  throw std::invalid_argument("--robot '" + spec + "': expected one of " + linkForms());
}

std::vector<std::unique_ptr<RobotLink>> makeLinks(const std::vector<std::string>& specs,
                                                  const config::CellConfig& cell,
                                                  const MonitorClock& clock) {
  if (specs.size() > 1 && std::find(specs.begin(), specs.end(), "none") != specs.end()) {
    std::string all;
    for (const std::string& s : specs) all += (all.empty() ? "" : ", ") + s;
    throw std::invalid_argument(
        "--robot none means no robot link; it cannot be given together "
        "with other links (got " +
        all + ")");
  }
  std::vector<std::unique_ptr<RobotLink>> links;
  std::string joints_from;  // the spec of the link that provides the joints
  for (const std::string& spec : specs) {
    std::unique_ptr<RobotLink> link = makeLink(spec, cell, clock);
    if (!link) continue;
    if (link->providesJoints() && !joints_from.empty()) {
      throw std::invalid_argument("--robot '" + joints_from + "' and --robot '" + spec +
                                  "' both provide the robot's joints; give only one of them");
    }
    if (link->providesJoints()) joints_from = spec;
    links.push_back(std::move(link));
  }
  return links;
}

}  // namespace cellguard::live
