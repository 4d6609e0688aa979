#include "app/ui/web/web_cli.hpp"

#include <boost/asio/ip/address.hpp>
#include <ostream>

#include "app/ui/web/web_auth.hpp"

namespace cellguard::ui::web {

std::unique_ptr<WebServer> startDashboard(const config::CellConfig& cell, const std::string& http,
                                          const std::string& token_file, std::ostream& log) {
  WebOptions o;
  o.cell_name = cell.name;
  o.robot_margin = cell.zones.robot_margin;
  o.danger_margin = cell.zones.danger_margin;
  parseHttpAddress(http, o);
  if (!token_file.empty()) o.token = readTokenFile(token_file);
  auto server = std::make_unique<WebServer>(o);
  log << "dashboard: " << server->url() << (token_file.empty() ? "" : " (token from file)") << "\n";
  if (!boost::asio::ip::make_address(o.address).is_loopback()) {
    log << "dashboard: WARNING: listening on " << o.address
        << ", reachable from the network; anyone with the token can STOP the robot\n";
  }
  return server;
}

}  // namespace cellguard::ui::web
