#include "perception/safety_state.hpp"

#include <utility>

namespace cellguard::perception {

const char* toString(SafetyState state) {
  switch (state) {
    case SafetyState::kRun:
      return "RUN";
    case SafetyState::kHalt:
      return "HALT";
    case SafetyState::kWaitConfirm:
      return "WAIT_CONFIRM";
    case SafetyState::kStop:
      return "STOP";
    case SafetyState::kFault:
      return "FAULT";
  }
  return "?";
}

const char* toString(Reason reason) {
  switch (reason) {
    case Reason::kStartup:
      return "startup";
    case Reason::kLearning:
      return "learning background";
    case Reason::kIntrusion:
      return "change in danger zone";
    case Reason::kUnseenIntrusion:
      return "change runs into unseen danger zone";
    case Reason::kBlindDangerZone:
      return "invalid depth persists in danger zone";
    case Reason::kWatchdog:
      return "watchdog: no frame";
    case Reason::kFrozenFrame:
      return "frozen frame";
    case Reason::kBadFrame:
      return "bad frame";
    case Reason::kStaleJointState:
      return "stale joint state";
    case Reason::kUnknownPose:
      return "unknown robot pose";
    case Reason::kCameraMoved:
      return "camera moved";
    case Reason::kStillRegion:
      return "still region meets danger zone";
    case Reason::kStopCommand:
      return "stop";
    case Reason::kResume:
      return "resume (enable+go)";
    case Reason::kConfirmed:
      return "confirmed (enable+confirm)";
    case Reason::kDangerZoneNotClear:
      return "refused: danger zone not clear";
    case Reason::kButton:
      return "button";
    case Reason::kChangeInRobotZone:
      return "change in robot zone while the robot stands";
    case Reason::kZoneOutsideGrid:
      return "zone reaches the grid edge";
    case Reason::kBackgroundMismatch:
      return "background does not match the scene";
    case Reason::kButtonObstructed:
      return "button obstructed";
    case Reason::kStopObstructed:
      return "stop button obstructed";
    case Reason::kCameraFault:
      return "camera fault";
    case Reason::kSeparationLost:
      return "protective separation lost";
  }
  return "?";
}

const char* toString(CommandKind kind) {
  switch (kind) {
    case CommandKind::kStop:
      return "stop";
    case CommandKind::kResume:
      return "resume";
    case CommandKind::kConfirm:
      return "confirm";
  }
  return "?";
}

void SafetyStateMachine::go(SafetyState to, Reason reason, std::uint64_t frame, double time,
                            std::string detail, std::vector<Event>& events) {
  events.push_back({state_, to, reason, frame, time, std::move(detail)});
  state_ = to;
}

void SafetyStateMachine::note(Reason reason, std::uint64_t frame, double time, std::string detail,
                              std::vector<Event>& events) const {
  events.push_back({state_, state_, reason, frame, time, std::move(detail)});
}

void SafetyStateMachine::onFrame(const FrameVerdict& v, std::uint64_t frame, double time,
                                 std::vector<Event>& events) {
  if (state_ == SafetyState::kFault) return;
  if (v.fault) {
    go(SafetyState::kFault, v.fault_reason, frame, time, v.detail, events);
    return;
  }
  const bool moving = state_ == SafetyState::kRun || state_ == SafetyState::kWaitConfirm;
  if (v.halt) {
    if (moving) go(SafetyState::kHalt, v.halt_reason, frame, time, v.detail, events);
    return;
  }
  if (v.confirm_needed && state_ == SafetyState::kRun) {
    go(SafetyState::kWaitConfirm, Reason::kStillRegion, frame, time, v.detail, events);
  }
}

bool SafetyStateMachine::onCommand(const Command& c, bool danger_clear, std::uint64_t frame,
                                   double time, std::vector<Event>& events) {
  if (state_ == SafetyState::kFault) return false;
  const std::string source = std::string(toString(c.kind)) + " from " + c.source;
  if (c.kind == CommandKind::kStop) {
    if (state_ == SafetyState::kStop) return false;
    go(SafetyState::kStop, Reason::kStopCommand, frame, time, source, events);
    return true;
  }
  const bool resumes = c.kind == CommandKind::kResume ? state_ != SafetyState::kRun
                                                      : state_ == SafetyState::kWaitConfirm;
  if (!resumes) return c.kind == CommandKind::kConfirm;
  if (!danger_clear) {
    note(Reason::kDangerZoneNotClear, frame, time, source, events);
    return false;
  }
  go(SafetyState::kRun, c.kind == CommandKind::kResume ? Reason::kResume : Reason::kConfirmed,
     frame, time, source, events);
  return true;
}

}  // namespace cellguard::perception
