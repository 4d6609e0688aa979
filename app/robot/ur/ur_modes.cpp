#include "app/robot/ur/ur_modes.hpp"

namespace cellguard::robot {

namespace {
std::string unknown(long long code) { return "UNKNOWN(" + std::to_string(code) + ")"; }
}  // namespace

std::string robotModeName(std::int32_t mode) {
  static const char* const names[] = {
      "NO_CONTROLLER", "DISCONNECTED", "CONFIRM_SAFETY", "BOOTING", "POWER_OFF",
      "POWER_ON",      "IDLE",         "BACKDRIVE",      "RUNNING", "UPDATING_FIRMWARE"};
  if (mode < -1 || mode > 8) return unknown(mode);
  return names[mode + 1];
}

std::string safetyModeName(std::int32_t mode) {
  static const char* const names[] = {"NORMAL",
                                      "REDUCED",
                                      "PROTECTIVE_STOP",
                                      "RECOVERY",
                                      "SAFEGUARD_STOP",
                                      "SYSTEM_EMERGENCY_STOP",
                                      "ROBOT_EMERGENCY_STOP",
                                      "VIOLATION",
                                      "FAULT",
                                      "VALIDATE_JOINT_ID",
                                      "UNDEFINED_SAFETY_MODE",
                                      "AUTOMATIC_MODE_SAFEGUARD_STOP",
                                      "SYSTEM_THREE_POSITION_ENABLING_STOP"};
  if (mode < 1 || mode > 13) return unknown(mode);
  return names[mode - 1];
}

std::string runtimeStateName(std::uint32_t state) {
  static const char* const names[] = {"STOPPING", "STOPPED", "PLAYING",
                                      "PAUSING",  "PAUSED",  "RESUMING"};
  if (state > 5) return unknown(state);
  return names[state];
}

}  // namespace cellguard::robot
