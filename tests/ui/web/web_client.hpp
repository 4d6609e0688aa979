#pragma once

// A real Beast HTTP / WebSocket client for the dashboard's tests: every operation runs on the
// client's own io_context for a bounded time, so that no test can hang on the server.

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cellguard::ui::web::test {

namespace beast = boost::beast;
namespace http = boost::beast::http;
using Headers = std::vector<std::pair<std::string, std::string>>;
using HttpResponse = http::response<http::string_body>;

/// One request on a fresh connection to 127.0.0.1:port; nullopt when it did not finish within
/// 5 s or failed.
std::optional<HttpResponse> httpRequest(unsigned short port, http::verb verb,
                                        const std::string& target, const Headers& headers = {});

/// A WebSocket client.
class WsClient {
 public:
  WsClient();
  ~WsClient();
  /// Connects to ws://127.0.0.1:port/target with the extra headers. `receive_buffer` > 0 sets
  /// SO_RCVBUF before connecting (a small one makes a client that never reads fill up fast).
  /// False when the handshake failed; `refused` then holds the server's answer.
  bool connect(unsigned short port, const std::string& target, const Headers& headers,
               HttpResponse* refused = nullptr, int receive_buffer = 0);
  /// The next message, or nullopt after `timeout` or on an error.
  std::optional<std::string> read(std::chrono::milliseconds timeout);
  bool write(const std::string& text);
  void close();

 private:
  bool run(std::chrono::milliseconds timeout, const bool& done);
  boost::asio::io_context ioc_;
  beast::websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
};

}  // namespace cellguard::ui::web::test
