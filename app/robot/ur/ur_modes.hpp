#pragma once

#include <cstdint>
#include <string>

/// Names of the UR controller's mode codes as RTDE reports them (URCL ur/datatypes.h; the
/// ur_dashboard_msgs SafetyMode message).
namespace cellguard::robot {

constexpr std::int32_t kRobotModeRunning = 7;
constexpr std::int32_t kSafetyModeNormal = 1;
constexpr std::int32_t kSafetyModeProtectiveStop = 3;

/// robot_mode: -1 NO_CONTROLLER, 0 DISCONNECTED, 1 CONFIRM_SAFETY, 2 BOOTING, 3 POWER_OFF,
/// 4 POWER_ON, 5 IDLE, 6 BACKDRIVE, 7 RUNNING, 8 UPDATING_FIRMWARE; others "UNKNOWN(n)".
std::string robotModeName(std::int32_t mode);
/// safety_mode: 1 NORMAL, 2 REDUCED, 3 PROTECTIVE_STOP, 4 RECOVERY, 5 SAFEGUARD_STOP,
/// 6 SYSTEM_EMERGENCY_STOP, 7 ROBOT_EMERGENCY_STOP, 8 VIOLATION, 9 FAULT, 10 VALIDATE_JOINT_ID,
/// 11 UNDEFINED_SAFETY_MODE, 12 AUTOMATIC_MODE_SAFEGUARD_STOP,
/// 13 SYSTEM_THREE_POSITION_ENABLING_STOP; others "UNKNOWN(n)".
std::string safetyModeName(std::int32_t mode);
/// runtime_state: 0 STOPPING, 1 STOPPED, 2 PLAYING, 3 PAUSING, 4 PAUSED, 5 RESUMING.
std::string runtimeStateName(std::uint32_t state);

}  // namespace cellguard::robot
