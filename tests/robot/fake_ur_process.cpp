#include "tests/robot/fake_ur_process.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace cellguard::robot::test {

namespace {

using Clock = std::chrono::steady_clock;

/// Reads the "fake_ur: rtde 127.0.0.1:N dashboard 127.0.0.1:M" line from `fd` within 5 s.
std::string readPortsLine(int fd) {
  std::string line;
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (line.find('\n') == std::string::npos && Clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    char buf[256];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) break;
    line.append(buf, static_cast<std::size_t>(n));
  }
  return line;
}

bool reap(pid_t pid, double timeout, int& status) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout);
  while (Clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

}  // namespace

TempDir::TempDir() {
  char pattern[] = "/tmp/cellguard_ur_XXXXXX";
  const char* dir = ::mkdtemp(pattern);
  if (dir == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = dir;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string writeLinearTrajectory(const std::string& dir) {
  const std::string path = dir + "/joints.csv";
  std::ofstream out(path);
  out << "timestamp,q1,q2,q3,q4,q5,q6,gripper,carried_object\n";
  for (int i = 0; i <= 60; ++i) {
    out << i;
    for (double k : kSlopes) out << ',' << k * i;
    out << ",0,\n";
  }
  return path;
}

FakeUr::FakeUr(const std::string& dir, std::vector<std::string> extra, int rtde_port,
               int dashboard_port) {
  log_ = dir + "/fake_ur_" + std::to_string(Clock::now().time_since_epoch().count()) + ".jsonl";
  std::vector<std::string> args = {CELLGUARD_FAKE_UR,
                                   "--rtde-port",
                                   std::to_string(rtde_port),
                                   "--dashboard-port",
                                   std::to_string(dashboard_port),
                                   "--trajectory",
                                   writeLinearTrajectory(dir),
                                   "--log",
                                   log_};
  args.insert(args.end(), extra.begin(), extra.end());
  int out[2];
  if (::pipe(out) != 0) throw std::runtime_error("pipe failed");
  pid_ = ::fork();
  if (pid_ == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    ::close(out[0]);
    ::close(out[1]);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  ::close(out[1]);
  const std::string line = readPortsLine(out[0]);
  ::close(out[0]);
  if (std::sscanf(line.c_str(), "fake_ur: rtde 127.0.0.1:%d dashboard 127.0.0.1:%d", &rtde_port_,
                  &dashboard_port_) != 2) {
    kill();
    throw std::runtime_error("fake_ur did not start: '" + line + "'");
  }
}

FakeUr::~FakeUr() { terminate(); }

std::vector<nlohmann::json> FakeUr::log() const {
  std::vector<nlohmann::json> lines;
  std::ifstream in(log_);
  std::string line;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // a line without its newline is still being written
    lines.push_back(nlohmann::json::parse(line, nullptr, false));
  }
  return lines;
}

nlohmann::json FakeUr::waitFor(const std::function<bool(const nlohmann::json&)>& match,
                               double timeout) const {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout);
  do {
    for (const auto& j : log()) {
      if (!j.is_discarded() && match(j)) return j;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  } while (Clock::now() < deadline);
  return nullptr;
}

void FakeUr::kill() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  reap(pid_, 5.0, status);
  pid_ = -1;
}

int FakeUr::terminate() {
  if (pid_ <= 0) return -1;
  ::kill(pid_, SIGCONT);  // in case a test stopped it
  ::kill(pid_, SIGTERM);
  int status = 0;
  const bool done = reap(pid_, 2.0, status);
  if (!done) kill();
  pid_ = -1;
  return done && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace cellguard::robot::test
