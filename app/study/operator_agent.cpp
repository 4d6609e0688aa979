#include "app/study/operator_agent.hpp"

#include <algorithm>

namespace cellguard::study {
namespace {

constexpr double kEnterAfter = 2.0;  // [s] the monitor learns the empty cell first (1 s)

}  // namespace

OperatorAgent::OperatorAgent(Mode mode, const AssemblyLayout& layout, const OperatorDraws& draws)
    : mode_(mode), layout_(layout), draws_(draws) {
  doActions({hold(kEnterAfter)});
  steps_.back().restart = true;  // nobody reacts to the status before entering the cell
  if (mode_ == Mode::kFenced)
    planFenced();
  else
    planShared();
}

config::PersonActionConfig OperatorAgent::reach(const std::string& hand,
                                                const Eigen::Vector3d& to) const {
  config::PersonActionConfig a;
  a.type = "reach";
  a.hand = hand;
  a.to = to;
  a.speed = draws_.hand_speed;
  return a;
}

config::PersonActionConfig OperatorAgent::hold(double seconds) const {
  config::PersonActionConfig a;
  a.type = "hold";
  a.duration = seconds;
  return a;
}

config::PersonActionConfig OperatorAgent::retract(const std::string& hand) const {
  config::PersonActionConfig a;
  a.type = "retract";
  a.hand = hand;
  a.speed = draws_.hand_speed;
  return a;
}

void OperatorAgent::add(Step::Kind kind, const std::string& name) {
  Step s;
  s.kind = kind;
  s.name = name;
  steps_.push_back(s);
}

void OperatorAgent::doActions(std::vector<config::PersonActionConfig> actions) {
  Step s;
  s.kind = Step::kDo;
  s.actions = std::move(actions);
  steps_.push_back(s);
}

config::PersonActionConfig OperatorAgent::walkTo(const Eigen::Vector2d& to) const {
  config::PersonActionConfig a;
  a.type = "walk";
  a.to_xy = {to.x(), to.y()};
  a.speed = draws_.walk_speed;
  return a;
}

void OperatorAgent::walk(const Eigen::Vector2d& to) { doActions({walkTo(to)}); }

void OperatorAgent::task1() {
  for (int i = 0; i < kRockerArms; ++i) {
    config::PersonActionConfig install;
    install.type = "install";
    install.object = layout_.rocker_arms[static_cast<size_t>(i)];
    install.hand = "right";
    install.duration = draws_.fit_arm[static_cast<size_t>(i)];
    install.speed = draws_.hand_speed;
    doActions({reach("right", layout_.tray), hold(draws_.pick_arm[static_cast<size_t>(i)]), install,
               retract("right")});
  }
  add(Step::kMark, "task1_end");
}

void OperatorAgent::task3() {
  for (size_t i = 0; i < kFrameScrews; ++i)
    doActions({reach("right", layout_.tray), hold(draws_.pick_screw[i]),
               reach("right", layout_.screws[i]), hold(draws_.insert_screw[i]), retract("right")});
  add(Step::kMark, "task3_end");
}

void OperatorAgent::task5() {
  for (size_t i = 0; i < kNuts; ++i)
    doActions({reach("right", layout_.tray), hold(draws_.pick_nut[i]),
               reach("right", layout_.nuts[i]), hold(draws_.insert_nut[i]), retract("right")});
  add(Step::kMark, "task5_end");
}

void OperatorAgent::planShared() {
  walk(layout_.work);
  add(Step::kMark, "start");
  task1();
  add(Step::kRaise, signal::kTask1Done);
  walk(layout_.wait);  // out of the danger zone while the robot sets the frame down
  add(Step::kAwait, signal::kTask2Done);
  walk(layout_.work);
  add(Step::kMark, "task2_end");
  task3();
  add(Step::kRaise, signal::kTask3Done);
  walk(layout_.wait);
  add(Step::kAwait, signal::kShaftHeld);
  walk(layout_.work);
  doActions({reach("both", layout_.shaft_hands), hold(draws_.guide_shaft)});
  doActions({retract("both")});
  add(Step::kRaise, signal::kShaftPositioned);  // the robot may let go once restarted
  walk(layout_.wait);
  add(Step::kAwait, signal::kTask4Done);
  walk(layout_.work);
  add(Step::kMark, "task4_end");
  task5();
}

void OperatorAgent::planFenced() {
  // Before each of the robot's tasks: to the switch 4 m away, hold it while the robot works.
  auto robotTask = [&](const char* go, const char* done) {
    walk(layout_.station);
    doActions({hold(draws_.grab_switch)});
    Step on;
    on.kind = Step::kSwitch;
    on.on = true;
    steps_.push_back(on);
    add(Step::kRaise, go);
    add(Step::kAwait, done);
    Step off;
    off.kind = Step::kSwitch;
    steps_.push_back(off);
    walk(layout_.work);
  };
  walk(layout_.work);
  add(Step::kMark, "start");
  task1();
  robotTask(signal::kTask1Done, signal::kTask2Done);
  add(Step::kMark, "task2_end");
  task3();
  robotTask(signal::kTask3Done, signal::kTask4Done);
  // Task 4 by hand: the robot only brought the shaft.
  doActions({reach("both", layout_.shaft_hands), hold(draws_.place_shaft_by_hand)});
  doActions({retract("both")});
  add(Step::kMark, "task4_end");
  task5();
}

bool OperatorAgent::robotHasWork(const sim::Simulator& sim) {
  const sim::RobotMotion& m = sim.robot();
  if (m.finished()) return false;
  return !m.waiting() || sim.signals().raised(m.waitingFor());
}

bool OperatorAgent::react(sim::Simulator& sim, const Display& display) {
  if (mode_ == Mode::kFenced || display.run || steps_.front().restart) return false;
  if (!robotHasWork(sim)) return false;
  if (++futile_ > kMaxFutileRestarts) {
    stalled_ = true;
    return false;
  }
  ++restarts_;
  // Out of the danger zone first (straight back to the waiting line), then along it.
  const Eigen::Vector2d here = sim.personScript()->position();
  const Eigen::Vector2d back(here.x(), std::max(here.y(), layout_.wait.y()));
  config::PersonActionConfig press;
  press.type = "press";
  press.button = "ENABLE";
  press.hand = "right";
  press.with = display.confirm_pending ? "CONFIRM" : "GO";
  press.speed = draws_.hand_speed;
  const double notice = draws_.notice[next_notice_++ % draws_.notice.size()];
  Step s;
  s.kind = Step::kDo;
  s.restart = true;
  s.actions = {retract("both"), hold(notice), walkTo(back), walkTo(layout_.press), press};
  steps_.push_front(s);
  return true;
}

void OperatorAgent::update(sim::Simulator& sim, const Display& display) {
  if (display.run) futile_ = 0;
  sim::PersonScript* person = sim.personScript();
  const double t = sim.time();
  // Steps without duration (signals, marks, the switch) run in the same frame as the one before.
  for (int guard = 0; guard < 64 && !steps_.empty() && !stalled_; ++guard) {
    Step& s = steps_.front();
    switch (s.kind) {
      case Step::kDo:
        if (!started_) {
          if (react(sim, display)) continue;
          if (stalled_) return;
          for (const auto& a : s.actions) person->append(a);
          started_ = true;
          return;
        }
        if (!person->idle()) return;
        started_ = false;
        break;
      case Step::kAwait:
        if (react(sim, display)) continue;
        if (!sim.signals().raised(s.name)) return;
        break;
      case Step::kRaise:
        sim.signals().raise(s.name, t);
        break;
      case Step::kMark:
        marks_[s.name] = t;
        break;
      case Step::kSwitch:
        switch_held_ = s.on;
        break;
    }
    steps_.pop_front();
  }
}

}  // namespace cellguard::study
