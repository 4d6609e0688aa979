#pragma once

// The web server's insides, shared by web_server.cpp (the server, its feed and timer),
// web_http.cpp (HTTP requests and the token check) and web_socket.cpp (WebSocket clients).
// Everything but the members under `mutex` is touched by the I/O thread only.

#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <deque>
#include <future>
#include <mutex>
#include <thread>

#include "app/ui/web/web_server.hpp"

namespace cellguard::ui::web {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = boost::beast::http;
namespace websocket = boost::beast::websocket;
using tcp = boost::asio::ip::tcp;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

class WsSession;
class HttpSession;

struct WebServer::Impl : std::enable_shared_from_this<WebServer::Impl> {
  explicit Impl(WebOptions o);

  WebOptions options;
  asio::io_context ioc;
  tcp::acceptor acceptor{ioc};
  asio::steady_timer tick{ioc};
  std::thread thread;
  std::promise<void> finished;  // set when the I/O thread's run() returns
  unsigned short port = 0;

  // Shared with the monitor loop's thread (publish, takeCommands, health).
  mutable std::mutex mutex;
  std::vector<std::shared_ptr<const UiFrame>> pending;  // newest last, bounded
  std::int64_t pending_wall_ms = 0;  // when the newest of them was published [ms, wall clock]
  std::vector<perception::Command> commands;
  std::deque<std::string> refusal_log;
  std::atomic<bool> notify_posted{false};
  std::atomic<bool> closed{false};
  std::atomic<std::uint64_t> frames_sent{0};
  std::atomic<std::uint64_t> refused{0};
  std::atomic<std::uint64_t> dropped{0};
  std::atomic<int> clients{0};
  std::atomic<double> send_rate_hz{0.0};
  std::atomic<double> last_publish{-1.0};

  // I/O thread only.
  std::vector<std::shared_ptr<WsSession>> sessions;
  std::vector<std::weak_ptr<HttpSession>> http_sessions;
  std::string cell_message;        // the latest "cell" message
  std::string cell_key;            // the grid it was made for
  std::string frame_body;          // the latest frame message without its "type" and events
  std::uint64_t frame_seq = 0;     // +1 per frame taken from `pending`
  std::deque<std::string> events;  // dumped event JSON, the latest event_backlog * 4
  std::uint64_t next_event = 0;    // the number the next event gets
  struct Point {
    double t, distance, latency;
    int state;
  };
  std::deque<Point> history;
  std::uint64_t sent_at_last_tick = 0;
  std::chrono::steady_clock::time_point last_tick = std::chrono::steady_clock::now();

  void start();
  void accept();
  void onTick();
  void takePending();  // posted by publish()
  void shutdown();
  /// The frame message for a client that has seen events up to `event_cursor` (exclusive).
  std::string frameFor(std::uint64_t event_cursor) const;
  std::string historyMessage() const;
  void refuse(const std::string& line);
  void addCommand(perception::Command command);
  void remove(const WsSession* session);
};

/// One HTTP connection: reads requests, answers them or hands an upgrade to a WsSession.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(std::shared_ptr<WebServer::Impl> server, tcp::socket socket);
  void start();
  void close();

 private:
  void read();
  void onRequest();
  void send(std::shared_ptr<Response> response);
  void upgrade();

  std::shared_ptr<WebServer::Impl> server_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::unique_ptr<http::request_parser<http::string_body>> parser_;
  std::string peer_;
};

/// One WebSocket client: sends the cell once, the history, then the newest frame whenever the
/// previous message has left (and, once the client sends acks, has been acknowledged); reads
/// STOP and acks.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(std::shared_ptr<WebServer::Impl> server, tcp::socket socket, std::string peer);
  void start(Request request);
  /// A new frame or cell message is there: sends it if nothing is being written.
  void offer();
  /// Drops the client when a message has been leaving for longer than `timeout`.
  bool stalled(std::chrono::steady_clock::duration timeout) const;
  void close();
  const std::string& peer() const { return peer_; }

 private:
  void onAccept(beast::error_code ec);
  void read();
  void onRead(beast::error_code ec);
  void write(std::string message);
  void fail();

  std::shared_ptr<WebServer::Impl> server_;
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer in_;
  std::string out_;
  std::string peer_;
  bool open_ = false;
  bool writing_ = false;
  bool closed_ = false;
  std::string sent_cell_;  // the cell key this client has
  bool sent_history_ = false;
  std::uint64_t sent_seq_ = 0;
  std::uint64_t event_cursor_ = 0;
  std::chrono::steady_clock::time_point write_started_{};
  bool acking_ = false;        // the client acknowledges frames ({"type":"ack"})
  bool awaiting_ack_ = false;  // a frame went out and its ack has not come back
  std::chrono::steady_clock::time_point ack_wait_started_{};
};

/// The answer to one HTTP request (not an upgrade), or null when the request is handed on.
std::shared_ptr<Response> answer(WebServer::Impl& server, const Request& request,
                                 const std::string& peer);

/// Why a request may not pass ("" when it may): the token, and for a WebSocket the Origin.
std::string refusal(const WebServer::Impl& server, const Request& request, bool websocket);

/// A plain response with the headers every answer carries.
std::shared_ptr<Response> makeResponse(const Request& request, http::status status,
                                       std::string body, const char* type);

}  // namespace cellguard::ui::web
