#pragma once

#include <map>
#include <string>
#include <vector>

#include "app/robot/ur/tcp_socket.hpp"
#include "tests/tools/fake_ur/robot_sim.hpp"

namespace cellguard::fake_ur {

/// fake_ur's dashboard server: a greeting on connect, then one reply line per command line
/// (RobotSim::dashboard). Single-threaded: main.cpp's poll loop calls it.
class DashboardServer {
 public:
  DashboardServer(robot::Socket listener, RobotSim& sim);

  int listenFd() const { return listener_.fd(); }
  void accept();
  std::vector<int> sessionFds() const;
  void onReadable(int fd);
  void closeAll();

 private:
  void reply(int fd, const std::string& line);
  void drop(int fd, const std::string& why);

  robot::Socket listener_;
  RobotSim& sim_;
  std::map<int, std::pair<robot::Socket, std::string>> sessions_;  ///< fd -> socket, buffer
};

}  // namespace cellguard::fake_ur
