#pragma once

#include <filesystem>
#include <optional>

#include "app/run/runner.hpp"
#include "app/run/summary.hpp"

namespace cellguard::run {

/// Options of an in-memory scenario run (demo, evaluate).
struct ScenarioRunOptions {
  std::optional<double> duration;   ///< [s] default: the scenario's
  std::optional<bool> closed_loop;  ///< default: the scenario's mode
  RunnerOptions runner;
};

/// The outcome of a scenario run.
struct ScenarioResult {
  RunSummary summary;
  std::string mode;  ///< closed_loop or open_loop as run
  int frames_simulated = 0;
};

/// Simulates a scenario and runs the monitor on it in memory, frame by frame: each step's joint
/// readings go to the monitor, then the delivered depth frame with the latest reading (a frame
/// the camera dropped only runs the watchdog). Closed loop: the simulated robot may move in the
/// next period only while the monitor says RUN (through the simulated safety chain, see
/// sim::Simulator). Evaluates against the simulator's truth and writes it, one row per frame, to
/// `sim_truth.csv` in the output folder: frame, timestamp, person_in_danger,
/// danger_overlap_cells, min_distance_xy_m, min_distance_m (3-D; empty without a person),
/// robot_moving, contact, may_move_commanded (the decision made on that frame).
/// Throws config::ConfigError for a bad scenario, std::runtime_error for output failures.
ScenarioResult runScenario(const std::filesystem::path& scenario, ScenarioRunOptions options);

}  // namespace cellguard::run
