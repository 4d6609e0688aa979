#pragma once

#include <memory>

#include "app/live/live_io.hpp"
#include "config/live_config.hpp"

namespace cellguard::robot {

/// A Modbus TCP server a PLC polls: cellguard's decision in a coil and input registers, the
/// PLC's STOP request and heartbeat in holding registers. The register map (0-based addresses):
///
/// | table            | addr | meaning                                                        |
/// |------------------|------|----------------------------------------------------------------|
/// | coil             | 0    | safe_to_move: 1 = may move (RUN); read-only                     |
/// | discrete input   | 0    | safe_to_move, the same value                                    |
/// | input register   | 0    | state: 0 RUN, 1 HALT, 2 WAIT_CONFIRM, 3 STOP, 4 FAULT           |
/// | input register   | 1, 2 | reasons bitmask, bits 0..15 and 16..31 (live::reasonBit)        |
/// | input register   | 3    | heartbeat: Decision::seq & 0xffff, +1 per decision              |
/// | input register   | 4    | min distance [mm], 0xffff unknown                               |
/// | input register   | 5    | speed fraction [1/1000]                                         |
/// | input register   | 6    | age of the latest frame [ms], 0xffff none                       |
/// | holding register | 0    | PLC -> cellguard: nonzero = STOP (one STOP per 0 -> nonzero)    |
/// | holding register | 1    | PLC -> cellguard: the PLC's heartbeat counter                   |
///
/// Writes to coils are refused with exception 01 (ILLEGAL FUNCTION); the input tables cannot be
/// written by protocol. poll() returns a Command{kStop, "modbus"} per rising edge of holding
/// register 0, and a hold while `live.modbus.peer_timeout` > 0 and either no client is connected
/// or holding register 1 has not changed for that long. send() and poll() never throw; close()
/// clears safe_to_move, lets each connected client read that once (at most 250 ms), then stops
/// the server thread. None of this is a safety-rated output.
///
/// Threading: send/poll/close/health from the monitor loop's thread; the server runs its own.
/// Throws std::runtime_error when it cannot listen on `live.modbus.bind`:`port`
/// ("modbus: cannot listen on 127.0.0.1:1502: Address already in use").
std::unique_ptr<live::RobotLink> makeModbusLink(int port, const config::LiveConfig& live,
                                                const live::MonitorClock& clock);

}  // namespace cellguard::robot
