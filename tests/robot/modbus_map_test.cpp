#include "app/robot/modbus/modbus_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cellguard::robot {
namespace {

using namespace modbus_map;

live::Decision runDecision() {
  live::Decision d;
  d.state = perception::SafetyState::kRun;
  d.may_move = true;
  d.speed_fraction = 0.5;
  d.min_distance = 1.2345;
  return d;
}

TEST(ModbusMap, InitialTablesForbidMotion) {
  const OutputTables t = initialTables();
  EXPECT_FALSE(t.safe_to_move);
  EXPECT_EQ(t.input[kStateCode], 1);  // HALT
  EXPECT_EQ(t.input[kMinDistanceMm], kUnknown);
  EXPECT_EQ(t.input[kFrameAgeMs], kUnknown);
  EXPECT_EQ(t.input[kSpeedPermille], 0);
}

TEST(ModbusMap, EncodesEveryRegister) {
  live::Decision d = runDecision();
  d.seq = 0x12345;
  d.reasons = live::reasonBit(perception::Reason::kIntrusion) | (1u << 20);
  const OutputTables t = encodeDecision(d, 0.0421);
  EXPECT_TRUE(t.safe_to_move);
  EXPECT_EQ(t.input[kStateCode], 0);
  EXPECT_EQ(t.input[kReasonsLow], 1u << 2);
  EXPECT_EQ(t.input[kReasonsHigh], 1u << 4);
  EXPECT_EQ(t.input[kHeartbeat], 0x2345);
  EXPECT_EQ(t.input[kMinDistanceMm], 1235);  // rounded
  EXPECT_EQ(t.input[kSpeedPermille], 500);
  EXPECT_EQ(t.input[kFrameAgeMs], 42);
}

TEST(ModbusMap, StoppedStatesNeverPermit) {
  for (auto state : {perception::SafetyState::kHalt, perception::SafetyState::kWaitConfirm,
                     perception::SafetyState::kStop, perception::SafetyState::kFault}) {
    live::Decision d = runDecision();
    d.state = state;  // may_move stays true: an inconsistent decision must not open the permit
    const OutputTables t = encodeDecision(d, 0.0);
    EXPECT_FALSE(t.safe_to_move);
    EXPECT_EQ(t.input[kSpeedPermille], 0);
    EXPECT_EQ(t.input[kStateCode], static_cast<int>(state));
  }
  live::Decision d = runDecision();
  d.may_move = false;
  EXPECT_FALSE(encodeDecision(d, 0.0).safe_to_move);
}

TEST(ModbusMap, SaturatesAndMarksUnknown) {
  live::Decision d = runDecision();
  d.min_distance = -1.0;
  EXPECT_EQ(encodeDecision(d, -1.0).input[kMinDistanceMm], kUnknown);
  EXPECT_EQ(encodeDecision(d, -1.0).input[kFrameAgeMs], kUnknown);
  d.min_distance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(encodeDecision(d, 0.0).input[kMinDistanceMm], kUnknown);
  d.min_distance = 1000.0;  // 1 km: far, not unknown
  EXPECT_EQ(encodeDecision(d, 0.0).input[kMinDistanceMm], kUnknown - 1);
  EXPECT_EQ(encodeDecision(d, 3600.0).input[kFrameAgeMs], kUnknown - 1);
  d.speed_fraction = 7.0;
  EXPECT_EQ(encodeDecision(d, 0.0).input[kSpeedPermille], 1000);
  d.speed_fraction = std::nan("");
  EXPECT_EQ(encodeDecision(d, 0.0).input[kSpeedPermille], 0);
}

}  // namespace
}  // namespace cellguard::robot
