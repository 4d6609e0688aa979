// fake_ur: a test double of a Universal Robots controller on 127.0.0.1 for cellguard's tests.
// It speaks RTDE (port --rtde-port) and the dashboard protocol (--dashboard-port), plays the
// joints of --trajectory while the permit, halt and heartbeat inputs allow it (RobotSim), and
// logs everything it receives as JSON lines to --log. Prints
// "fake_ur: rtde 127.0.0.1:N dashboard 127.0.0.1:M" once it listens; exits on SIGTERM/SIGINT or
// after --duration.
#include <poll.h>
#include <signal.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <vector>

#include "tests/tools/fake_ur/dashboard_server.hpp"
#include "tests/tools/fake_ur/rtde_server.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void onSignal(int) { g_stop = 1; }

using cellguard::fake_ur::DashboardServer;
using cellguard::fake_ur::EventLog;
using cellguard::fake_ur::RtdeServer;

/// Waits for socket events until `timeout` [s]; dispatches them.
void pollOnce(RtdeServer& rtde, DashboardServer& dash, double timeout) {
  std::vector<pollfd> fds = {{rtde.listenFd(), POLLIN, 0}, {dash.listenFd(), POLLIN, 0}};
  for (const auto& [fd, pending] : rtde.sessionFds()) {
    fds.push_back({fd, static_cast<short>(POLLIN | (pending ? POLLOUT : 0)), 0});
  }
  const std::size_t first_dash = fds.size();
  for (int fd : dash.sessionFds()) fds.push_back({fd, POLLIN, 0});
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(timeout);
  ts.tv_nsec = static_cast<long>((timeout - static_cast<double>(ts.tv_sec)) * 1e9);
  if (::ppoll(fds.data(), fds.size(), &ts, nullptr) <= 0) return;
  if (fds[0].revents & POLLIN) rtde.accept();
  if (fds[1].revents & POLLIN) dash.accept();
  for (std::size_t i = 2; i < fds.size(); ++i) {
    const short ev = fds[i].revents;
    if (i < first_dash) {
      if (ev & POLLOUT) rtde.onWritable(fds[i].fd);
      if (ev & (POLLIN | POLLHUP | POLLERR)) rtde.onReadable(fds[i].fd);
    } else if (ev & (POLLIN | POLLHUP | POLLERR)) {
      dash.onReadable(fds[i].fd);
    }
  }
}

int run(const cellguard::fake_ur::Options& o) {
  const auto ends = [&](const std::string& suffix) {
    return o.trajectory.size() > suffix.size() &&
           o.trajectory.compare(o.trajectory.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  auto trajectory = ends(".yaml") || ends(".yml")
                        ? cellguard::fake_ur::Trajectory::fromScenario(o.trajectory)
                        : cellguard::fake_ur::Trajectory::load(o.trajectory);
  EventLog log(o.log);
  cellguard::fake_ur::RobotSim sim(o, std::move(trajectory), log);
  int rtde_port = 0, dash_port = 0;
  RtdeServer rtde(cellguard::robot::listenTcp("127.0.0.1", o.rtde_port, rtde_port), o, sim);
  DashboardServer dash(cellguard::robot::listenTcp("127.0.0.1", o.dashboard_port, dash_port), sim);
  sim.log("start", {{"rtde_port", rtde_port},
                    {"dashboard_port", dash_port},
                    {"version", cellguard::robot::rtde::toString(o.version)},
                    {"rate", o.rate}});
  std::printf("fake_ur: rtde 127.0.0.1:%d dashboard 127.0.0.1:%d\n", rtde_port, dash_port);
  std::fflush(stdout);
  const double period = 1.0 / o.rate;
  double next_tick = log.now();
  while (g_stop == 0 && (o.duration <= 0 || log.now() < o.duration)) {
    const double wait = next_tick - log.now();
    if (wait > 0) {
      pollOnce(rtde, dash, wait);
      continue;
    }
    // Fell far behind (a loaded machine): skip ticks like a busy controller instead of bursting.
    next_tick = std::max(next_tick + period, log.now() - period);
    sim.tick(period);
    rtde.stream(log.now());
    pollOnce(rtde, dash, 0.0);
  }
  rtde.closeAll();
  dash.closeAll();
  sim.log("exit", {{"reason", g_stop != 0 ? "signal" : "duration"}});
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  ::sigaction(SIGTERM, &sa, nullptr);
  ::sigaction(SIGINT, &sa, nullptr);
  ::signal(SIGPIPE, SIG_IGN);
  try {
    return run(cellguard::fake_ur::parseOptions(argc, argv));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fake_ur: %s\n%s", e.what(), cellguard::fake_ur::usage());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fake_ur: %s\n", e.what());
    return 1;
  }
}
