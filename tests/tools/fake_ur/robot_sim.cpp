#include "tests/tools/fake_ur/robot_sim.hpp"

#include <algorithm>
#include <cctype>

#include "app/robot/ur/ur_modes.hpp"

namespace cellguard::fake_ur {

namespace {

using robot::rtde::Value;
using robot::rtde::ValueType;

/// Index N of "<prefix>N" when 0 <= N < limit, else -1.
int registerIndex(const std::string& name, const std::string& prefix, int limit) {
  if (name.rfind(prefix, 0) != 0) return -1;
  const std::string digits = name.substr(prefix.size());
  if (digits.empty() || digits.size() > 3 ||
      digits.find_first_not_of("0123456789") != std::string::npos) {
    return -1;
  }
  const int n = std::stoi(digits);
  return n < limit ? n : -1;
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

}  // namespace

RobotSim::RobotSim(const Options& options, Trajectory trajectory, EventLog& log)
    : options_(options),
      trajectory_(std::move(trajectory)),
      log_(log),
      traj_t_(trajectory_.startTime()) {}

std::optional<ValueType> RobotSim::inputType(const std::string& name) {
  if (registerIndex(name, "input_int_register_", 48) >= 0) return ValueType::kInt32;
  if (registerIndex(name, "input_bit_register_", 128) >= 0) return ValueType::kBool;
  if (registerIndex(name, "input_double_register_", 48) >= 0) return ValueType::kDouble;
  if (name == "speed_slider_mask") return ValueType::kUint32;
  if (name == "speed_slider_fraction") return ValueType::kDouble;
  if (name == "standard_digital_output_mask" || name == "standard_digital_output") {
    return ValueType::kUint8;
  }
  return std::nullopt;
}

std::optional<ValueType> RobotSim::outputType(const std::string& name) {
  static const std::map<std::string, ValueType> types = {
      {"timestamp", ValueType::kDouble},
      {"actual_q", ValueType::kVector6d},
      {"actual_qd", ValueType::kVector6d},
      {"target_q", ValueType::kVector6d},
      {"robot_mode", ValueType::kInt32},
      {"safety_mode", ValueType::kInt32},
      {"safety_status_bits", ValueType::kUint32},
      {"robot_status_bits", ValueType::kUint32},
      {"runtime_state", ValueType::kUint32},
      {"speed_scaling", ValueType::kDouble},
      {"target_speed_fraction", ValueType::kDouble}};
  const auto it = types.find(name);
  if (it == types.end()) return std::nullopt;
  return it->second;
}

void RobotSim::setInput(const std::string& name, const Value& value) {
  inputs_[name] = value;
  if (name == "input_int_register_" + std::to_string(options_.heartbeat_register)) {
    const auto hb = std::get<std::int32_t>(value);
    if (hb != last_heartbeat_) heartbeat_changed_ = log_.now();
    last_heartbeat_ = hb;
  }
}

Value RobotSim::output(const std::string& name) const {
  const double speed = [&] {
    const auto mask = inputs_.find("speed_slider_mask");
    const auto frac = inputs_.find("speed_slider_fraction");
    if (mask == inputs_.end() || frac == inputs_.end() ||
        !(std::get<std::uint32_t>(mask->second) & 1u)) {
      return 1.0;
    }
    return std::clamp(std::get<double>(frac->second), 0.0, 1.0);
  }();
  if (name == "timestamp") return log_.now();
  if (name == "actual_q" || name == "target_q") return trajectory_.at(traj_t_);
  if (name == "actual_qd") {
    auto v = trajectory_.velocityAt(traj_t_);
    for (auto& x : v) x = moving_ ? x * speed : 0.0;
    return v;
  }
  if (name == "robot_mode") return robot::kRobotModeRunning;
  if (name == "safety_mode") {
    return protective_stop_ ? robot::kSafetyModeProtectiveStop : robot::kSafetyModeNormal;
  }
  if (name == "safety_status_bits") return std::uint32_t{protective_stop_ ? 1u << 2 : 1u};
  if (name == "robot_status_bits") return std::uint32_t{program_ == "PLAYING" ? 3u : 1u};
  if (name == "runtime_state") {
    return std::uint32_t{program_ == "PLAYING" ? 2u : program_ == "PAUSED" ? 4u : 1u};
  }
  return speed;  // speed_scaling, target_speed_fraction
}

static bool readBit(const std::map<std::string, Value>& inputs, const std::string& name) {
  const auto it = inputs.find(name);
  return it != inputs.end() && std::get<bool>(it->second);
}

static std::int32_t readInt(const std::map<std::string, Value>& inputs, const std::string& name) {
  const auto it = inputs.find(name);
  return it == inputs.end() ? 0 : std::get<std::int32_t>(it->second);
}

std::string RobotSim::blockReason() const {
  if (protective_stop_) return "protective_stop";
  if (program_ != "PLAYING") return program_ == "PAUSED" ? "paused" : "stopped";
  if (options_.own_program) return traj_t_ >= trajectory_.endTime() ? "end" : "";
  if (log_.now() - heartbeat_changed_ > 1.0 / options_.watchdog_hz) return "watchdog";
  if (!readBit(inputs_, "input_bit_register_" + std::to_string(options_.permit_bit))) {
    return "permit";
  }
  if (readInt(inputs_, "input_int_register_" + std::to_string(options_.halt_register)) != 0) {
    return "halt_register";
  }
  if (traj_t_ >= trajectory_.endTime()) return "end";
  return {};
}

void RobotSim::setMoving(bool moving, const std::string& reason) {
  if (moving == moving_ && reason == stop_reason_) return;
  const bool changed = moving != moving_;
  moving_ = moving;
  stop_reason_ = reason;
  if (changed) log("state", {{"event", moving ? "moving" : "stopped"}, {"reason", reason}});
}

void RobotSim::tick(double dt) {
  const std::string reason = blockReason();
  setMoving(reason.empty(), reason);
  if (!moving_) return;
  const double speed = std::get<double>(output("speed_scaling"));
  traj_t_ = std::min(traj_t_ + dt * speed, trajectory_.endTime());
  if (options_.protective_stop_at >= 0 && !protective_stop_done_ &&
      traj_t_ >= options_.protective_stop_at) {
    traj_t_ = std::max(trajectory_.startTime(), options_.protective_stop_at);
    protective_stop_ = protective_stop_done_ = true;
    log("state", {{"event", "protective_stop"}});
    setMoving(false, "protective_stop");
  }
}

std::string RobotSim::dashboard(const std::string& raw) {
  const std::string cmd = lower(trim(raw));
  std::string reply;
  if (cmd == "pause") {
    reply = program_ == "PLAYING" ? "Pausing program" : "Failed to execute: pause";
    if (program_ == "PLAYING") program_ = "PAUSED";
  } else if (cmd == "stop") {
    program_ = "STOPPED";
    reply = "Stopped";
  } else if (cmd == "play") {  // a person at the pendant; cellguard never sends it
    program_ = "PLAYING";
    reply = "Starting program";
  } else if (cmd == "robotmode") {
    reply = "Robotmode: RUNNING";
  } else if (cmd == "safetymode" || cmd == "safetystatus") {
    const std::string mode = protective_stop_ ? "PROTECTIVE_STOP" : "NORMAL";
    reply = (cmd == "safetymode" ? "Safetymode: " : "Safetystatus: ") + mode;
  } else if (cmd == "programstate") {
    reply = program_ + " cellguard.urp";
  } else if (cmd == "unlock protective stop") {
    protective_stop_ = false;
    reply = "Protective stop releasing";
  } else if (cmd == "quit") {
    reply = "Disconnected";
  } else {
    reply = "could not understand: '" + trim(raw) + "'";
  }
  log("dashboard", {{"command", trim(raw)}, {"reply", reply}});
  return reply;
}

void RobotSim::log(const std::string& kind, nlohmann::json fields) {
  fields["permit"] =
      readBit(inputs_, "input_bit_register_" + std::to_string(options_.permit_bit)) ? 1 : 0;
  fields["heartbeat"] = last_heartbeat_;
  fields["halt"] = readInt(inputs_, "input_int_register_" + std::to_string(options_.halt_register));
  fields["traj_t"] = traj_t_;
  fields["moving"] = moving_;
  fields["program"] = program_;
  log_.write(kind, std::move(fields));
}

}  // namespace cellguard::fake_ur
