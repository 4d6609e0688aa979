#include "tests/ui/web/web_client.hpp"

namespace cellguard::ui::web::test {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

namespace {

constexpr auto kTimeout = std::chrono::seconds(5);

// Runs `ioc` until `done` or the timeout; on a timeout the socket is closed and the aborted
// handlers are run, so that nothing refers to the caller's locals afterwards.
bool runUntil(asio::io_context& ioc, beast::tcp_stream& stream, std::chrono::milliseconds t,
              const bool& done) {
  ioc.restart();
  const auto end = std::chrono::steady_clock::now() + t;
  while (!done && std::chrono::steady_clock::now() < end) {
    ioc.run_one_until(end);
  }
  if (done) return true;
  stream.socket().close();
  ioc.restart();
  ioc.run_for(std::chrono::seconds(1));
  return false;
}

}  // namespace

std::optional<HttpResponse> httpRequest(unsigned short port, http::verb verb,
                                        const std::string& target, const Headers& headers) {
  asio::io_context ioc;
  beast::tcp_stream stream(ioc);
  http::request<http::string_body> req(verb, target, 11);
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  for (const auto& [k, v] : headers) req.set(k, v);
  req.prepare_payload();
  HttpResponse res;
  beast::flat_buffer buffer;
  bool done = false;
  bool ok = false;
  const tcp::endpoint ep(asio::ip::make_address("127.0.0.1"), port);
  stream.async_connect(ep, [&](beast::error_code ec) {
    if (ec) {
      done = true;
      return;
    }
    http::async_write(stream, req, [&](beast::error_code ec2, std::size_t) {
      if (ec2) {
        done = true;
        return;
      }
      http::async_read(stream, buffer, res, [&](beast::error_code ec3, std::size_t) {
        ok = !ec3;
        done = true;
      });
    });
  });
  if (!runUntil(ioc, stream, kTimeout, done) || !ok) return std::nullopt;
  return res;
}

WsClient::WsClient() : ws_(ioc_) {}

WsClient::~WsClient() { close(); }

bool WsClient::run(std::chrono::milliseconds timeout, const bool& done) {
  return runUntil(ioc_, beast::get_lowest_layer(ws_), timeout, done);
}

bool WsClient::connect(unsigned short port, const std::string& target, const Headers& headers,
                       HttpResponse* refused, int receive_buffer) {
  auto& socket = beast::get_lowest_layer(ws_).socket();
  socket.open(tcp::v4());
  if (receive_buffer > 0) socket.set_option(asio::socket_base::receive_buffer_size(receive_buffer));
  ws_.set_option(beast::websocket::stream_base::decorator([headers](auto& req) {
    for (const auto& [k, v] : headers) req.set(k, v);
  }));
  bool done = false;
  bool ok = false;
  HttpResponse res;
  const std::string host = "127.0.0.1:" + std::to_string(port);
  const tcp::endpoint ep(asio::ip::make_address("127.0.0.1"), port);
  beast::get_lowest_layer(ws_).async_connect(ep, [&](beast::error_code ec) {
    if (ec) {
      done = true;
      return;
    }
    ws_.async_handshake(res, host, target, [&](beast::error_code ec2) {
      ok = !ec2;
      done = true;
    });
  });
  const bool finished = run(kTimeout, done);
  if (refused) *refused = res;
  return finished && ok;
}

std::optional<std::string> WsClient::read(std::chrono::milliseconds timeout) {
  bool done = false;
  bool ok = false;
  buffer_.clear();
  ws_.async_read(buffer_, [&](beast::error_code ec, std::size_t) {
    ok = !ec;
    done = true;
  });
  if (!run(timeout, done) || !ok) return std::nullopt;
  return beast::buffers_to_string(buffer_.data());
}

bool WsClient::write(const std::string& text) {
  bool done = false;
  bool ok = false;
  ws_.async_write(asio::buffer(text), [&](beast::error_code ec, std::size_t) {
    ok = !ec;
    done = true;
  });
  return run(kTimeout, done) && ok;
}

void WsClient::close() {
  beast::error_code ec;
  beast::get_lowest_layer(ws_).socket().close(ec);
}

}  // namespace cellguard::ui::web::test
