#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/ui/ui_frame.hpp"

namespace cellguard::ui::web {

/// Where and how the dashboard is served.
struct WebOptions {
  std::string address = "127.0.0.1";  ///< the address to bind; loopback unless told otherwise
  unsigned short port = 8080;         ///< 0: any free port (see WebServer::port())
  std::string token;                  ///< the access token; empty: a random one (randomToken)
  double rate_hz = 20.0;              ///< snapshots wanted per second (UiSink::maxRateHz)
  double write_timeout_s = 2.0;  ///< a client that has not taken a message for this long [s] is
                                 ///< dropped (it is never waited for: it only misses frames)
  int send_buffer_bytes = 256 * 1024;  ///< SO_SNDBUF of each WebSocket: bounds what a slow
                                       ///< client can hold in the kernel
  int max_clients = 16;                ///< WebSocket clients at once; more are refused (503)
  double history_s = 300.0;            ///< [s] of distance and latency sent to a new client
  int event_backlog = 200;             ///< events of the past a new client gets
  bool log_refusals = true;            ///< a line on stderr per refused request
  // What the page shows about the cell beside the snapshots (UiFrame does not carry them).
  std::string cell_name;
  double robot_margin = 0.10;   ///< ω [m]: the distance plot's Z_r edge
  double danger_margin = 0.25;  ///< Δω [m]: Z_d's width beyond it
  /// [m, robot frame] The AR view's registration markers (ui::registrationMarkers: the points
  /// the projector shows), sent in the cell message; empty: the page places its own.
  std::vector<Eigen::Vector3d> markers;
  /// A recorded run (RecordingSink::document()) served at /recording.json for the replay page
  /// /replay; null: none (a live monitor).
  std::shared_ptr<const std::string> recording;
};

/// `host:port` or `port` (then on 127.0.0.1) as WebOptions' address and port. Throws
/// std::invalid_argument on a malformed address or port.
void parseHttpAddress(const std::string& text, WebOptions& options);

/// The web dashboard (app/ui/web/page, docs/operator-ui.md): an HTTP + WebSocket server on its
/// own I/O thread, as an operator view. publish() only hands the newest snapshot over; the I/O
/// thread encodes it once and sends it to every WebSocket client that has taken the previous
/// one (a client still busy skips frames; one that takes nothing for write_timeout_s is
/// dropped). Every request needs the token (Authorization: Bearer, ?token= on the first load,
/// then an HttpOnly SameSite=Strict cookie); requests without it get 401, a WebSocket upgrade
/// whose Origin is not the Host gets 403, and every refusal is logged. The only command it
/// takes is STOP (POST /stop, or {"type":"stop"} on the WebSocket).
class WebServer : public UiSink {
 public:
  /// Binds and starts serving. Throws std::runtime_error when the address cannot be bound or
  /// /dev/urandom cannot give a token.
  explicit WebServer(WebOptions options);
  ~WebServer() override;
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  unsigned short port() const;
  const std::string& token() const;
  /// "http://ADDRESS:PORT/?token=TOKEN": the address to open in a browser.
  std::string url() const;

  void publish(std::shared_ptr<const UiFrame> frame) override;
  double maxRateHz() const override;
  std::vector<perception::Command> takeCommands() override;
  live::LinkHealth health() const override;
  void close() override;

  /// Counters since the start (any thread).
  struct Stats {
    std::uint64_t frames_sent = 0;  ///< WebSocket frame messages, over all clients
    std::uint64_t refused = 0;      ///< requests refused (401, 403, 405, 503)
    std::uint64_t dropped = 0;      ///< clients dropped for not taking messages
    int clients = 0;                ///< WebSocket clients now
  };
  Stats stats() const;
  /// The refusals' log lines, oldest first (at most the latest 100).
  std::vector<std::string> refusals() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace cellguard::ui::web
