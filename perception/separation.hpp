#pragma once

#include <string>
#include <vector>

#include "perception/change_detection.hpp"

namespace cellguard::perception {

/// How the danger zone keeps a person and the moving robot apart (`zones.mode`).
enum class ZoneMode {
  kFixed,            ///< Z_d is a ring of width Δω; anything in it halts (the paper's model)
  kSpeedSeparation,  ///< as kFixed, and per frame the allowed speed fraction (ISO/TS 15066 S_p)
};

/// The timing and stopping data that size the danger zone (ISO 13855: S = K·T + C, plus the
/// robot's stopping distance and the calibration's position uncertainty; ISO/TS 15066 S_p in
/// kSpeedSeparation mode). The cell file's `separation:` section; the frame period comes from
/// the camera's rate.
struct SeparationConfig {
  ZoneMode mode = ZoneMode::kFixed;
  double camera_latency = 0.1;   ///< [s] from exposure to the frame's arrival at the monitor
  double processing = 0.003;     ///< [s] the monitor's per-frame budget (its p99 target)
  double link_latency = 0.008;   ///< [s] from the decision to the controller acting (one RTDE
                                 ///< cycle at 125 Hz)
  double robot_stop_time = 0.0;  ///< [s] from the stop command to standstill; 0 = from the
                                 ///< stopping table of the robot model at max_tool_speed
  double robot_stop_distance = 0.0;  ///< [m] the robot's travel while stopping; 0 = from the table
  double max_tool_speed = 0.25;  ///< [m/s] tool and elbow speed limit the controller's safety
                                 ///< configuration enforces
  double approach_speed = 1.6;   ///< K [m/s]: 1.6 walking, 2.0 hands (ISO 13855)
  double position_uncertainty = 0.02;  ///< [m] calibration error of the zones' position (Z_r)
  double deceleration = 1.0;           ///< [m/s²] the robot's braking, for kSpeedSeparation
};

/// One term of the separation, for printing and for naming what is missing.
struct SeparationTerm {
  std::string name;    ///< e.g. "K·T (approach during reaction and stopping)"
  double value = 0.0;  ///< [m] or [s] per `unit`
  std::string unit;    ///< "m", "s", "mm"
  std::string source;  ///< where the figure comes from (config key, table, formula)
};

/// The required separation and how it compares with ω + Δω.
struct SeparationReport {
  double detection_capability = 0.0;  ///< d [m]
  double reaction_time = 0.0;  ///< T_r [s]: camera latency + frame period + processing + link
  double stop_time = 0.0;      ///< T_s [s]
  double total_time = 0.0;     ///< T = T_r + T_s [s]
  double approach_speed = 0.0;  ///< K used [m/s] (ISO 13855's 2000/1600 rule)
  double intrusion = 0.0;       ///< C [m]
  double stop_distance = 0.0;   ///< S_s [m]
  double required = 0.0;        ///< S [m]
  double configured = 0.0;      ///< ω + Δω [m]
  bool sufficient = false;      ///< configured >= required
  std::vector<SeparationTerm> terms;  ///< every term, in the order they add up
};

}  // namespace cellguard::perception
