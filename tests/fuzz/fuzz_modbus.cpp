// Fuzzes the Modbus TCP server's request handling: the input is what one PLC connection sends.
// It goes through a socket pair into libmodbus's modbus_receive and the server's own answer
// (app/robot/modbus/modbus_server.cpp, modbus_request::answer) request by request, exactly as
// ModbusServer::serve does, until the stream ends. The server must never let a client change
// the published tables: the coil and the input registers stay what cellguard published.
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>

#include "app/robot/modbus/modbus_request.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

namespace {

using namespace cellguard::robot;

struct Server {
  Server() : ctx(modbus_new_tcp("127.0.0.1", 1502)), map(modbus_request::newMapping()) {
    if (!ctx || !map) std::abort();
    modbus_request::configure(ctx);
    // libmodbus sleeps the response timeout before flushing after a malformed request; 1 us
    // instead of the server's 10 ms keeps the fuzzer fast and changes nothing else.
    modbus_set_response_timeout(ctx, 0, 1);
  }
  ~Server() {
    modbus_mapping_free(map);
    modbus_free(ctx);
  }
  modbus_t* ctx;
  modbus_mapping_t* map;
};

void drain(int fd) {
  std::uint8_t buf[4096];
  while (recv(fd, buf, sizeof buf, MSG_DONTWAIT) > 0) {
  }
}

}  // namespace

CELLGUARD_FUZZ_TARGET(modbus) {
  static Server server;
  if (size > 60000) return 0;  // one socket buffer: the write below must not block
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM, 0, sv) != 0) std::abort();
  if (size > 0 && write(sv[1], data, size) != static_cast<ssize_t>(size)) std::abort();
  shutdown(sv[1], SHUT_WR);
  modbus_map::OutputTables published = modbus_map::initialTables();
  published.safe_to_move = size % 2 == 1;
  published.input[modbus_map::kHeartbeat] = static_cast<std::uint16_t>(size);
  modbus_set_socket(server.ctx, sv[0]);
  for (int n = 0; n < 10000; ++n) {
    std::uint8_t request[MODBUS_TCP_MAX_ADU_LENGTH];
    const int length = modbus_receive(server.ctx, request);
    if (length < 0) break;  // the end of the stream, or a malformed request
    if (length == 0) continue;
    const int sent = modbus_request::answer(server.ctx, request, length, *server.map, published);
    drain(sv[1]);
    if (server.map->tab_bits[modbus_map::kSafeToMove] != (published.safe_to_move ? 1 : 0)) {
      std::abort();  // a client wrote the coil
    }
    for (int r = 0; r < modbus_map::kInputRegisterCount; ++r) {
      if (server.map->tab_input_registers[r] != published.input[r]) std::abort();
    }
    if (sent < 0) break;
  }
  modbus_set_socket(server.ctx, -1);
  close(sv[0]);
  close(sv[1]);
  return 0;
}
