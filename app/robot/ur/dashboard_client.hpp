#pragma once

#include <string>
#include <vector>

#include "app/robot/ur/tcp_socket.hpp"

namespace cellguard::robot {

/// A dashboard request that failed: no connection, no reply within the timeout, peer closed.
class DashboardError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The only dashboard commands cellguard can send. Deliberately absent: `play`, `unlock
/// protective stop`, `power on`, `brake release`, `close safety popup`, `restart safety`:
/// resuming or re-arming a robot needs a person at the pendant (UR prohibits automatic reset
/// of protective stops), so this client has no way to send them.
enum class DashboardCommand {
  kPause,
  kStop,
  kRobotMode,
  kSafetyMode,
  kSafetyStatus,
  kProgramState
};

/// The text of a command as sent (without the newline), e.g. "pause", "programState".
const char* commandText(DashboardCommand command);
/// Every command text this client can ever send.
std::vector<std::string> dashboardCommandTexts();

/// Client of the UR dashboard server (TCP 29999): ASCII lines, a greeting on connect, one reply
/// line per command. Operator level, not a safety function. Not thread-safe: one thread uses it.
class DashboardClient {
 public:
  /// `timeout` [s]: the connect, the greeting and each reply.
  DashboardClient(std::string host, int port, double timeout);

  /// Connects and reads the greeting ("Connected: Universal Robots Dashboard Server").
  /// Throws NetError or DashboardError.
  void connect();
  bool connected() const { return socket_.valid(); }
  const std::string& greeting() const { return greeting_; }
  void close() { socket_.close(); }

  /// Each sends its command and returns the reply line (without the newline). Throws
  /// DashboardError (and closes the connection) on timeout or a closed peer.
  std::string pause() { return request(DashboardCommand::kPause); }          ///< "Pausing program"
  std::string stop() { return request(DashboardCommand::kStop); }            ///< "Stopped"
  std::string robotMode() { return request(DashboardCommand::kRobotMode); }  ///< "Robotmode: …"
  std::string safetyMode() { return request(DashboardCommand::kSafetyMode); }
  std::string safetyStatus() { return request(DashboardCommand::kSafetyStatus); }  ///< SW 5.4+
  std::string programState() { return request(DashboardCommand::kProgramState); }

  std::string request(DashboardCommand command);

 private:
  std::string readLine(const char* what);

  std::string host_;
  int port_;
  double timeout_;
  Socket socket_;
  std::string buffer_;
  std::string greeting_;
};

}  // namespace cellguard::robot
