#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "app/study/assembly_plan.hpp"
#include "app/study/operator_model.hpp"
#include "app/study/study_result.hpp"

namespace cellguard::study {

/// Runs the engine assembly once in closed-loop simulation: the simulator steps at the camera's
/// rate; the mode's controller decides each frame (shared: cellguard's monitor on the rendered
/// depth, through a run::Runner whose outputs go to `out` when it is not empty; shared_ideal:
/// the truth-based stand-in with the manual restart; fenced: the dead man's switch); the
/// operator model acts on what the status shows. Ends when the operator has finished Task 5 and
/// the robot its program, when the operator gives up (stalled) or at spec.max_duration.
/// Throws config::ConfigError when the shipped scenario cannot be loaded.
RunResult runAssembly(const RunSpec& spec, const OperatorModel& model,
                      const std::filesystem::path& out = {});

/// How a study runs.
struct StudyOptions {
  int seeds = 10;             ///< seeds 1..seeds, every mode
  int sensitivity_seeds = 3;  ///< seeds per sensitivity point (at most `seeds`); 0: none
  std::vector<double> speed_scales{0.5, 0.75, 1.0};  ///< share of the cell's speed limit
  std::vector<double> danger_margins{};  ///< Δω [m]; empty: the cell's, +0.1 and +0.2 m
  int jobs = 0;                          ///< worker threads; 0: the machine's cores
  std::filesystem::path out;             ///< per-run monitor outputs under out/runs/ (shared)
  OperatorModel model;
};

/// Runs every mode for every seed, then the sensitivity points, on `jobs` threads; `progress`
/// (may be empty) is called from the workers, serialised, after each run with the runs done,
/// the runs in all and the run's result.
StudyResult runStudy(const StudyOptions& options,
                     const std::function<void(int, int, const RunResult&)>& progress = {});

}  // namespace cellguard::study
