#pragma once

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "app/sim/simulator.hpp"
#include "app/study/assembly_plan.hpp"
#include "app/study/operator_model.hpp"

namespace cellguard::study {

/// What the operator sees of the robot's state: the projected status strip (shared modes).
struct Display {
  bool run = true;               ///< RUN: the robot may move
  bool confirm_pending = false;  ///< regions are waiting for ENABLE+CONFIRM
};

/// The operator of the study as a program: the mode's plan of the five sub-tasks as steps
/// (walks, reaches, installs and holds for the drawn durations, signals to the robot, waits for
/// the robot's), and one rule that reacts to the status in the shared modes: whenever the robot
/// is stopped while it has work to do, the operator finishes the step at hand, notices (a drawn
/// reaction time), walks to the buttons and presses ENABLE+CONFIRM when regions wait for a
/// confirm, ENABLE+GO otherwise. In the fenced mode the operator leaves for the dead man's
/// switch 4 m away before each of the robot's tasks and holds it until the robot is done.
///
/// Marks (seconds of simulation time): "start" (the operator at the engine, Task 1 begins),
/// "task1_end" ... "task5_end"; each sub-task runs from the previous mark to its own, so the five
/// add up to the total.
class OperatorAgent {
 public:
  OperatorAgent(Mode mode, const AssemblyLayout& layout, const OperatorDraws& draws);

  /// Called after each simulator step with the status the operator sees: appends the person's
  /// next actions and raises the operator's signals on the simulator's board.
  void update(sim::Simulator& sim, const Display& display);

  bool done() const { return steps_.empty(); }
  /// Restarts in a row that leave the robot stopped before the operator gives up.
  static constexpr int kMaxFutileRestarts = 5;

  /// The operator gave up: the robot stayed stopped through kMaxFutileRestarts restarts in a
  /// row.
  bool stalled() const { return stalled_; }
  /// Fenced: the dead man's switch is held (the robot may move only then).
  bool switchHeld() const { return switch_held_; }
  const std::map<std::string, double>& marks() const { return marks_; }
  int restarts() const { return restarts_; }

 private:
  struct Step {
    enum Kind { kDo, kAwait, kRaise, kMark, kSwitch } kind = kDo;
    std::vector<config::PersonActionConfig> actions;  ///< kDo
    std::string name;                                 ///< kAwait, kRaise: signal; kMark: mark
    bool on = false;                                  ///< kSwitch
    bool restart = false;  ///< part of a restart: the rule does not fire again before it
  };
  void planShared();
  void planFenced();
  void task1();
  void task3();
  void task5();
  config::PersonActionConfig walkTo(const Eigen::Vector2d& to) const;
  void walk(const Eigen::Vector2d& to);
  void add(Step::Kind kind, const std::string& name = {});
  void doActions(std::vector<config::PersonActionConfig> actions);
  config::PersonActionConfig reach(const std::string& hand, const Eigen::Vector3d& to) const;
  config::PersonActionConfig hold(double seconds) const;
  config::PersonActionConfig retract(const std::string& hand) const;
  static bool robotHasWork(const sim::Simulator& sim);
  bool react(sim::Simulator& sim, const Display& display);

  Mode mode_;
  AssemblyLayout layout_;
  OperatorDraws draws_;
  std::deque<Step> steps_;
  bool started_ = false;  // the front kDo step's actions were appended
  bool switch_held_ = false;
  bool stalled_ = false;
  int restarts_ = 0;
  int futile_ = 0;  // restarts since the robot last ran
  size_t next_notice_ = 0;
  std::map<std::string, double> marks_;
};

}  // namespace cellguard::study
