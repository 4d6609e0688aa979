#pragma once

// The danger zone's sizing configuration, plain data (cellguard_config_types):
// perception/separation.hpp holds the computations that use it.

#include <string>

namespace cellguard::perception {

/// How the danger zone keeps a person and the moving robot apart (`zones.mode`).
enum class ZoneMode {
  kFixed,            ///< Z_d is a ring of width Δω; anything in it halts (the paper's model)
  kSpeedSeparation,  ///< as kFixed, and per frame the allowed speed fraction (ISO/TS 15066 S_p)
};

/// "fixed" or "speed_separation".
inline const char* toString(ZoneMode mode) {
  return mode == ZoneMode::kSpeedSeparation ? "speed_separation" : "fixed";
}
/// Parses "fixed" / "speed_separation"; false (mode unchanged) for anything else.
inline bool parseZoneMode(const std::string& name, ZoneMode& mode) {
  if (name == "fixed") {
    mode = ZoneMode::kFixed;
  } else if (name == "speed_separation") {
    mode = ZoneMode::kSpeedSeparation;
  } else {
    return false;
  }
  return true;
}

/// The timing and stopping data that size the danger zone (ISO 13855: S = K·T + C, plus the
/// robot's stopping distance and the calibration's position uncertainty; ISO/TS 15066 S_p in
/// kSpeedSeparation mode). The cell file's `separation:` section; the frame period comes from
/// the camera's rate.
struct SeparationConfig {
  ZoneMode mode = ZoneMode::kFixed;
  double camera_latency = 0.1;       ///< [s] from exposure to the frame's arrival at the monitor
  double processing = 0.003;         ///< [s] the monitor's per-frame budget (its p99 target)
  double link_latency = 0.008;       ///< [s] from the decision to the controller acting (one RTDE
                                     ///< cycle at 125 Hz)
  double robot_stop_time = 0.0;      ///< [s] from the stop command to standstill; 0 = from the
                                     ///< stopping table of the robot model at max_tool_speed
  double robot_stop_distance = 0.0;  ///< [m] the robot's travel while stopping; 0 = from the table
  double max_tool_speed = 0.25;      ///< [m/s] tool and elbow speed limit the controller's safety
                                     ///< configuration enforces
  double approach_speed = 1.6;       ///< K [m/s]: 1.6 walking, 2.0 hands (ISO 13855). A floor on
                                     ///< the K of ISO 13855's 2000/1600 rule: K = max(rule, this)
  double position_uncertainty = 0.02;  ///< [m] calibration error of the zones' position (Z_r)
  double deceleration = 1.0;           ///< [m/s²] the robot's braking, for kSpeedSeparation
};

}  // namespace cellguard::perception
