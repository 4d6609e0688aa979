#pragma once

#include <sys/types.h>

#include <array>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cellguard::robot::test {

/// Slopes of the test trajectory: q_j(t) = kSlopes[j] * t [rad], t in [0, 60] s.
constexpr std::array<double, 6> kSlopes = {0.01, 0.02, -0.01, 0.005, 0.03, -0.02};

/// A fresh directory under /tmp for one test, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Writes the linear test trajectory (kSlopes) as a joints.csv; returns its path.
std::string writeLinearTrajectory(const std::string& dir);

/// fake_ur started as a real process on 127.0.0.1. The constructor waits (at most 5 s) for the
/// ports line; the destructor terminates it (SIGTERM, then SIGKILL after 2 s).
class FakeUr {
 public:
  /// `rtde_port` / `dashboard_port` 0: free ports. `extra`: more command-line options.
  FakeUr(const std::string& dir, std::vector<std::string> extra = {}, int rtde_port = 0,
         int dashboard_port = 0);
  ~FakeUr();
  FakeUr(const FakeUr&) = delete;
  FakeUr& operator=(const FakeUr&) = delete;

  int rtdePort() const { return rtde_port_; }
  int dashboardPort() const { return dashboard_port_; }
  const std::string& logPath() const { return log_; }
  pid_t pid() const { return pid_; }

  /// Every complete line of the log so far.
  std::vector<nlohmann::json> log() const;
  /// Polls the log until `match` holds for one line, for at most `timeout` [s]; that line or
  /// null.
  nlohmann::json waitFor(const std::function<bool(const nlohmann::json&)>& match,
                         double timeout) const;
  /// SIGKILL and reap: the sockets die without a goodbye.
  void kill();
  /// SIGTERM and reap (bounded); returns the exit status or -1.
  int terminate();

 private:
  pid_t pid_ = -1;
  int rtde_port_ = 0;
  int dashboard_port_ = 0;
  std::string log_;
};

}  // namespace cellguard::robot::test
