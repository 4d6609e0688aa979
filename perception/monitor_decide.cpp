// Step 7 of the per-frame path: gather the frame's facts from the stages, hand them to the
// decision (perception/decision.cpp), apply its verdict and the operator's commands. Every
// region is judged before anything may update the model (HALT first).

#include <string>

#include "perception/monitor_impl.hpp"

namespace cellguard::perception {

namespace {

// "2 cluster(s) in Z_d; 1 cluster(s) run into unseen Z_d; " for the event log.
std::string regionDetail(const FrameFacts& facts, const Judgement& j) {
  int intrusions = 0, unseen = 0, robot_zone = 0;
  for (size_t k = 0; k < j.outcomes.size(); ++k) {
    if (j.outcomes[k] != RegionOutcome::kHalts) continue;
    const RegionFacts& f = facts.regions[k];
    intrusions += f.in_danger ? 1 : 0;
    unseen += !f.in_danger && f.runs_into_unseen_danger ? 1 : 0;
    robot_zone += !f.in_danger && !f.runs_into_unseen_danger ? 1 : 0;
  }
  std::string d;
  if (intrusions) d += std::to_string(intrusions) + " cluster(s) in Z_d; ";
  if (unseen) d += std::to_string(unseen) + " cluster(s) run into unseen Z_d; ";
  if (robot_zone) d += std::to_string(robot_zone) + " cluster(s) in Z_r while the robot stands; ";
  return d;
}

}  // namespace

void Monitor::Impl::gatherFacts(double t, FrameFacts& facts, std::string& detail, FrameResult& r) {
  const BackgroundModel& bg = model.model();
  const bool may_move = machine.state() == SafetyState::kRun || !setup.robot_obeys;
  facts.robot_working = may_move && robot.actedWithin(t, setup.monitor.confirm.release_settle);
  facts.zone_outside_grid = robot.zoneAtGridEdge();
  if (facts.zone_outside_grid) detail += "Z_r or Z_d reaches the grid's edge; ";
  if (const std::optional<SpeedSeparationInput> pair = ssmPair(r)) {
    facts.separation_lost = separationLost(*pair);
    if (facts.separation_lost) {
      detail += "a change " + std::to_string(r.min_distance) + " m from the robot; ";
    }
  }
  scene.scan(robot.zones(), bg, current, changes.wide_changes, changes.wide_count);
  scene.judge(robot.zones(), changes.clusters, facts, detail, r);
  cameras.judge(robot.zones(), bg, facts, detail, machine, r);
  std::string mismatch;
  if (model.loadedMismatch(changes.clusters, robot, mismatch)) {
    facts.fault = Reason::kBackgroundMismatch;
    facts.fault_detail = mismatch;
  }
  PanelOutput buttons;
  is_press.assign(static_cast<size_t>(changes.clusters.count), 0);
  panel.update(changes.clusters, current.height, bg.heights(), t, is_press, buttons);
  for (const std::string& name : buttons.obstructed) {
    machine.note(Reason::kButtonObstructed, r.frame, t, name + " covered too long: no command",
                 r.events);
  }
  if (buttons.stop_obstructed && !facts.fault) {
    facts.fault = Reason::kStopObstructed;
    facts.fault_detail = "the STOP button is covered: the operator could not stop the robot";
  }
  pending_presses = std::move(buttons.presses);
  pending_commands = std::move(buttons.commands);
  regions.assess(t, changes.clusters, changes.changed, current, bg, robot, scene, is_press, r,
                 facts);
}

void Monitor::Impl::decide(FrameFacts& facts, std::string detail, FrameResult& r) {
  const Judgement j = judge(facts);
  r.evaluated = true;
  r.halt_reasons = j.halt_reasons;
  r.confirm_requests = regions.confirmRequests(j, changes.clusters, current);
  detail = regionDetail(facts, j) + detail;
  if (j.fault) detail += facts.fault_detail;
  if (!j.fault && j.halt_reasons.empty() && j.confirm_needed) {
    detail = std::to_string(r.confirm_requests.size()) + " still region(s) in Z_d";
  }
  machine.onFrame(verdictOf(j, detail), r.frame, r.timestamp, r.events);
  for (const std::string& name : pending_presses) {
    machine.note(Reason::kButton, r.frame, r.timestamp, name, r.events);
  }
  memory.judgement = j;
  memory.requests = r.confirm_requests;
  memory.evaluated = true;
  memory.last_frame = r.frame;
  memory.last_time = r.timestamp;
  for (const Command& c : pending_commands) applyCommand(c, r.timestamp, r.events);
}

void Monitor::Impl::decideUnevaluated(const FrameFacts& facts, FrameResult& r) {
  memory.evaluated = false;
  if (!facts.not_evaluated) return;  // a repeat below the frozen-frame limit: nothing new
  const Judgement j = judge(facts);
  r.halt_reasons = j.halt_reasons;
  machine.onFrame(verdictOf(j, facts.not_evaluated_detail), r.frame, r.timestamp, r.events);
}

void Monitor::Impl::applyCommand(const Command& c, double t, std::vector<Event>& events) {
  bool clear = memory.evaluated && memory.judgement.danger_clear;
  if (c.kind == CommandKind::kConfirm && memory.evaluated && !memory.requests.empty()) {
    accept_cells.clear();
    accept_heights.clear();
    for (const ConfirmRequest& q : memory.requests) {
      for (const int cell : q.cells) {
        accept_cells.push_back(cell);
        accept_heights.push_back(current.height[static_cast<size_t>(cell)]);
      }
    }
    model.accept(accept_cells, accept_heights, cameras);
    machine.note(Reason::kConfirmed, memory.last_frame, t,
                 std::to_string(memory.requests.size()) + " region(s), " +
                     std::to_string(accept_cells.size()) + " cells accepted from " + c.source,
                 events);
    memory.requests.clear();
    clear = memory.judgement.clear_after_confirm;
    memory.judgement.danger_clear = clear;
  }
  machine.onCommand(c, clear, memory.last_frame, t, events);
}

}  // namespace cellguard::perception
