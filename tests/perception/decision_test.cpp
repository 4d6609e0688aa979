// The decision as a table: every state × every kind of input, through judge() and the state
// machine, with nothing else in the way. Each row says what the state becomes.

#include "perception/decision.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

namespace cellguard::perception {
inline void PrintTo(SafetyState s, std::ostream* os) { *os << toString(s); }
namespace {

constexpr SafetyState kRun = SafetyState::kRun, kHalt = SafetyState::kHalt,
                      kWait = SafetyState::kWaitConfirm, kStop = SafetyState::kStop,
                      kFault = SafetyState::kFault;

RegionFacts region(std::function<void(RegionFacts&)> edit) {
  RegionFacts r;
  edit(r);
  return r;
}

RegionFacts stillObjectInDanger() {
  return region([](RegionFacts& r) { r.in_danger = r.still = r.object_like = true; });
}

// One input: the facts of a frame, and optionally a command given after it.
struct Input {
  std::string name;
  FrameFacts facts;
  std::optional<Command> command;
};

Input frameWith(std::string name, std::function<void(FrameFacts&)> edit) {
  Input in{std::move(name), {}, std::nullopt};
  in.facts.robot_working = true;
  edit(in.facts);
  return in;
}

Input commandAfterClearFrame(std::string name, CommandKind kind) {
  Input in = frameWith(std::move(name), [](FrameFacts&) {});
  in.command = Command{kind, "test"};
  return in;
}

// A state machine brought into `state` the way the monitor gets there.
SafetyStateMachine machineIn(SafetyState state) {
  SafetyStateMachine m;
  std::vector<Event> ev;
  if (state == kHalt) return m;
  m.onCommand({CommandKind::kResume, "t"}, true, 0, 0, ev);
  if (state == kWait) {
    FrameFacts f;
    f.robot_working = true;
    f.regions.push_back(stillObjectInDanger());
    m.onFrame(verdictOf(judge(f), ""), 1, 0.1, ev);
  } else if (state == kStop) {
    m.onCommand({CommandKind::kStop, "t"}, false, 1, 0.1, ev);
  } else if (state == kFault) {
    FrameFacts f;
    f.fault = Reason::kCameraMoved;
    m.onFrame(verdictOf(judge(f), ""), 1, 0.1, ev);
  }
  EXPECT_EQ(m.state(), state);
  return m;
}

SafetyState apply(SafetyState from, const Input& in) {
  SafetyStateMachine m = machineIn(from);
  std::vector<Event> ev;
  const Judgement j = judge(in.facts);
  m.onFrame(verdictOf(j, in.name), 2, 0.2, ev);
  if (in.command) {
    const bool confirm = in.command->kind == CommandKind::kConfirm;
    m.onCommand(*in.command, confirm ? j.clear_after_confirm : j.danger_clear, 2, 0.2, ev);
  }
  return m.state();
}

struct Row {
  Input input;
  std::array<SafetyState, 5> after;  ///< from RUN, HALT, WAIT_CONFIRM, STOP, FAULT
};

std::vector<Row> table() {
  const auto halts = std::array{kHalt, kHalt, kHalt, kStop, kFault};
  auto withRegion = [](std::string name, RegionFacts r, bool working = true) {
    return frameWith(std::move(name), [r, working](FrameFacts& f) {
      f.regions.push_back(r);
      f.robot_working = working;
    });
  };
  Input confirm = withRegion("CONFIRM of a still object", stillObjectInDanger());
  confirm.command = Command{CommandKind::kConfirm, "test"};
  Input go_blocked =
      withRegion("GO with a change in Z_d", region([](RegionFacts& r) { r.in_danger = true; }));
  go_blocked.command = Command{CommandKind::kResume, "test"};
  Input go_robot_zone = withRegion(
      "GO with a tool left in Z_r while the robot stands",
      region([](RegionFacts& r) { r.robot_zone_only = r.still = r.object_like = true; }), false);
  go_robot_zone.command = Command{CommandKind::kResume, "test"};
  return {
      {frameWith("nothing changed", [](FrameFacts&) {}), {kRun, kHalt, kWait, kStop, kFault}},
      {withRegion("intrusion", region([](RegionFacts& r) { r.in_danger = true; })), halts},
      {withRegion("unseen", region([](RegionFacts& r) { r.runs_into_unseen_danger = true; })),
       halts},
      {withRegion("unseen, seen only inside Z_r", region([](RegionFacts& r) {
                    r.robot_zone_only = r.runs_into_unseen_danger = true;
                  })),
       halts},
      {frameWith("blind", [](FrameFacts& f) { f.blind_danger = true; }), halts},
      {frameWith("zone past the grid", [](FrameFacts& f) { f.zone_outside_grid = true; }), halts},
      {withRegion("still object in Z_d", stillObjectInDanger()),
       {kWait, kHalt, kWait, kStop, kFault}},
      {withRegion("still person in Z_d",
                  region([](RegionFacts& r) { r.in_danger = r.still = true; })),
       halts},
      {withRegion("press in Z_d", region([](RegionFacts& r) {
                    r.in_danger = r.still = r.object_like = r.press = true;
                  })),
       halts},
      {withRegion("press in Z_h", region([](RegionFacts& r) { r.press = true; })),
       {kRun, kHalt, kWait, kStop, kFault}},
      {withRegion("robot's own change while it works",
                  region([](RegionFacts& r) { r.robot_zone_only = true; })),
       {kRun, kHalt, kWait, kStop, kFault}},
      {withRegion("change in Z_r while the robot stands",
                  region([](RegionFacts& r) { r.robot_zone_only = true; }), false),
       halts},
      {frameWith("stale joints", [](FrameFacts& f) { f.not_evaluated = Reason::kStaleJointState; }),
       halts},
      {frameWith("frozen frame", [](FrameFacts& f) { f.not_evaluated = Reason::kFrozenFrame; }),
       halts},
      {frameWith("late frame", [](FrameFacts& f) { f.frame_late = true; }), halts},
      {frameWith("camera moved", [](FrameFacts& f) { f.fault = Reason::kCameraMoved; }),
       {kFault, kFault, kFault, kFault, kFault}},
      {frameWith("STOP obstructed", [](FrameFacts& f) { f.fault = Reason::kStopObstructed; }),
       {kFault, kFault, kFault, kFault, kFault}},
      {commandAfterClearFrame("STOP", CommandKind::kStop), {kStop, kStop, kStop, kStop, kFault}},
      {commandAfterClearFrame("ENABLE+GO", CommandKind::kResume), {kRun, kRun, kRun, kRun, kFault}},
      {go_blocked, halts},
      {go_robot_zone, {kWait, kHalt, kWait, kStop, kFault}},
      {confirm, {kRun, kHalt, kRun, kStop, kFault}},
      {commandAfterClearFrame("CONFIRM with nothing left to confirm", CommandKind::kConfirm),
       {kRun, kHalt, kRun, kStop, kFault}},
  };
}

TEST(Decision, EveryStateAndEveryInputKind) {
  const std::array states{kRun, kHalt, kWait, kStop, kFault};
  for (const Row& row : table()) {
    for (size_t s = 0; s < states.size(); ++s) {
      EXPECT_EQ(apply(states[s], row.input), row.after[s])
          << row.input.name << " from " << toString(states[s]);
    }
  }
}

TEST(Decision, OnlyAStillObjectLikeRegionIsOffered) {
  const std::array cases{
      std::pair{region([](RegionFacts& r) { r.in_danger = r.still = r.object_like = true; }),
                RegionOutcome::kConfirmable},
      std::pair{region([](RegionFacts& r) { r.in_danger = r.still = true; }),
                RegionOutcome::kHalts},
      std::pair{region([](RegionFacts& r) { r.in_danger = r.object_like = true; }),
                RegionOutcome::kHalts},
      std::pair{region([](RegionFacts& r) {
                  r.runs_into_unseen_danger = r.still = r.object_like = true;
                }),
                RegionOutcome::kConfirmable},
      std::pair{region([](RegionFacts&) {}), RegionOutcome::kHumanZone},
  };
  for (const auto& [facts, outcome] : cases) {
    EXPECT_EQ(classify(facts, true), outcome) << toString(outcome);
  }
}

TEST(Decision, TheModelTakesZrChangesOnlyWhileTheRobotWorks) {
  const RegionFacts in_robot_zone = region([](RegionFacts& r) { r.robot_zone_only = true; });
  EXPECT_EQ(classify(in_robot_zone, true), RegionOutcome::kRobotsDoing);
  EXPECT_EQ(classify(in_robot_zone, false), RegionOutcome::kHalts);
  const RegionFacts unseen =
      region([](RegionFacts& r) { r.robot_zone_only = r.runs_into_unseen_danger = true; });
  EXPECT_EQ(classify(unseen, true), RegionOutcome::kHalts);
}

TEST(Decision, NotEvaluatedLooksNoFurther) {
  FrameFacts f;
  f.not_evaluated = Reason::kBadFrame;
  f.regions.push_back(stillObjectInDanger());
  const Judgement j = judge(f);
  ASSERT_EQ(j.halt_reasons.size(), 1u);
  EXPECT_EQ(j.halt_reasons[0], Reason::kBadFrame);
  EXPECT_FALSE(j.confirm_needed);
  EXPECT_FALSE(j.danger_clear);
  EXPECT_FALSE(j.clear_after_confirm);
}

}  // namespace
}  // namespace cellguard::perception
