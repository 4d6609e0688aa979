#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace cellguard::study {

/// A duration drawn from a log-normal distribution: positive, skewed to the long side as task
/// times are. `median` [s] and `sigma`, the standard deviation of its logarithm (0.25 puts about
/// two draws in three within ×0.78..×1.28 of the median).
struct Duration {
  double median = 1.0;  ///< [s] > 0
  double sigma = 0.25;  ///< of ln(duration), >= 0
};

/// The operator of the study (docs/study.md states where each number comes from). Speeds are
/// drawn once per seed (one operator per seed), the work times once per action.
struct OperatorModel {
  double walk_speed = 1.3;             ///< [m/s] mean comfortable walking speed of adults
  double walk_speed_sd = 0.1;          ///< [m/s] between operators
  double hand_speed = 0.8;             ///< [m/s] mean hand speed of deliberate work movements
  double hand_speed_sd = 0.1;          ///< [m/s] between operators
  Duration pick_part{0.8, 0.25};       ///< grasp a rocker arm, screw or nut in the tray
  Duration fit_rocker_arm{2.5, 0.30};  ///< seat one rocker arm on its stud (Task 1)
  Duration insert_screw{3.0, 0.30};    ///< start and run in one frame screw by hand (Task 3)
  Duration guide_shaft{6.0, 0.30};     ///< position the shaft the robot holds (Task 4, shared)
  Duration place_shaft_by_hand{14.0, 0.30};  ///< lift and position the 4.3 kg shaft (fenced)
  Duration insert_nut{2.5, 0.30};            ///< start and run in one nut (Task 5)
  Duration notice{1.0, 0.40};                ///< from the projected status changing to acting on it
  Duration grab_switch{0.8, 0.25};           ///< take the dead man's switch and press it (fenced)
};

/// How many parts each task has (paper, section 5.1: 8 rocker arms, 4 frame screws; the nuts
/// are not counted there: 4 assumed).
constexpr int kRockerArms = 8;
constexpr int kFrameScrews = 4;
constexpr int kNuts = 4;

/// One operator's draws for one seed. Every mode of a seed uses the same draws (common random
/// numbers), so that the modes differ by how the work is organised, not by luck.
struct OperatorDraws {
  double walk_speed = 1.3;  ///< [m/s]
  double hand_speed = 0.8;  ///< [m/s]
  std::array<double, kRockerArms> pick_arm{}, fit_arm{};
  std::array<double, kFrameScrews> pick_screw{}, insert_screw{};
  std::array<double, kNuts> pick_nut{}, insert_nut{};
  double guide_shaft = 6.0;
  double place_shaft_by_hand = 14.0;
  /// Reaction times, used in order as the operator reacts to the status (its own stream: a
  /// mode that reacts more often does not shift the work times).
  std::vector<double> notice;
  double grab_switch = 0.8;
};

/// Draws an operator for `seed` (std::mt19937_64, a fixed order of draws: the same seed gives
/// the same operator on every machine up to libm's last bit). Speeds are clamped to a plausible
/// band (walk 0.9-1.8 m/s, hand 0.4-1.4 m/s).
OperatorDraws drawOperator(const OperatorModel& model, std::uint64_t seed);

}  // namespace cellguard::study
