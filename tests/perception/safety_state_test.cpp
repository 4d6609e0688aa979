#include "perception/safety_state.hpp"

#include <gtest/gtest.h>

namespace cellguard::perception {
namespace {

FrameVerdict clear() { return {}; }
FrameVerdict halt(Reason r) {
  FrameVerdict v;
  v.halt = true;
  v.halt_reason = r;
  return v;
}
FrameVerdict fault(Reason r) {
  FrameVerdict v;
  v.fault = true;
  v.fault_reason = r;
  v.halt = true;
  v.halt_reason = r;
  return v;
}
FrameVerdict stillRegion() {
  FrameVerdict v;
  v.confirm_needed = true;
  return v;
}

TEST(SafetyStateMachine, StartsHaltedAndOnlyACommandResumes) {
  SafetyStateMachine m;
  std::vector<Event> ev;
  EXPECT_EQ(m.state(), SafetyState::kHalt);
  for (int i = 0; i < 100; ++i) m.onFrame(clear(), i, i, ev);
  EXPECT_EQ(m.state(), SafetyState::kHalt);  // a HALT never ends by itself
  EXPECT_TRUE(ev.empty());
  EXPECT_FALSE(m.onCommand({CommandKind::kResume, "web"}, false, 100, 100, ev));
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].reason, Reason::kDangerZoneNotClear);
  EXPECT_NE(ev[0].detail.find("web"), std::string::npos);
  EXPECT_TRUE(m.onCommand({CommandKind::kResume, "web"}, true, 101, 101, ev));
  EXPECT_EQ(m.state(), SafetyState::kRun);
  EXPECT_EQ(ev.back().from, SafetyState::kHalt);
  EXPECT_EQ(ev.back().frame, 101u);
}

TEST(SafetyStateMachine, HaltRecordsReasonAndFrame) {
  SafetyStateMachine m;
  std::vector<Event> ev;
  m.onCommand({CommandKind::kResume, "test"}, true, 0, 0, ev);
  m.onFrame(halt(Reason::kIntrusion), 7, 0.25, ev);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[1].to, SafetyState::kHalt);
  EXPECT_EQ(ev[1].reason, Reason::kIntrusion);
  EXPECT_EQ(ev[1].frame, 7u);
  EXPECT_DOUBLE_EQ(ev[1].time, 0.25);
  m.onFrame(halt(Reason::kIntrusion), 8, 0.3, ev);  // already halted: no new transition
  EXPECT_EQ(ev.size(), 2u);
}

TEST(SafetyStateMachine, StopActsAloneInAnyStateButFault) {
  SafetyStateMachine m;
  std::vector<Event> ev;
  m.onCommand({CommandKind::kResume, "t"}, true, 0, 0, ev);
  EXPECT_TRUE(m.onCommand({CommandKind::kStop, "hololens"}, false, 1, 1, ev));
  EXPECT_EQ(m.state(), SafetyState::kStop);
  m.onFrame(clear(), 2, 2, ev);
  EXPECT_EQ(m.state(), SafetyState::kStop);
  m.onFrame(fault(Reason::kCameraMoved), 3, 3, ev);
  EXPECT_EQ(m.state(), SafetyState::kFault);
  EXPECT_FALSE(m.onCommand({CommandKind::kResume, "t"}, true, 4, 4, ev));
  EXPECT_FALSE(m.onCommand({CommandKind::kStop, "t"}, true, 4, 4, ev));
  EXPECT_EQ(m.state(), SafetyState::kFault);
}

TEST(SafetyStateMachine, WaitConfirmIsLeftByConfirmOrResumeAndHaltBeatsIt) {
  SafetyStateMachine m;
  std::vector<Event> ev;
  m.onCommand({CommandKind::kResume, "t"}, true, 0, 0, ev);
  m.onFrame(stillRegion(), 1, 1, ev);
  EXPECT_EQ(m.state(), SafetyState::kWaitConfirm);
  EXPECT_EQ(ev.back().reason, Reason::kStillRegion);
  EXPECT_TRUE(m.onCommand({CommandKind::kConfirm, "t"}, true, 2, 2, ev));
  EXPECT_EQ(m.state(), SafetyState::kRun);
  EXPECT_EQ(ev.back().reason, Reason::kConfirmed);
  m.onFrame(stillRegion(), 3, 3, ev);
  m.onFrame(halt(Reason::kIntrusion), 4, 4, ev);
  EXPECT_EQ(m.state(), SafetyState::kHalt);
  m.onCommand({CommandKind::kConfirm, "t"}, true, 5, 5, ev);  // CONFIRM does not end a HALT
  EXPECT_EQ(m.state(), SafetyState::kHalt);
}

}  // namespace
}  // namespace cellguard::perception
