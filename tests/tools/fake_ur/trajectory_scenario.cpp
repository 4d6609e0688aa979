#include <stdexcept>

#include "app/sim/simulator.hpp"
#include "config/scenario.hpp"
#include "tests/tools/fake_ur/trajectory.hpp"

namespace cellguard::fake_ur {

Trajectory Trajectory::fromScenario(const std::string& path) {
  sim::SimOptions o;
  o.render = false;  // joints only
  sim::Simulator simulator(config::loadScenario(path), o);
  Trajectory traj;
  while (!simulator.done()) {
    for (const auto& r : simulator.step().joint_readings) {
      if (!traj.rows_.empty() && !(r.timestamp > traj.rows_.back().t)) continue;
      Row row{r.timestamp, {}};
      for (int j = 0; j < 6; ++j)
        row.q[static_cast<std::size_t>(j)] = r.q[static_cast<std::size_t>(j)];
      traj.rows_.push_back(row);
    }
  }
  if (traj.rows_.empty()) throw std::runtime_error(path + ": the scenario gives no joint readings");
  return traj;
}

}  // namespace cellguard::fake_ur
