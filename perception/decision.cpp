// The safety decision, written to be read: every rule is one line below, in the order the
// docs list them (docs/monitor.md, "The decision"). No SIMD and no bit tricks here; the
// per-cell work that produces the facts lives in the monitor's stages.

#include "perception/decision.hpp"

#include <utility>

namespace cellguard::perception {

const char* toString(RegionOutcome outcome) {
  switch (outcome) {
    case RegionOutcome::kHumanZone:
      return "human zone";
    case RegionOutcome::kRobotsDoing:
      return "robot's doing";
    case RegionOutcome::kConfirmable:
      return "confirmable";
    case RegionOutcome::kHalts:
      return "halts";
  }
  return "?";
}

RegionOutcome classify(const RegionFacts& r, bool robot_working) {
  // Rule 5: unseen danger is tested before anything is excused, also inside Z_r; only an
  // object that the robot's own doing explains cell by cell may lie next to unseen cells.
  const bool explained = r.robot_zone_only && r.explained_by_robot && r.object_like;
  const bool meets_danger = r.in_danger || (r.runs_into_unseen_danger && !explained);
  // Rule 3: a change inside Z_r is the robot's doing only while the robot works.
  if (r.robot_zone_only && !meets_danger && !r.press && robot_working) {
    return RegionOutcome::kRobotsDoing;
  }
  if (!meets_danger && !r.robot_zone_only) return RegionOutcome::kHumanZone;
  // Rule 1: only what can be an object put down, still for the still time, is offered.
  if (r.still && r.object_like && !r.press) return RegionOutcome::kConfirmable;
  return RegionOutcome::kHalts;
}

namespace {

// The HALT reason a halting region gives: the most specific first.
Reason haltReasonOf(const RegionFacts& r) {
  if (r.in_danger) return Reason::kIntrusion;
  if (r.runs_into_unseen_danger) return Reason::kUnseenIntrusion;
  return Reason::kChangeInRobotZone;
}

void addOnce(std::vector<Reason>& reasons, Reason reason) {
  for (const Reason r : reasons) {
    if (r == reason) return;
  }
  reasons.push_back(reason);
}

}  // namespace

Judgement judge(const FrameFacts& facts) {
  Judgement j;
  if (facts.not_evaluated) {  // nothing vouched for: halt, look no further
    j.halt_reasons.push_back(*facts.not_evaluated);
    return j;
  }
  for (const RegionFacts& region : facts.regions) {
    const RegionOutcome outcome = classify(region, facts.robot_working);
    j.outcomes.push_back(outcome);
    if (outcome == RegionOutcome::kHalts) addOnce(j.halt_reasons, haltReasonOf(region));
    if (outcome == RegionOutcome::kConfirmable) j.confirm_needed = true;
  }
  if (facts.frame_late) addOnce(j.halt_reasons, Reason::kWatchdog);
  if (facts.blind_danger) addOnce(j.halt_reasons, Reason::kBlindDangerZone);
  if (facts.zone_outside_grid) addOnce(j.halt_reasons, Reason::kZoneOutsideGrid);
  if (facts.separation_lost) addOnce(j.halt_reasons, Reason::kSeparationLost);
  if (facts.camera_lost) addOnce(j.halt_reasons, Reason::kCameraFault);
  if (facts.fault) {
    j.fault = facts.fault;
    addOnce(j.halt_reasons, *facts.fault);
  }
  j.clear_after_confirm = j.halt_reasons.empty();
  j.danger_clear = j.clear_after_confirm && !j.confirm_needed;
  return j;
}

FrameVerdict verdictOf(const Judgement& j, std::string detail) {
  FrameVerdict v;
  v.fault = j.fault.has_value();
  if (j.fault) v.fault_reason = *j.fault;
  v.halt = !j.halt_reasons.empty();
  if (v.halt) v.halt_reason = j.halt_reasons.front();
  v.confirm_needed = j.confirm_needed;
  v.detail = std::move(detail);
  return v;
}

}  // namespace cellguard::perception
