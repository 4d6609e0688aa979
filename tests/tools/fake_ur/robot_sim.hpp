#pragma once

#include <map>
#include <optional>
#include <string>

#include "app/robot/ur/rtde_protocol.hpp"
#include "tests/tools/fake_ur/event_log.hpp"
#include "tests/tools/fake_ur/options.hpp"
#include "tests/tools/fake_ur/trajectory.hpp"

namespace cellguard::fake_ur {

/// The controller fake_ur pretends to be: RTDE input registers, a program that plays the
/// trajectory the way cellguard_permit.script lets a real program move, the safety and robot
/// modes, and the dashboard's program state. Trajectory time advances (at the speed slider's
/// fraction) only while the program plays, no protective stop is active, the permit bit is 1,
/// the halt register is 0 and the heartbeat register changed within 1/watchdog_hz; otherwise
/// the robot holds its pose. Unlike a real watchdog set to "stop", motion resumes once the
/// heartbeat changes again, so a test can see both transitions. Single-threaded.
class RobotSim {
 public:
  RobotSim(const Options& options, Trajectory trajectory, EventLog& log);

  /// The type of an RTDE input / output field, or nullopt when this controller has none.
  static std::optional<robot::rtde::ValueType> inputType(const std::string& name);
  static std::optional<robot::rtde::ValueType> outputType(const std::string& name);

  void setInput(const std::string& name, const robot::rtde::Value& value);
  robot::rtde::Value output(const std::string& name) const;

  /// Advances the program by `dt` [s] of controller time.
  void tick(double dt);

  /// Answers one dashboard line (without the newline).
  std::string dashboard(const std::string& line);

  /// Writes a log line with the common fields permit, heartbeat, halt, traj_t, moving.
  void log(const std::string& kind, nlohmann::json fields = nlohmann::json::object());

 private:
  std::string blockReason() const;
  void setMoving(bool moving, const std::string& reason);

  Options options_;
  Trajectory trajectory_;
  EventLog& log_;
  std::map<std::string, robot::rtde::Value> inputs_;
  double traj_t_;
  bool moving_ = false;
  std::string stop_reason_ = "start";
  bool protective_stop_ = false;
  bool protective_stop_done_ = false;
  std::string program_ = "PLAYING";  ///< PLAYING, PAUSED or STOPPED
  std::int32_t last_heartbeat_ = 0;
  double heartbeat_changed_ = -1e9;  ///< [s, log clock]
};

}  // namespace cellguard::fake_ur
