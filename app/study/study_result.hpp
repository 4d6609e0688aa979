#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cellguard::study {

/// How the engine assembly is run (docs/study.md).
enum class Mode {
  kFenced,       ///< the paper's baseline: the operator 4 m away while the robot moves, a dead
                 ///< man's switch, Task 4 by hand after the robot brings the shaft
  kShared,       ///< cellguard's monitor in the loop, the operator beside the moving robot
  kSharedIdeal,  ///< the same operator with a perfect monitor (the simulator's truth)
};

/// "fenced", "shared", "shared_ideal": the JSON keys and the command's words.
const char* modeName(Mode mode);

/// The five sub-tasks of the paper's engine assembly (section 5.1).
constexpr int kTaskCount = 5;
/// "Task 1: 8 rocker arms (H)" ... for tables and plots.
const char* taskLabel(int task);

/// One run of the assembly: one mode, one seed, one variant of the cell.
struct RunResult {
  Mode mode = Mode::kFenced;
  int seed = 0;
  std::string variant = "nominal";  ///< "nominal", or a sensitivity point such as "speed 0.75"
  double robot_speed_scale = 1.0;   ///< the robot's nominal speed × this
  double danger_margin_m = 0.0;     ///< Δω of the run's cell [m]
  bool finished = false;            ///< the last nut went in and the robot is back at standby
  std::string failure;              ///< why not, when not finished (e.g. "stalled in HALT")
  double total_time_s = 0.0;        ///< the operator's first move on Task 1 to the end [s]
  double idle_time_s = 0.0;         ///< in that span, the time the robot's joints stood still [s]
  double robot_moving_s = 0.0;      ///< in that span, the time they moved [s]
  /// Each sub-task's duration [s] (start to end, docs/study.md says where each starts and
  /// ends); NaN when the run did not reach it.
  std::array<double, kTaskCount> task_s{};
  int halts = 0;              ///< transitions from RUN to a state that stops the robot
  int confirm_requests = 0;   ///< WAIT_CONFIRM onsets (shared: the monitor's; others 0)
  int restarts = 0;           ///< times the operator went to the buttons to restart the robot
  int intrusions = 0;         ///< truth intervals of the person in the danger zone
  int missed_intrusions = 0;  ///< of them, intervals in which the robot was never stopped
  int false_halts = 0;  ///< halts with nobody touching Z_d or Z_r (truth) within 1 s either side
  int contacts = 0;     ///< onsets of the person touching the moving robot (truth, 3-D)
  double min_distance_m = 0.0;  ///< smallest 3-D person–robot distance while it moved [m]
  std::uint64_t frames = 0;     ///< frames simulated
  double wall_s = 0.0;          ///< computing time of the run [s]
};

/// The study's settings, for the report.
struct StudyInfo {
  int seeds = 10;
  int sensitivity_seeds = 3;           ///< seeds per sensitivity point
  std::vector<double> speed_scales;    ///< the robot-speed sweep (the nominal 1 among them)
  std::vector<double> danger_margins;  ///< the Δω sweep [m] (the cell's own among them)
  double nominal_danger_margin = 0.0;  ///< the cell's Δω [m]
  std::string cell;                    ///< the cell file
  std::string version;                 ///< cellguard's version
  double wall_s = 0.0;                 ///< the whole study's computing time [s]
};

/// Everything a study ran: the nominal runs (variant "nominal", every mode and seed) and the
/// sensitivity runs (the other variants).
struct StudyResult {
  StudyInfo info;
  std::vector<RunResult> runs;
};

}  // namespace cellguard::study
