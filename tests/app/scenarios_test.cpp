#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "app/sim/simulator.hpp"
#include "app/sim/standin_controller.hpp"
#include "tests/app/sim_support.hpp"

namespace cellguard::sim {
namespace {

struct Summary {
  int danger_intervals = 0;
  int danger_while_moving = 0;  // intervals that start while the robot moves
  std::set<std::string> buttons, carried, faults;
  bool person_seen = false;
  int contacts = 0;             // onsets of the person touching the moving robot
  double closest_m = 1e9;       // smallest 3-D person-robot distance [m]
  std::set<std::string> sides;  // where the person was at each danger onset
  int moving_frames = 0;
  int frames = 0;
  bool stopped_after_stop = false, stopped_after_single_go = false, released = false;
};

// Where the person approaches from: beyond a table end (|x| > 1.1 m), a hand above the arm's
// working height (0.5 m over the table), or the front.
std::string sideOf(const Person& p) {
  if (p.base().x() > 1.1) return "+x end";
  if (p.base().x() < -1.1) return "-x end";
  for (Hand h : {Hand::kLeft, Hand::kRight})
    if (!p.handAtRest(h) && p.handPosition(h).z() > 0.5) return "above";
  return "front";
}

// Runs a scenario's truth (no rendering) to the end, closed loop with the stand-in controller.
Summary runTruth(const config::ScenarioConfig& s, bool start_halted = false) {
  SimOptions fast;
  fast.render = false;
  Simulator sim(s, fast);
  StandInController controller(s.cell, Restart::kManual, start_halted);
  Summary out;
  RobotCommand cmd;
  bool in_danger = false, contact = false;
  while (!sim.done()) {
    const SimFrame f = sim.step(cmd);
    if (s.mode == "closed_loop") cmd = controller.decide(f.truth);
    const auto& t = f.truth;
    if (t.person_in_danger && !in_danger) {
      ++out.danger_intervals;
      out.danger_while_moving += t.robot_moving;
      out.sides.insert(sideOf(*sim.person()));
    }
    in_danger = t.person_in_danger;
    out.contacts += t.contact && !contact;
    contact = t.contact;
    out.closest_m = std::min(out.closest_m, t.min_distance_m);
    for (const auto& b : t.hand_buttons)
      if (!b.empty()) out.buttons.insert(b);
    for (size_t h = 0; h < 2; ++h) {
      if (t.hand_buttons[h] != "ENABLE") continue;
      if (t.hand_buttons[1 - h] == "GO") out.buttons.insert("ENABLE+GO");
      if (t.hand_buttons[1 - h] == "CONFIRM") out.buttons.insert("ENABLE+CONFIRM");
    }
    if (t.timestamp > 18.5 && t.timestamp < 23.0) out.stopped_after_stop = controller.stopped();
    if (t.timestamp > 24.5 && t.timestamp < 28.5)
      out.stopped_after_single_go = controller.stopped();
    if (t.timestamp > 31.0) out.released = !controller.stopped();
    if (!t.carried_object.empty()) out.carried.insert(t.carried_object);
    if (!t.fault.empty()) out.faults.insert(t.fault);
    out.person_seen |= t.person_present;
    out.moving_frames += t.robot_moving;
    ++out.frames;
  }
  return out;
}

// A few rendered frames: depth mostly valid, the table at its geometric depth.
void checkRenders(const config::ScenarioConfig& scenario) {
  config::ScenarioConfig s = scenario;
  s.duration = 0.1;
  Simulator sim(s);
  while (!sim.done()) {
    const SimFrame f = sim.step();
    ASSERT_TRUE(f.delivered);
    ASSERT_EQ(f.depth.depth_mm.size(), 512u * 424u);
    int valid = 0;
    for (auto z : f.depth.depth_mm) valid += z > 0;
    EXPECT_GT(valid, 0.9 * 512 * 424) << s.name;
    EXPECT_TRUE(f.robot_state.valid);
  }
}

TEST(ScenariosTest, EngineAssemblyHasTheFiveSubTasksAndRealIntrusions) {
  const auto s = test::scenario("engine_assembly");
  EXPECT_GE(s.duration, 90.0);
  EXPECT_LE(s.duration, 120.0);
  checkRenders(s);
  const Summary r = runTruth(s);
  EXPECT_TRUE(r.person_seen);
  EXPECT_EQ(r.carried, (std::set<std::string>{"motor_frame", "rocker_shaft"}));
  EXPECT_GE(r.danger_intervals, 2);
  EXPECT_LE(r.danger_intervals, 8);
  EXPECT_GE(r.danger_while_moving, 2);  // the walk-in and the reach across the robot's way back
}

struct Restarts {
  int halts = 0;      // the stand-in stopped the robot
  int restarted = 0;  // ... and later let it move again
  double idle_fraction = 0.0;
  bool finished = false;  // the robot got through its whole trajectory
};

// The closed loop with the stand-in's restart rule: how often, and for how long, the robot waits.
Restarts runRestarts(const config::ScenarioConfig& s, Restart rule, bool start_halted = false) {
  SimOptions fast;
  fast.render = false;
  Simulator sim(s, fast);
  StandInController controller(s.cell, rule, start_halted);
  Restarts out;
  RobotCommand cmd;
  int idle = 0, frames = 0;
  while (!sim.done()) {
    const SimFrame f = sim.step(cmd);
    const bool could_move = cmd.may_move;
    cmd = controller.decide(f.truth);
    out.halts += could_move && !cmd.may_move;
    out.restarted += !could_move && cmd.may_move;
    idle += cmd.may_move ? 0 : 1;
    ++frames;
  }
  out.idle_fraction = static_cast<double>(idle) / frames;
  out.finished = sim.robot().finished();
  return out;
}

// After every intrusion (and the shaft positioning, Task 4, with both hands in Z_d) the operator
// restarts the robot with ENABLE+GO, as the real monitor requires (manual restart), so the robot
// finishes its task; without those presses it would wait from the first intrusion on.
TEST(ScenariosTest, EngineAssemblyOperatorRestartsAfterEveryIntrusion) {
  const auto s = test::scenario("engine_assembly");
  const Restarts manual = runRestarts(s, Restart::kManual);
  EXPECT_EQ(manual.halts, 3);  // intrusion 1, Task 4, intrusion 2
  EXPECT_EQ(manual.restarted, manual.halts);
  EXPECT_TRUE(manual.finished);
  // Resuming by itself (no walk to the buttons) bounds what any restart rule allows.
  const Restarts automatic = runRestarts(s, Restart::kAutomatic);
  EXPECT_LT(automatic.idle_fraction, manual.idle_fraction);
  EXPECT_LT(manual.idle_fraction, 0.2);
  // The same script without the restart presses after the start-up one.
  config::ScenarioConfig no_restart = s;
  auto& actions = no_restart.person.actions;
  bool first = true;
  actions.erase(std::remove_if(actions.begin(), actions.end(),
                               [&first](const config::PersonActionConfig& a) {
                                 if (a.type != "press") return false;
                                 const bool keep = first;
                                 first = false;
                                 return !keep;
                               }),
                actions.end());
  const Restarts stuck = runRestarts(no_restart, Restart::kManual);
  EXPECT_EQ(stuck.halts, 1);
  EXPECT_EQ(stuck.restarted, 0);
  EXPECT_FALSE(stuck.finished);
  EXPECT_GT(stuck.idle_fraction, 2.0 * manual.idle_fraction);
  RecordProperty("idle_manual", std::to_string(manual.idle_fraction));
  RecordProperty("idle_automatic", std::to_string(automatic.idle_fraction));
  RecordProperty("idle_without_restarts", std::to_string(stuck.idle_fraction));
}

TEST(ScenariosTest, IntrusionsEnterFromSeveralSidesWithStaticAndMovingRobot) {
  const auto s = test::scenario("intrusions");
  checkRenders(s);
  const Summary r = runTruth(s);
  EXPECT_GE(r.danger_intervals, 4);
  EXPECT_GE(r.danger_while_moving, 1);
  EXPECT_GE(r.danger_intervals - r.danger_while_moving, 3);
}

// Eight approaches to the moving arm from the front, both table ends and above, at hand (2.0 m/s)
// and walking (1.6 m/s) speed, each followed by a retreat and ENABLE+GO. Under the truth-based
// stand-in, through the cell's safety chain (0.111 s to the robot, then a 0.25 s stopping ramp:
// see SafetyChainTest), started halted like the monitor so that the robot's path matches the
// monitor's closed loop.
TEST(ScenariosTest, ApproachesReachTheMovingArmFromEverySideAndRestartAfterEach) {
  const auto s = test::scenario("approaches");
  EXPECT_EQ(s.mode, "closed_loop");
  EXPECT_LE(s.duration, 60.0);  // its evaluate run stays short
  checkRenders(s);
  const Summary r = runTruth(s, true);
  // One danger interval per approach, each beginning while the robot moves: the operator starts
  // every approach from outside the 0.80 m zone of the whole sweep.
  EXPECT_EQ(r.danger_intervals, 8);
  EXPECT_EQ(r.danger_while_moving, 8);
  EXPECT_EQ(r.sides, (std::set<std::string>{"front", "+x end", "-x end", "above"}));
  const Restarts restarts = runRestarts(s, Restart::kManual, true);
  EXPECT_EQ(restarts.halts, 9);  // the start-up HALT, then one per approach
  EXPECT_EQ(restarts.restarted, restarts.halts);
  // Measured with the sized zone (ω + Δω = 0.80 m): no contact, the closest approach 0.109 m
  // (the hand from above, stopped by the operator's reach while the arm was still braking).
  EXPECT_EQ(r.contacts, 0);
  EXPECT_GT(r.closest_m, 0.08);
  EXPECT_LT(r.closest_m, 0.14);
  RecordProperty("closest_m", std::to_string(r.closest_m));
  RecordProperty("idle_manual", std::to_string(restarts.idle_fraction));
}

TEST(ScenariosTest, StaticObjectIsLeftInTheHumanZoneAndSweptByTheDangerZone) {
  const auto s = test::scenario("static_object");
  checkRenders(s);
  SimOptions fast;
  fast.render = false;
  Simulator sim(s, fast);
  bool placed = false, swept = false;
  while (!sim.done()) {
    const SimFrame f = sim.step();
    const auto body = sim.robotModel().bodyAt(sim.robot().q());
    const auto z = geometry::computeZones(sim.grid(), body, s.cell.zones);
    if (f.truth.objects_mask.any() && !placed) {
      placed = true;
      EXPECT_FALSE(f.truth.objects_mask.intersects(z.danger | z.robot)) << "placed in Z_h";
    }
    swept |= placed && f.truth.objects_mask.intersects(z.danger);
  }
  EXPECT_TRUE(placed);
  EXPECT_TRUE(swept);
}

TEST(ScenariosTest, ButtonsPressesEveryButtonAndCombination) {
  const auto s = test::scenario("buttons");
  checkRenders(s);
  const Summary r = runTruth(s);
  for (const char* b : {"GO", "STOP", "CONFIRM", "ENABLE", "ENABLE+GO", "ENABLE+CONFIRM"})
    EXPECT_TRUE(r.buttons.count(b)) << b;
  EXPECT_TRUE(r.stopped_after_stop);
  EXPECT_TRUE(r.stopped_after_single_go);
  EXPECT_TRUE(r.released);
  EXPECT_EQ(r.danger_intervals, 0);
}

TEST(ScenariosTest, EmptyCellHasNobodyAndABusyRobot) {
  auto s = test::scenario("empty_cell");
  EXPECT_EQ(s.duration, 60.0);
  checkRenders(s);
  s.duration = 20.0;
  const Summary r = runTruth(s);
  EXPECT_FALSE(r.person_seen);
  EXPECT_EQ(r.danger_intervals, 0);
  EXPECT_GT(r.moving_frames, r.frames / 2);
}

TEST(ScenariosTest, FaultsAllHappen) {
  const auto s = test::scenario("faults");
  checkRenders(s);
  const Summary r = runTruth(s);
  std::set<std::string> kinds;
  for (const auto& f : r.faults) kinds.insert(f);
  for (const char* k : {"dropped_frames", "frozen_frames", "invalid_depth", "joints_stop",
                        "joint_delay", "camera_bump"})
    EXPECT_TRUE(kinds.count(k)) << k;
}

// The fault effects on the streams, with the faults moved to the first frames.
TEST(ScenariosTest, FaultsShowInTheStreams) {
  auto s = test::scenario("faults");
  s.duration = 0.5;
  s.faults.clear();
  auto add = [&](const char* type, double start, double duration) {
    config::FaultConfig f;
    f.type = type;
    f.start = start;
    f.duration = duration;
    s.faults.push_back(f);
    return &s.faults.back();
  };
  add("frozen_frames", 0.05, 0.06);
  add("dropped_frames", 0.15, 0.04);
  add("invalid_depth", 0.25, 0.04)->region = {100, 100, 140, 120};
  add("joints_stop", 0.3, 0.1);
  Simulator sim(s);
  std::vector<SimFrame> f;
  while (!sim.done()) f.push_back(sim.step());
  ASSERT_EQ(f.size(), 15u);
  EXPECT_EQ(f[2].depth.depth_mm, f[1].depth.depth_mm);  // frozen: frames 2, 3 repeat frame 1
  EXPECT_EQ(f[3].depth.depth_mm, f[1].depth.depth_mm);
  EXPECT_NE(f[4].depth.depth_mm, f[1].depth.depth_mm);
  EXPECT_FALSE(f[5].delivered);
  EXPECT_TRUE(f[5].depth.depth_mm.empty());
  EXPECT_EQ(f[8].depth.depth_mm[110 * 512 + 120], 0);
  EXPECT_NE(f[10].depth.depth_mm[110 * 512 + 120], 0);
  EXPECT_TRUE(f[10].joint_readings.empty());  // t = 0.333 s
  EXPECT_LT(f[10].robot_state.timestamp, 0.3);
  EXPECT_FALSE(f[13].joint_readings.empty());
}

}  // namespace
}  // namespace cellguard::sim
