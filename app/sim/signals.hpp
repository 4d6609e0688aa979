#pragma once

#include <map>
#include <string>

namespace cellguard::sim {

/// Named events that synchronise the robot's script, the person's script and a driver (the
/// study's operator model): a robot waypoint or a person action raises one, another waits for
/// it. A signal stays raised for the rest of the run; raising it again keeps its first time.
class SignalBoard {
 public:
  /// Raises `name` at time `t` [s] (simulation time).
  void raise(const std::string& name, double t) { raised_.emplace(name, t); }
  bool raised(const std::string& name) const { return raised_.count(name) > 0; }
  /// When `name` was first raised [s]; negative when it has not been.
  double time(const std::string& name) const {
    const auto it = raised_.find(name);
    return it == raised_.end() ? -1.0 : it->second;
  }

 private:
  std::map<std::string, double> raised_;
};

}  // namespace cellguard::sim
