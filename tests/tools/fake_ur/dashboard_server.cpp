#include "tests/tools/fake_ur/dashboard_server.hpp"

#include <sys/socket.h>

namespace cellguard::fake_ur {

DashboardServer::DashboardServer(robot::Socket listener, RobotSim& sim)
    : listener_(std::move(listener)), sim_(sim) {}

void DashboardServer::accept() {
  const int fd = ::accept4(listener_.fd(), nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
  if (fd < 0) return;
  sessions_[fd] = {robot::Socket(fd), std::string()};
  sim_.log("connect", {{"port", "dashboard"}});
  reply(fd, "Connected: Universal Robots Dashboard Server");
}

std::vector<int> DashboardServer::sessionFds() const {
  std::vector<int> out;
  for (const auto& entry : sessions_) out.push_back(entry.first);
  return out;
}

void DashboardServer::onReadable(int fd) {
  const auto it = sessions_.find(fd);
  if (it == sessions_.end()) return;
  std::uint8_t buf[1024];
  const long n = robot::readSome(fd, buf, sizeof buf);
  if (n == 0 || n == -1) return drop(fd, n == 0 ? "closed by the client" : "read error");
  if (n < 0) return;
  std::string& buffer = it->second.second;
  buffer.append(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(n));
  for (auto nl = buffer.find('\n'); nl != std::string::npos; nl = buffer.find('\n')) {
    const std::string line = buffer.substr(0, nl);
    buffer.erase(0, nl + 1);
    const std::string answer = sim_.dashboard(line);
    reply(fd, answer);
    if (sessions_.count(fd) == 0) return;  // the write failed
    if (answer == "Disconnected") return drop(fd, "quit");
  }
  if (buffer.size() > 4096) drop(fd, "line too long");
}

void DashboardServer::reply(int fd, const std::string& line) {
  const std::string text = line + "\n";
  // Replies are short; a client that cannot take 1 s of them is gone.
  if (!robot::writeAll(fd, reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), 1.0)) {
    drop(fd, "write failed");
  }
}

void DashboardServer::drop(int fd, const std::string& why) {
  if (sessions_.erase(fd) > 0) sim_.log("disconnect", {{"port", "dashboard"}, {"reason", why}});
}

void DashboardServer::closeAll() {
  while (!sessions_.empty()) drop(sessions_.begin()->first, "fake_ur exits");
  listener_.close();
}

}  // namespace cellguard::fake_ur
