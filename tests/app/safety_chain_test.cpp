#include "app/sim/safety_chain.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "app/sim/simulator.hpp"
#include "tests/app/sim_support.hpp"

namespace cellguard::sim {
namespace {

TEST(SafetyChainTest, TimingComesFromTheSeparationConfig) {
  perception::SeparationConfig s;  // defaults: 0.1 + 0.003 + 0.008 s, no stopping time
  ChainTiming t = chainTiming(s);
  EXPECT_NEAR(t.command_delay, 0.111, 1e-12);
  EXPECT_EQ(t.stop_time, kFallbackStopTime);
  s.robot_stop_distance = 0.1;  // a linear ramp from 0.25 m/s covers 0.1 m in 0.8 s
  EXPECT_NEAR(chainTiming(s).stop_time, 0.8, 1e-12);
  s.robot_stop_time = 0.3;
  EXPECT_EQ(chainTiming(s).stop_time, 0.3);
  // Braking at 0.2 m/s² from 0.25 m/s takes 1.25 s: longer than the stated stopping time.
  s.deceleration = 0.2;
  EXPECT_NEAR(chainTiming(s).stop_time, 1.25, 1e-12);
}

TEST(SafetyChainTest, CommandsArriveAfterTheDelayInOrder) {
  CommandPipe pipe(0.1, true);
  pipe.push(0.0, false);
  pipe.push(0.05, true);
  EXPECT_TRUE(pipe.at(0.09));
  EXPECT_FALSE(pipe.at(0.1));
  EXPECT_FALSE(pipe.at(0.149));
  EXPECT_TRUE(pipe.at(0.15));
  EXPECT_TRUE(pipe.at(1.0));
}

// A stop decided on the frame captured at t0 leaves the robot at full speed until
// t0 + command_delay, then ramps its path rate linearly to 0 over the stopping time. The chain's
// timing is set here, not taken from the shipped cell: no stated stopping time or distance, so
// the 0.5 s fallback; braking at 1.0 m/s² from 0.25 m/s (0.25 s) is shorter and does not bind.
TEST(SafetyChainTest, SimulatedRobotStopsLateAndGradually) {
  config::ScenarioConfig s = test::scenario("empty_cell");
  s.duration = 5.0;
  s.robot.stop_time = 0.0;
  perception::SeparationConfig& sep = s.cell.separation;
  sep.camera_latency = 0.1;
  sep.processing = 0.003;
  sep.link_latency = 0.008;
  sep.robot_stop_time = 0.0;
  sep.robot_stop_distance = 0.0;
  sep.max_tool_speed = 0.25;
  sep.deceleration = 1.0;
  SimOptions fast;
  fast.render = false;
  Simulator sim(s, fast);
  const ChainTiming chain = sim.chain();
  EXPECT_NEAR(chain.command_delay, 0.111, 1e-12);
  EXPECT_EQ(chain.stop_time, kFallbackStopTime);
  const double t0 = 2.0;  // the frame the monitor halts on
  bool stop = false;
  int ramp_frames = 0;
  while (!sim.done()) {
    const SimFrame f = sim.step({!stop});
    const double t = f.truth.timestamp;
    const double expected =
        std::clamp(1.0 - (t - t0 - chain.command_delay) / chain.stop_time, 0.0, 1.0);
    EXPECT_NEAR(sim.robot().rate(), t < t0 ? 1.0 : expected, 0.005) << "t = " << t;
    ramp_frames += expected > 0.0 && expected < 1.0;
    if (t >= t0 - 1e-9) stop = true;
  }
  EXPECT_GE(ramp_frames, 14);  // 0.5 s at 30 Hz
}

// The same stop with the shipped cell's own chain: whatever its figures, the robot follows
// chainTiming() of its separation section (for engine_assembly 0.111 s, then
// max(robot_stop_time 0.15 s, max_tool_speed / deceleration = 0.25 s) = 0.25 s).
TEST(SafetyChainTest, SimulatedRobotStopsWithTheShippedCellsChain) {
  config::ScenarioConfig s = test::scenario("empty_cell");
  s.duration = 4.0;
  SimOptions fast;
  fast.render = false;
  Simulator sim(s, fast);
  const ChainTiming expected_chain = chainTiming(s.cell.separation);
  const ChainTiming chain = sim.chain();
  EXPECT_EQ(chain.command_delay, expected_chain.command_delay);
  EXPECT_EQ(chain.stop_time,
            s.robot.stop_time > 0.0 ? s.robot.stop_time : expected_chain.stop_time);
  const double t0 = 2.0;
  bool stop = false;
  double stood_at = -1.0;
  while (!sim.done()) {
    const SimFrame f = sim.step({!stop});
    const double t = f.truth.timestamp;
    const double expected =
        std::clamp(1.0 - (t - t0 - chain.command_delay) / chain.stop_time, 0.0, 1.0);
    EXPECT_NEAR(sim.robot().rate(), t < t0 ? 1.0 : expected, 0.005) << "t = " << t;
    if (stood_at < 0.0 && sim.robot().rate() < 1e-9) stood_at = t;
    if (t >= t0 - 1e-9) stop = true;
  }
  // Standstill in the first frame at or after t0 + command_delay + stop_time.
  EXPECT_GE(stood_at, t0 + chain.command_delay + chain.stop_time - 1e-9);
  EXPECT_LT(stood_at, t0 + chain.command_delay + chain.stop_time + 1.0 / 30 + 1e-9);
}

}  // namespace
}  // namespace cellguard::sim
