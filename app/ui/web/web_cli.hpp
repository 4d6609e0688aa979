#pragma once

#include <Eigen/Core>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "app/ui/web/recording.hpp"
#include "app/ui/web/web_server.hpp"
#include "config/cell_config.hpp"

namespace cellguard::ui::web {

/// The dashboard as the commands start it: `--http ADDR` (HOST:PORT, or PORT on 127.0.0.1) and
/// `--http-token-file FILE` (else a random token). Prints the address to open, with the token,
/// on `log`, and a warning when the address is not loopback. Throws std::invalid_argument or
/// std::runtime_error on a bad address, an unreadable token file or a port in use. `markers`:
/// the AR view's registration markers the page gets (the projector's, registrationMarkersFor).
std::unique_ptr<WebServer> startDashboard(const config::CellConfig& cell, const std::string& http,
                                          const std::string& token_file, std::ostream& log,
                                          const std::vector<Eigen::Vector3d>& markers = {});

/// The sink that keeps an offline run's snapshots for `process --serve` (RecordingSink).
std::unique_ptr<RecordingSink> makeRecording(const config::CellConfig& cell,
                                             const std::vector<Eigen::Vector3d>& markers = {});

/// Serves `recording` on the dashboard's replay page (/replay) until SIGINT or SIGTERM, or for
/// `seconds` when > 0. Prints the address to open on `log`. Throws like startDashboard.
void serveRecording(const config::CellConfig& cell, const RecordingSink& recording,
                    const std::string& http, const std::string& token_file, double seconds,
                    std::ostream& log);

}  // namespace cellguard::ui::web
