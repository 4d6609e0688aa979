#pragma once

#include "app/sim/simulator.hpp"
#include "config/cell_config.hpp"

namespace cellguard::sim {

/// How the stand-in restarts after the person was in the danger zone.
enum class Restart {
  /// As the real monitor (manual restart): the robot stays stopped until the danger zone is
  /// clear and the operator presses ENABLE together with GO.
  kManual,
  /// The robot resumes by itself once the person has left the danger zone (an upper bound on
  /// what any restart rule allows; for comparisons).
  kAutomatic,
};

/// A truth-based stand-in for the monitor, so that closed-loop scenarios run without the
/// monitor's perception: the robot may move unless the truth says the person is in the danger
/// zone, or STOP was pressed, or (Restart::kManual) the person was in the danger zone since the
/// last restart. A restart is ENABLE and GO held together for their debounce time (two hands),
/// with the person out of the danger zone. It sees the truth, not the depth image, so it has no
/// false halts and no detection delay.
class StandInController {
 public:
  /// `start_halted`: like the monitor, which starts in HALT, nothing moves before the first
  /// ENABLE+GO (Restart::kManual only); false lets the robot move from the first frame.
  explicit StandInController(const config::CellConfig& cell, Restart restart = Restart::kManual,
                             bool start_halted = false);

  /// The command for the next frame period, from this frame's truth.
  RobotCommand decide(const FrameTruth& truth);
  /// STOP pressed and not yet restarted.
  bool stopped() const { return stopped_; }
  /// Halted by a danger-zone intrusion and not yet restarted (Restart::kManual only).
  bool halted() const { return halted_; }

 private:
  /// Seconds the named kind of button has been held beyond its debounce time; negative while it
  /// is not held or not yet for its debounce time.
  double heldFor(perception::ButtonKind kind, const FrameTruth& truth, double& since) const;

  const config::CellConfig& cell_;
  Restart restart_;
  bool stopped_ = false;
  bool halted_ = false;
  double stop_since_ = -1.0;
  double go_since_ = -1.0;
  double enable_since_ = -1.0;
};

}  // namespace cellguard::sim
