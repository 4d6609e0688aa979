#pragma once

// Private to cellguard_modbus and its fuzz harness (tests/fuzz/fuzz_modbus.cpp): how the server
// sets up libmodbus and answers one request, apart from its sockets and thread.

#include <modbus/modbus.h>

#include <cstdint>

#include "app/robot/modbus/modbus_map.hpp"

namespace cellguard::robot::modbus_request {

/// The server's libmodbus timeouts on `ctx`: a stalled or malformed request costs at most
/// 100 ms (indication and byte timeouts) and a flush after a bad request 10 ms.
void configure(modbus_t* ctx);

/// The server's tables: kBitCount coils and discrete inputs, the holding and input registers of
/// modbus_map. Null when out of memory; free with modbus_mapping_free.
modbus_mapping_t* newMapping();

/// Answers one request that modbus_receive() returned (`length` > 0 bytes at `request`, on the
/// socket set in `ctx`) from `published`: reads and register writes through modbus_reply,
/// coil writes and unknown function codes with exception ILLEGAL_FUNCTION. Returns what
/// libmodbus returned: negative when the reply could not be sent (the connection must close).
int answer(modbus_t* ctx, const std::uint8_t* request, int length, modbus_mapping_t& map,
           const modbus_map::OutputTables& published);

}  // namespace cellguard::robot::modbus_request
