#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cellguard::perception {

/// The monitor's verdict on whether the robot may move (paper, section 4.1; fail safe, manual
/// restart).
enum class SafetyState {
  kRun,          ///< the robot may move
  kHalt,         ///< stopped by the monitor; only ENABLE+GO with a clear danger zone resumes
  kWaitConfirm,  ///< stopped: still changes meet the danger zone; ENABLE+CONFIRM accepts them
  kStop,         ///< stopped by the operator (STOP); only ENABLE+GO with a clear danger zone
  kFault,        ///< the monitor cannot work (camera moved, background mismatch, STOP
                 ///< obstructed): fix the cause and restart
};

/// Why a transition (or a refusal) happened.
enum class Reason {
  kStartup,             ///< the monitor starts halted; nothing moves before ENABLE+GO
  kLearning,            ///< the background is being learnt from an empty cell
  kIntrusion,           ///< a change cluster touches Z_d
  kUnseenIntrusion,     ///< a change cluster continues into unknown/robot-hidden cells of Z_d
  kBlindDangerZone,     ///< invalid depth persists inside Z_d
  kWatchdog,            ///< no frame for longer than the watchdog limit
  kFrozenFrame,         ///< the same frame content or timestamp repeated
  kBadFrame,            ///< a frame of the wrong size or camera
  kStaleJointState,     ///< the joint reading is older than the frame by more than the limit
  kUnknownPose,         ///< no valid joint reading, or an unknown carried object
  kCameraMoved,         ///< too much of the static scene changed at once
  kStillRegion,         ///< a still change region meets Z_d and must be confirmed
  kStopCommand,         ///< STOP pressed (button or another input)
  kResume,              ///< ENABLE+GO with a clear danger zone
  kConfirmed,           ///< ENABLE+CONFIRM accepted the highlighted regions
  kDangerZoneNotClear,  ///< a command was refused: the danger zone is not clear
  kButton,              ///< a virtual button was pressed (held for its debounce time)
  kChangeInRobotZone,   ///< a change in Z_r while the robot stands (HALT, WAIT_CONFIRM or its
                        ///< joints still): not the robot's doing
  kZoneOutsideGrid,     ///< Z_r ∪ Z_d reaches the workspace grid's edge: part of it is unwatched
  kBackgroundMismatch,  ///< a loaded background does not match what the camera sees (FAULT)
  kButtonObstructed,    ///< a virtual button covered longer than its obstruction time
  kStopObstructed,      ///< the STOP button is obstructed: the operator cannot stop (FAULT)
  kSeparationLost,      ///< speed and separation: a change is closer to the robot than even a
                        ///< standing robot's protective separation
  kCameraFault,  ///< one of several cameras failed (no, frozen or bad frames, blind, moved): it
                 ///< is left out; a HALT reason when the others do not see all of Z_d it saw
};

const char* toString(SafetyState state);
const char* toString(Reason reason);

/// An operator command, from the virtual buttons or any other input (AR headset, web page,
/// physical button). Inputs other than the table buttons must do their own enabling-device
/// check (e.g. a two-hand or hold-to-run control) before they send kResume or kConfirm.
enum class CommandKind {
  kStop,     ///< STOP: acts at once, in any state but FAULT
  kResume,   ///< ENABLE+GO: leave HALT/STOP/WAIT_CONFIRM when the danger zone is clear
  kConfirm,  ///< ENABLE+CONFIRM: accept the highlighted regions into the model
};
const char* toString(CommandKind kind);

struct Command {
  CommandKind kind = CommandKind::kStop;
  std::string source = "buttons";  ///< who sent it, recorded in the event ("buttons", "hololens")
};

/// One entry of the event log (every HALT, confirm, press and fault): a state transition, a refusal
/// or a button press.
struct Event {
  SafetyState from = SafetyState::kHalt;
  SafetyState to = SafetyState::kHalt;  ///< equal to `from` for presses and refusals
  Reason reason = Reason::kStartup;
  std::uint64_t frame = 0;  ///< the frame that caused it (for commands: the last frame seen)
  double time = 0.0;        ///< monitor clock [s]
  std::string detail;       ///< human-readable specifics (button, source, counts)
};

/// What one frame says, for the state machine.
struct FrameVerdict {
  bool fault = false;  ///< the monitor cannot work (camera moved, ...): FAULT
  Reason fault_reason = Reason::kCameraMoved;
  bool halt = false;  ///< any HALT condition this frame
  Reason halt_reason = Reason::kIntrusion;
  bool confirm_needed = false;  ///< only still, confirmable regions meet Z_d
  std::string detail;
};

/// RUN / HALT / WAIT_CONFIRM / STOP / FAULT. Every transition appends an Event. Nothing leaves
/// a stopped state except a command; FAULT is final for this monitor instance.
class SafetyStateMachine {
 public:
  SafetyState state() const { return state_; }

  /// Applies a frame's verdict: FAULT beats HALT beats WAIT_CONFIRM; RUN is never entered here.
  void onFrame(const FrameVerdict& verdict, std::uint64_t frame, double time,
               std::vector<Event>& events);
  /// Applies a command. `danger_clear`: the latest frame was fully evaluated, fresh, and (for
  /// kConfirm: after accepting the highlighted regions) nothing meets Z_d. Returns false when
  /// refused (a kDangerZoneNotClear event is appended) or without effect.
  bool onCommand(const Command& command, bool danger_clear, std::uint64_t frame, double time,
                 std::vector<Event>& events);
  /// Records a non-transition event (button press) in the current state.
  void note(Reason reason, std::uint64_t frame, double time, std::string detail,
            std::vector<Event>& events) const;

 private:
  void go(SafetyState to, Reason reason, std::uint64_t frame, double time, std::string detail,
          std::vector<Event>& events);

  SafetyState state_ = SafetyState::kHalt;
};

}  // namespace cellguard::perception
