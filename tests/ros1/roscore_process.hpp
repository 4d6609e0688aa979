#pragma once

// A real `roscore -p PORT` on 127.0.0.1 for the ROS 1 tests, with ROS_HOME in a temp dir. ros::init
// reads ROS_MASTER_URI once per process, so every test of a process shares one port; a test
// that kills the master starts it again on the same port.

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace cellguard::test {

class RosCore {
 public:
  /// The process-wide instance; the first call picks the port and sets the environment.
  static RosCore& instance() {
    static RosCore core;
    return core;
  }
  ~RosCore() {
    stop();
    std::error_code ignored;
    std::filesystem::remove_all(home_, ignored);
  }

  /// Starts roscore unless it runs; true once the master accepts connections (15 s at most).
  bool start() {
    if (pid_ > 0) return true;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setpgid(0, 0);
      // A background shell starts us with SIGINT ignored, which exec keeps: roscore would then
      // never shut down on SIGINT.
      ::signal(SIGINT, SIG_DFL);
      ::signal(SIGTERM, SIG_DFL);
      sigset_t none;
      sigemptyset(&none);
      ::sigprocmask(SIG_SETMASK, &none, nullptr);
      const int log = ::open((home_ / "roscore.log").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (log >= 0) {
        ::dup2(log, 1);
        ::dup2(log, 2);
      }
      const std::string port = std::to_string(port_);
      ::execlp("roscore", "roscore", "-p", port.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::setpgid(pid_, pid_);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
    while (std::chrono::steady_clock::now() < deadline) {
      // Ready once the master answers and rosout runs too: a roscore stopped while it still
      // starts rosout leaves that orphaned.
      if (accepting() && childrenOf(pid_).size() >= 2) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return accepting();
  }

  /// Stops roscore (SIGINT, SIGKILL after 3 s) and kills any of its children left behind
  /// (roslaunch puts rosmaster and rosout in process groups of their own).
  void stop() {
    if (pid_ <= 0) return;
    const std::vector<pid_t> children = childrenOf(pid_);
    ::kill(-pid_, SIGINT);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    int status = 0;
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(-pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(-pid_, SIGKILL);                               // any child left behind in the group
    for (pid_t child : children) ::kill(child, SIGKILL);  // gone already, unless orphaned
    pid_ = -1;
    for (int i = 0; i < 150 && accepting(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  int port() const { return port_; }
  const std::filesystem::path& home() const { return home_; }

 private:
  RosCore() {
    port_ = freePort();
    home_ = std::filesystem::temp_directory_path() /
            ("cellguard-ros1-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(home_);
    const std::string uri = "http://127.0.0.1:" + std::to_string(port_);
    ::setenv("ROS_MASTER_URI", uri.c_str(), 1);
    ::setenv("ROS_IP", "127.0.0.1", 1);
    ::unsetenv("ROS_HOSTNAME");
    ::setenv("ROS_HOME", home_.c_str(), 1);
    ::setenv("ROS_LOG_DIR", (home_ / "log").c_str(), 1);
  }

  static std::vector<pid_t> childrenOf(pid_t parent) {
    std::vector<pid_t> found;
    for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
      const std::string name = entry.path().filename().string();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      std::ifstream stat(entry.path() / "stat");
      std::string line;
      std::getline(stat, line);
      const auto close = line.rfind(')');  // "pid (comm) state ppid ..."
      if (close == std::string::npos) continue;
      std::istringstream rest(line.substr(close + 1));
      char state = 0;
      pid_t ppid = 0;
      rest >> state >> ppid;
      if (ppid == parent) found.push_back(static_cast<pid_t>(std::stoi(name)));
    }
    return found;
  }

  static int freePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t size = sizeof(addr);
    ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &size);
    ::close(fd);
    return ntohs(addr.sin_port);
  }

  bool accepting() const {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = htons(static_cast<std::uint16_t>(port_));
    const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0;
    ::close(fd);
    return ok;
  }

  int port_ = 0;
  pid_t pid_ = -1;
  std::filesystem::path home_;
};

}  // namespace cellguard::test
