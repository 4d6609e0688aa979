#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "app/live/message_rate.hpp"
#include "app/robot/modbus/modbus_map.hpp"

namespace cellguard::robot {

/// What the PLC side wrote and how the connections are, as seen by the server thread.
struct ModbusPeerState {
  std::array<std::uint16_t, modbus_map::kHoldingRegisterCount> holding{};
  std::uint64_t stop_edges = 0;  ///< STOP register changes 0 -> nonzero since the start
  std::chrono::steady_clock::time_point heartbeat_changed;  ///< start, or last change
  std::chrono::steady_clock::time_point last_request;       ///< {} before the first request
  int clients = 0;                                          ///< connections open now
  std::uint64_t accepted = 0;  ///< connections accepted since the start
  double request_rate = 0.0;   ///< requests per second over about the last second
  bool running = false;        ///< false once the thread stopped (close or a socket error)
  std::string error;           ///< why the thread stopped on its own; empty otherwise
};

/// A Modbus TCP server (libmodbus) on its own thread, which alone owns the libmodbus context
/// and every socket. It serves up to kMaxClients connections at once with select(); the tables
/// cellguard publishes and the registers the PLC writes cross threads under one mutex, held only
/// to copy values (never while a socket is written). Writes to coils are refused with exception
/// ILLEGAL_FUNCTION; function codes other than 0x01-0x04, 0x06, 0x10, 0x11, 0x16, 0x17 likewise.
class ModbusServer {
 public:
  static constexpr int kMaxClients = 16;

  /// Listens on `bind`:`port` and starts the thread. Throws std::runtime_error
  /// ("modbus: cannot listen on 127.0.0.1:1502: Address already in use") when it cannot.
  ModbusServer(const std::string& bind, int port);
  ~ModbusServer();  ///< stop(0)
  ModbusServer(const ModbusServer&) = delete;
  ModbusServer& operator=(const ModbusServer&) = delete;

  /// Replaces the published tables; clients see them from their next request. Thread-safe.
  void publish(const modbus_map::OutputTables& tables);
  /// A copy of the peer state. Thread-safe.
  ModbusPeerState peer() const;
  /// Stops the thread: it keeps serving until every open connection made one request after
  /// this call (so a polling PLC reads what was published last) or `grace` passed, then closes
  /// every socket and joins. Idempotent.
  void stop(std::chrono::milliseconds grace);

 private:
  struct Loop;
  void run();
  bool stopNow(const Loop& loop) const;
  void acceptClient();
  /// Receives and answers one request on `fd`; false when the connection must close.
  /// `after_stop`: set when the reply carried the tables published before stop().
  bool serve(int fd, bool& after_stop);

  mutable std::mutex mutex_;
  modbus_map::OutputTables published_ = modbus_map::initialTables();
  ModbusPeerState peer_;
  mutable live::MessageRate rate_;
  bool stop_requested_ = false;
  std::chrono::steady_clock::time_point stop_deadline_;
  std::unique_ptr<Loop> loop_;  // the context and sockets; touched by the thread only
  std::thread thread_;
};

}  // namespace cellguard::robot
