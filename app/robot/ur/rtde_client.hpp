#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "app/live/live_io.hpp"
#include "app/live/message_rate.hpp"
#include "app/robot/ur/rtde_protocol.hpp"
#include "app/robot/ur/tcp_socket.hpp"

namespace cellguard::robot {

/// A failed RTDE handshake: refused protocol, NOT_FOUND / IN_USE field, wrong type, timeout.
class RtdeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RtdeClientOptions {
  std::string host = "127.0.0.1";
  int port = 30004;
  double connect_timeout = 2.0;  ///< [s] the TCP connect, and each handshake reply
  double frequency = 0.0;        ///< [Hz] output rate asked for (protocol v2); 0: the maximum
  int halt_register = 24;        ///< input_int_register_N: 0 = may move, else 1 + state code
  int heartbeat_register = 25;   ///< input_int_register_N: changes with every decision
  int permit_bit = 64;           ///< input_bit_register_N: 1 = may move
  bool speed_slider = false;     ///< also write speed_slider_mask and speed_slider_fraction
};

/// One output package of the controller, as received.
struct RtdeSample {
  live::SteadyTime arrival{};       ///< when the reader thread decoded it
  double controller_time = 0.0;     ///< `timestamp`: [s] since the controller started
  std::array<double, 6> q{};        ///< `actual_q` [rad]
  std::array<double, 6> qd{};       ///< `actual_qd` [rad/s]
  std::int32_t robot_mode = -1;     ///< 7 = RUNNING
  std::int32_t safety_mode = 0;     ///< 1 = NORMAL, 3 = PROTECTIVE_STOP, ...
  std::uint32_t runtime_state = 0;  ///< 2 = PLAYING, 4 = PAUSED, ...
  double speed_scaling = 0.0;       ///< [0, 1]
};

/// The inputs cellguard writes, in one RTDE input package.
struct RtdeInputs {
  std::int32_t halt = 1;         ///< halt register: 0 = may move
  std::int32_t heartbeat = 0;    ///< heartbeat register
  bool permit = false;           ///< permit bit
  double speed_fraction = 0.01;  ///< speed_slider_fraction (only with speed_slider)
};

/// The output fields the client asks for, in recipe order.
const std::vector<std::string>& rtdeOutputNames();
/// The input fields for `options`, in recipe order.
std::vector<std::string> rtdeInputNames(const RtdeClientOptions& options);

/// One RTDE session with a UR controller: handshake (protocol v2, else v1), controller version,
/// output and input recipes, start; then a reader thread that drains the socket all the time
/// (a controller drops a client that stops reading) and queues every output package.
/// Threading: write() may run on any one thread while the reader thread runs; take(), status
/// calls and close() are safe from any thread.
class RtdeClient {
 public:
  explicit RtdeClient(RtdeClientOptions options);
  ~RtdeClient();
  RtdeClient(const RtdeClient&) = delete;
  RtdeClient& operator=(const RtdeClient&) = delete;

  /// Connects and negotiates; starts the stream and the reader thread. Call once. Throws
  /// NetError (connect) or RtdeError (handshake), whose message names the field at fault.
  void connect();

  /// Writes one input package synchronously; returns the steady time right after the write,
  /// or SteadyTime{} when not connected or the write failed (the session is then dropped).
  /// Never throws; bounded by a 1 ms socket wait.
  live::SteadyTime write(const RtdeInputs& inputs);

  /// The packages received since the previous take(), oldest first (at most 10 s' worth).
  std::vector<RtdeSample> take();
  /// The latest package, if any arrived.
  std::optional<RtdeSample> latest() const;

  /// True from a successful connect() until the stream ends (closed, read/write error).
  bool connected() const { return alive_.load(); }
  /// Why the stream ended (empty while connected).
  std::string error() const;
  /// Output packages per second over about the last second.
  double rateHz() const;
  std::uint64_t received() const { return received_.load(); }

  int protocol() const { return protocol_; }
  const rtde::ControllerVersion& version() const { return version_; }
  double frequency() const { return frequency_; }  ///< [Hz] output rate asked for

  /// Stops the reader thread and closes the socket. Idempotent.
  void close();

 private:
  rtde::Package await(rtde::PackageType type, const char* what);
  void negotiateProtocol();
  void setupOutputs();
  void setupInputs();
  void readerLoop();
  void handle(const rtde::Package& p);
  void fail(const std::string& why);

  RtdeClientOptions options_;
  Socket socket_;
  rtde::StreamParser parser_{4096};
  int protocol_ = 0;
  rtde::ControllerVersion version_;
  double frequency_ = 0.0;
  std::uint8_t output_id_ = 0;
  std::vector<rtde::ValueType> output_types_;
  std::uint8_t input_id_ = 0;

  std::thread reader_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> alive_{false};
  std::atomic<std::uint64_t> received_{0};
  std::mutex write_mutex_;  ///< serialises write() and close() on the socket
  mutable std::mutex mutex_;
  std::deque<RtdeSample> queue_;
  mutable live::MessageRate rate_;  ///< data packages over about the last second
  std::optional<RtdeSample> latest_;
  std::string error_;
};

}  // namespace cellguard::robot
