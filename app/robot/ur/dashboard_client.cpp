#include "app/robot/ur/dashboard_client.hpp"

#include <chrono>

namespace cellguard::robot {

namespace {
using Clock = std::chrono::steady_clock;
constexpr std::size_t kMaxLine = 4096;
}  // namespace

const char* commandText(DashboardCommand command) {
  switch (command) {
    case DashboardCommand::kPause:
      return "pause";
    case DashboardCommand::kStop:
      return "stop";
    case DashboardCommand::kRobotMode:
      return "robotmode";
    case DashboardCommand::kSafetyMode:
      return "safetymode";
    case DashboardCommand::kSafetyStatus:
      return "safetystatus";
    case DashboardCommand::kProgramState:
      return "programState";
  }
  return "robotmode";
}

std::vector<std::string> dashboardCommandTexts() {
  std::vector<std::string> out;
  for (auto c : {DashboardCommand::kPause, DashboardCommand::kStop, DashboardCommand::kRobotMode,
                 DashboardCommand::kSafetyMode, DashboardCommand::kSafetyStatus,
                 DashboardCommand::kProgramState}) {
    out.emplace_back(commandText(c));
  }
  return out;
}

DashboardClient::DashboardClient(std::string host, int port, double timeout)
    : host_(std::move(host)), port_(port), timeout_(timeout) {}

void DashboardClient::connect() {
  socket_ = connectTcp(host_, port_, timeout_);
  buffer_.clear();
  greeting_ = readLine("greeting");
}

std::string DashboardClient::request(DashboardCommand command) {
  if (!socket_.valid()) throw DashboardError("dashboard: not connected");
  const std::string line = std::string(commandText(command)) + "\n";
  if (!writeAll(socket_.fd(), reinterpret_cast<const std::uint8_t*>(line.data()), line.size(),
                timeout_)) {
    socket_.close();
    throw DashboardError(std::string("dashboard: cannot send '") + commandText(command) + "'");
  }
  return readLine(commandText(command));
}

std::string DashboardClient::readLine(const char* what) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_));
  while (true) {
    const auto nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    std::uint8_t buf[512];
    long n = -2;
    if (left > 0 && waitReadable(socket_.fd(), left) > 0)
      n = readSome(socket_.fd(), buf, sizeof buf);
    if (n > 0) {
      buffer_.append(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(n));
      if (buffer_.size() <= kMaxLine) continue;
    }
    if (n == -2 && left > 0) continue;
    socket_.close();
    const char* why = n == 0    ? "the server closed the connection"
                      : n > 0   ? "line too long"
                      : n == -1 ? "read failed"
                                : "no reply in time";
    throw DashboardError(std::string("dashboard ") + what + ": " + why);
  }
}

}  // namespace cellguard::robot
