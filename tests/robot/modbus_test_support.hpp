#pragma once

#include <arpa/inet.h>
#include <modbus/modbus.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "tests/support/wait_for.hpp"

namespace cellguard::test {

/// A TCP port on 127.0.0.1 that was free a moment ago (bound to port 0, then released).
inline int freeLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t size = sizeof(addr);
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &size) != 0) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("no free port");
  }
  ::close(fd);
  return ntohs(addr.sin_port);
}

/// A real libmodbus TCP client connected to 127.0.0.1:port, 1 s response timeout.
class ModbusClient {
 public:
  explicit ModbusClient(int port) : ctx_(modbus_new_tcp("127.0.0.1", port)) {
    if (!ctx_) throw std::runtime_error("modbus_new_tcp failed");
    modbus_set_response_timeout(ctx_, 1, 0);
    connected_ = modbus_connect(ctx_) == 0;
  }
  ~ModbusClient() {
    if (connected_) modbus_close(ctx_);
    modbus_free(ctx_);
  }
  ModbusClient(const ModbusClient&) = delete;
  ModbusClient& operator=(const ModbusClient&) = delete;

  bool connected() const { return connected_; }
  modbus_t* ctx() { return ctx_; }
  void disconnect() {
    if (connected_) modbus_close(ctx_);
    connected_ = false;
  }

 private:
  modbus_t* ctx_;
  bool connected_ = false;
};

}  // namespace cellguard::test
