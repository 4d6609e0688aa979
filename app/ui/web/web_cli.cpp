#include "app/ui/web/web_cli.hpp"

#include <signal.h>

#include <boost/asio/ip/address.hpp>
#include <chrono>
#include <cstdio>
#include <ostream>

#include "app/ui/web/web_auth.hpp"

namespace cellguard::ui::web {

namespace {

WebOptions optionsFor(const config::CellConfig& cell, const std::string& http,
                      const std::string& token_file) {
  WebOptions o;
  o.cell_name = cell.name;
  o.robot_margin = cell.zones.robot_margin;
  o.danger_margin = cell.zones.danger_margin;
  parseHttpAddress(http, o);
  if (!token_file.empty()) o.token = readTokenFile(token_file);
  return o;
}

void warnIfOpen(const WebOptions& o, std::ostream& log) {
  if (!boost::asio::ip::make_address(o.address).is_loopback()) {
    log << "dashboard: WARNING: listening on " << o.address
        << ", reachable from the network; anyone with the token can STOP the robot\n";
  }
}

}  // namespace

std::unique_ptr<WebServer> startDashboard(const config::CellConfig& cell, const std::string& http,
                                          const std::string& token_file, std::ostream& log,
                                          const std::vector<Eigen::Vector3d>& markers) {
  WebOptions o = optionsFor(cell, http, token_file);
  o.markers = markers;
  auto server = std::make_unique<WebServer>(o);
  log << "dashboard: " << server->url() << (token_file.empty() ? "" : " (token from file)") << "\n";
  if (!markers.empty()) {
    log << "dashboard: AR registration markers at (x, y) [m]:";
    char text[48];
    for (std::size_t i = 0; i < markers.size(); ++i) {
      std::snprintf(text, sizeof text, " %zu (%.3f, %.3f)", i + 1, markers[i].x(), markers[i].y());
      log << text;
    }
    log << "\n";
  }
  warnIfOpen(o, log);
  return server;
}

std::unique_ptr<RecordingSink> makeRecording(const config::CellConfig& cell,
                                             const std::vector<Eigen::Vector3d>& markers) {
  RecordingSink::Options o;
  o.markers = markers;
  o.cell_name = cell.name;
  o.robot_margin = cell.zones.robot_margin;
  o.danger_margin = cell.zones.danger_margin;
  return std::make_unique<RecordingSink>(o);
}

void serveRecording(const config::CellConfig& cell, const RecordingSink& recording,
                    const std::string& http, const std::string& token_file, double seconds,
                    std::ostream& log) {
  WebOptions o = optionsFor(cell, http, token_file);
  o.recording = std::make_shared<const std::string>(recording.document());
  // SIGINT and SIGTERM are taken by sigtimedwait below, here and in the server's thread.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  sigset_t before;
  pthread_sigmask(SIG_BLOCK, &stop_signals, &before);
  {
    WebServer server(o);
    std::string url = server.url();
    url.replace(url.find("/?token="), 1, "/replay");
    log << "dashboard: the run's " << recording.frames() << " snapshots at " << url
        << (seconds > 0 ? "" : "; Ctrl-C stops") << "\n";
    warnIfOpen(o, log);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    const timespec step{0, 200 * 1000 * 1000};
    while (seconds <= 0 || std::chrono::steady_clock::now() < end) {
      if (sigtimedwait(&stop_signals, nullptr, &step) > 0) break;
    }
  }
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
}

}  // namespace cellguard::ui::web
