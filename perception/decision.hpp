#pragma once

#include <optional>
#include <string>
#include <vector>

#include "perception/safety_state.hpp"

namespace cellguard::perception {

/// What the decision knows about one change region (a cluster of changed cells).
struct RegionFacts {
  bool in_danger = false;        ///< a cell in Z_d, or it reaches a live footprint from outside Z_r
  bool robot_zone_only = false;  ///< every cell in Z_r (with the live footprints)
  bool runs_into_unseen_danger = false;  ///< it or a neighbour is unknown and joined to Z_d
  bool press = false;                    ///< it presses a virtual button
  /// The robot's own doing explains every cell: the top of the object it set down, the surface
  /// it uncovered where it picked one up, or what its resting arm hid while learning.
  bool explained_by_robot = false;
  bool still = false;  ///< present and still for `still_time`
  /// It can be an object put down: wholly on the table, off the workspace border, no higher
  /// than `max_object_height`, and not near a region that is none of these (an arm, a body).
  bool object_like = false;
};

/// What the decision knows about the frame as a whole. Every field defaults to "nothing wrong";
/// the monitor fills each one from its own check.
struct FrameFacts {
  /// The frame could not be evaluated (bad or repeated frame, watchdog, stale or unknown
  /// joints): this reason halts and nothing else is looked at.
  std::optional<Reason> not_evaluated;
  std::string not_evaluated_detail;
  /// The frame came after a gap longer than the watchdog limit: it is looked at, and halts.
  bool frame_late = false;
  /// The monitor cannot work (camera moved, background mismatch, STOP obstructed): FAULT.
  std::optional<Reason> fault;
  std::string fault_detail;
  /// The robot is doing the work: it may move (RUN, or a robot that obeys no monitor) and it
  /// acted (its joints moved, it picked up or released an object) within release_settle. Only
  /// then are changes inside Z_r the robot's doing.
  bool robot_working = false;
  bool blind_danger = false;  ///< invalid depth persists in Z_d, or a blind patch as large
                              ///< as the detection capability touches a change or Z_d's edge
  bool zone_outside_grid = false;
  /// A camera of several failed and the cameras still working do not see every Z_d cell seen
  /// while learning (a failed camera that moved sets `fault` instead).
  bool camera_lost = false;
  /// zones.mode speed_separation: a change is nearer the robot than a standing robot's
  /// protective separation (v_h·T_r + C + Z).
  bool separation_lost = false;  ///< Z_r ∪ Z_d reaches the grid's edge: part of it is unwatched
  std::vector<RegionFacts> regions;
};

/// What happens to one change region.
enum class RegionOutcome {
  kHumanZone,    ///< wholly in Z_h (or a button press there): recorded in M_h, no effect
  kRobotsDoing,  ///< in Z_r while the robot works: the model takes it
  kConfirmable,  ///< a still object meeting the danger zone: offered for ENABLE+CONFIRM
  kHalts,        ///< anything else meeting Z_d, Z_r or unseen Z_d: a HALT reason
};
const char* toString(RegionOutcome outcome);

/// The decision's findings for one frame.
struct Judgement {
  std::vector<RegionOutcome> outcomes;  ///< one per FrameFacts::regions
  std::vector<Reason> halt_reasons;     ///< every HALT/FAULT condition, in rule order
  std::optional<Reason> fault;          ///< set: the state becomes FAULT
  bool confirm_needed = false;          ///< some region is kConfirmable
  /// ENABLE+GO may resume: evaluated, no HALT reason and nothing waiting for CONFIRM.
  bool danger_clear = false;
  /// ENABLE+CONFIRM may resume: as danger_clear once the confirmable regions are accepted.
  bool clear_after_confirm = false;
};

/// The rule for one region (docs/monitor.md, "The decision").
RegionOutcome classify(const RegionFacts& region, bool robot_working);
/// The decision for one frame: HALT reasons, confirm requests and the clear flags. A plain
/// function of its input: no state, no side effects.
Judgement judge(const FrameFacts& facts);
/// The verdict the state machine applies for a judgement (`detail` is recorded in the event).
FrameVerdict verdictOf(const Judgement& judgement, std::string detail);

}  // namespace cellguard::perception
