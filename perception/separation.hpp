#pragma once

#include <string>
#include <vector>

#include "geometry/robot_body.hpp"
#include "perception/change_detection.hpp"
#include "perception/separation_config.hpp"

namespace cellguard::perception {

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
  double reaction_time = 0.0;   ///< T_r [s]: camera latency + frame period + processing + link
  double stop_time = 0.0;       ///< T_s [s]
  double total_time = 0.0;      ///< T = T_r + T_s [s]
  double approach_speed = 0.0;  ///< K used [m/s] (ISO 13855's 2000/1600 rule)
  double intrusion = 0.0;       ///< C [m]
  double stop_distance = 0.0;   ///< S_s [m]
  double required = 0.0;        ///< S [m]
  double configured = 0.0;      ///< ω + Δω [m]
  bool sufficient = false;      ///< configured >= required
  std::vector<SeparationTerm> terms;  ///< every term, in the order they add up
};

/// The detection capability d [m]: the smallest rod a change must be, lying on the table or
/// reaching in, to be detected anywhere (ISO 13855's d). The largest of: τ (a rod of diameter d
/// lying on the table stands d high and must reach τ), min_change_width rounded to whole cells
/// as the monitor does (its top-down image must hold that square) and the diameter of a disk of
/// min_cluster_size cells (sqrt(4 n / π) · cell_size).
double detectionCapability(const ChangeDetectionConfig& detection, double cell_size);

/// ISO 13855's intrusion distance C [m] for detection capability d [m], orthogonal approach:
/// 8 (d − 14 mm), at least 0, for d <= 40 mm; 850 mm above (to be used with K = 1.6 m/s).
double intrusionDistance(double d);

/// ISO 13855's S = K·T + C [m] with its approach speed rule, for T [s] and C [m]: K = 2.0 m/s
/// and S >= 0.1 m; if that S exceeds 0.5 m, K = 1.6 m/s and S >= 0.5 m; d > 40 mm uses K = 1.6.
/// `floor_speed` [m/s] (SeparationConfig::approach_speed) raises K to at least that value.
/// Returns S; `k_used` gets the K of the result [m/s].
double iso13855Distance(double total_time, double intrusion, bool coarse, double floor_speed,
                        double& k_used);

/// Everything requiredSeparation() needs besides SeparationConfig.
struct SeparationInputs {
  geometry::RobotConfig robot;       ///< model for the stopping table (geometry/ur_stopping.hpp)
  ChangeDetectionConfig detection;   ///< τ, min_change_width, min_cluster_size → d
  double cell_size = 0.01;           ///< the workspace grid's cell edge [m]
  double frame_period = 1.0 / 30.0;  ///< the slowest camera's 1 / rate_hz [s]
  double robot_margin = 0.10;        ///< ω [m]
  double danger_margin = 0.25;       ///< Δω [m]
};

/// The separation the danger zone must give (ISO 13855 with the robot's own travel):
///   T_r = camera_latency + frame period + processing + link_latency
///   T   = T_r + T_s                     (T_s: robot_stop_time, or UR's table when 0)
///   S   = K·T + C + S_s + max_tool_speed·T_r + position_uncertainty
/// with K and the floor of K·T + C from iso13855Distance(), C from intrusionDistance(d) and S_s
/// robot_stop_distance (or the table's when 0). Compared with ω + Δω. Every term is in `terms`.
/// Throws std::invalid_argument when a stopping figure is 0 and the model has no table entry
/// (the e-Series), naming the key to state.
SeparationReport requiredSeparation(const SeparationConfig& config, const SeparationInputs& in);

/// The one-line account of an undersized zone: what ω + Δω leave of the required S, the terms
/// of S and the shortfall. Empty when the report is sufficient.
std::string undersizedMessage(const SeparationReport& report, double robot_margin,
                              double danger_margin);

/// One human–robot pair for speed and separation monitoring (ISO/TS 15066), all SI units.
struct SpeedSeparationInput {
  double distance = 0.0;       ///< d: current human–robot distance [m]
  double robot_speed = 0.0;    ///< v_r: robot's speed towards the person now [m/s], >= 0
  double human_speed = 1.6;    ///< v_h [m/s] (SeparationConfig::approach_speed)
  double reaction_time = 0.0;  ///< T_r [s] (SeparationReport::reaction_time)
  double deceleration = 1.0;   ///< a [m/s²], > 0 (SeparationConfig::deceleration)
  double intrusion = 0.0;      ///< C [m]
  double uncertainty = 0.0;    ///< Z [m]: sensing and robot position uncertainty
};

/// The largest robot speed v [m/s] that keeps S_p(v) = v_h (T_r + v/a) + v T_r + v²/(2a) + C + Z
/// within d (ISO/TS 15066 with T_s = v/a, S_s = v²/(2a)):
///   v_max = sqrt(v_h² + (a T_r)² − 2a(C + Z) + 2a d) − (a T_r + v_h),
/// or 0 when that is negative (separationLost()).
double maxSeparationSpeed(const SpeedSeparationInput& in);

/// The share of the current speed the robot may keep, clamp(v_max / v_r, 0, 1); 1 when v_r is
/// (nearly) 0 and the separation holds, 0 when it is lost.
double allowedSpeedFraction(const SpeedSeparationInput& in);

/// True when even a standing robot cannot keep the separation: d < v_h T_r + C + Z. The monitor
/// halts then.
bool separationLost(const SpeedSeparationInput& in);

}  // namespace cellguard::perception
