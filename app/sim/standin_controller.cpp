#include "app/sim/standin_controller.hpp"

namespace cellguard::sim {

StandInController::StandInController(const config::CellConfig& cell, Restart restart,
                                     bool start_halted)
    : cell_(cell), restart_(restart), halted_(start_halted && restart == Restart::kManual) {}

double StandInController::heldFor(perception::ButtonKind kind, const FrameTruth& truth,
                                  double& since) const {
  double debounce = 0.0;
  bool held = false;
  for (const auto& b : cell_.buttons) {
    if (b.button.kind != kind) continue;
    for (const auto& name : truth.hand_buttons)
      if (name == b.name) {
        held = true;
        debounce = b.button.debounce;
      }
  }
  if (!held) {
    since = -1.0;
    return -1.0;
  }
  if (since < 0.0) since = truth.timestamp;
  return truth.timestamp - since - debounce;
}

RobotCommand StandInController::decide(const FrameTruth& truth) {
  using perception::ButtonKind;
  if (heldFor(ButtonKind::kStop, truth, stop_since_) >= 0.0) stopped_ = true;
  if (truth.person_in_danger && restart_ == Restart::kManual) halted_ = true;
  const double go = heldFor(ButtonKind::kGo, truth, go_since_);
  const double enable = heldFor(ButtonKind::kEnable, truth, enable_since_);
  if (go >= 0.0 && enable >= 0.0 && !truth.person_in_danger) stopped_ = halted_ = false;
  return {!stopped_ && !halted_ && !truth.person_in_danger};
}

}  // namespace cellguard::sim
