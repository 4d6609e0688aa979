#pragma once

// The Modbus register map of cellguard's PLC interface (docs/integration.md).
// Addresses are 0-based protocol addresses (a PLC that counts from 1 adds 1). None of these
// outputs is safety-rated.

#include <array>
#include <cstdint>

#include "app/live/live_io.hpp"

namespace cellguard::robot::modbus_map {

/// Coil 0 and discrete input 0: 1 = the robot may move (RUN), 0 = it must not.
constexpr int kSafeToMove = 0;
constexpr int kBitCount = 1;

/// Input registers (function code 0x04), written by cellguard, read-only for clients.
enum InputRegister : int {
  kStateCode = 0,      ///< perception::SafetyState: 0 RUN, 1 HALT, 2 WAIT_CONFIRM, 3 STOP, 4 FAULT
  kReasonsLow = 1,     ///< Decision::reasons bits 0..15
  kReasonsHigh = 2,    ///< Decision::reasons bits 16..31
  kHeartbeat = 3,      ///< Decision::seq & 0xffff: +1 per decision (frame or watchdog tick)
  kMinDistanceMm = 4,  ///< nearest change to the robot [mm]; 0xffff: none or unknown
  kSpeedPermille = 5,  ///< allowed share of programmed speed [1/1000]; 0 unless RUN
  kFrameAgeMs = 6,     ///< age of the latest frame when the decision was sent [ms]; 0xffff: none
  kInputRegisterCount = 7,
};

/// Holding registers (function codes 0x03, 0x06, 0x10, 0x16, 0x17), written by the PLC.
enum HoldingRegister : int {
  kStopRequest = 0,    ///< nonzero: STOP request; each change from 0 to nonzero is one STOP
  kPeerHeartbeat = 1,  ///< the PLC's own counter; must keep changing (ModbusLinkConfig)
  kHoldingRegisterCount = 2,
};

/// "Unknown" in kMinDistanceMm and kFrameAgeMs.
constexpr std::uint16_t kUnknown = 0xffff;

/// What cellguard publishes: the coil / discrete input and the input registers.
struct OutputTables {
  bool safe_to_move = false;
  std::array<std::uint16_t, kInputRegisterCount> input{};
};

/// The fail-safe tables before the first decision: not allowed to move, HALT, nothing known.
OutputTables initialTables();

/// The tables for one decision. `frame_age` [s] is the age of the latest frame (negative:
/// no frame yet). Out-of-range values saturate (distance and age at 0xfffe, 0xffff = unknown).
OutputTables encodeDecision(const live::Decision& decision, double frame_age);

}  // namespace cellguard::robot::modbus_map
