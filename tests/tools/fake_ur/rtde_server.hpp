#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/robot/ur/rtde_protocol.hpp"
#include "app/robot/ur/tcp_socket.hpp"
#include "tests/tools/fake_ur/robot_sim.hpp"

namespace cellguard::fake_ur {

/// fake_ur's RTDE server: any number of sessions, each with its own protocol version, output
/// recipe and input recipes. Answers NOT_FOUND for fields the controller lacks and IN_USE for
/// inputs another open session set up. Single-threaded: main.cpp's poll loop calls it.
class RtdeServer {
 public:
  RtdeServer(robot::Socket listener, const Options& options, RobotSim& sim);

  int listenFd() const { return listener_.fd(); }
  void accept();
  /// File descriptors of the sessions, and whether each has bytes waiting to go out.
  std::vector<std::pair<int, bool>> sessionFds() const;
  /// The session on `fd` is readable / writable.
  void onReadable(int fd);
  void onWritable(int fd);
  /// Sends output packages to the started sessions whose time has come ([s], log clock).
  void stream(double now);
  void closeAll();

 private:
  struct InputRecipe {
    std::vector<std::string> names;
    std::vector<robot::rtde::ValueType> types;
  };
  struct Session {
    int id = 0;
    robot::Socket socket;
    robot::rtde::StreamParser parser{8192};
    int protocol = 1;
    bool started = false;
    std::uint8_t output_id = 0;
    std::vector<std::string> output_names;
    double period = 0.0;  ///< [s]
    double next_send = 0.0;
    std::map<std::uint8_t, InputRecipe> inputs;
    robot::rtde::Bytes out;  ///< bytes waiting for the socket
  };

  void handle(Session& s, const robot::rtde::Package& p);
  void setupOutputs(Session& s, const robot::rtde::Bytes& payload);
  void setupInputs(Session& s, const robot::rtde::Bytes& payload);
  void inputData(Session& s, const robot::rtde::Bytes& payload);
  void queue(Session& s, const robot::rtde::Bytes& bytes);
  void flush(Session& s);
  void drop(int fd, const std::string& why);
  std::string ownerOf(const std::string& input, int session) const;

  robot::Socket listener_;
  Options options_;
  RobotSim& sim_;
  std::map<int, std::unique_ptr<Session>> sessions_;  ///< by fd
  std::map<std::string, int> owners_;                 ///< input name -> session id
  int next_id_ = 1;
  std::uint8_t next_recipe_ = 1;
};

}  // namespace cellguard::fake_ur
