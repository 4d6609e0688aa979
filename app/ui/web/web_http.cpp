#include <iostream>

#include "app/ui/web/web_assets.hpp"
#include "app/ui/web/web_auth.hpp"
#include "app/ui/web/web_server_impl.hpp"

namespace cellguard::ui::web {

namespace {

constexpr auto kReadTimeout = std::chrono::seconds(10);
constexpr std::size_t kHeaderLimit = 8 * 1024;
constexpr std::size_t kBodyLimit = 4 * 1024;

const char* contentType(std::string_view name) {
  auto ends = [&](std::string_view ext) {
    return name.size() >= ext.size() && name.substr(name.size() - ext.size()) == ext;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  return "application/octet-stream";
}

// The page of a path: "/" and "/ar" are pages, "/x.js" a file; empty when there is none.
std::string_view assetFor(std::string_view path) {
  if (path == "/" || path == "/index.html") return "index.html";
  if (path == "/ar") return "ar.html";
  if (path == "/replay") return "index.html";
  if (path.size() > 1 && path.find('/', 1) == std::string_view::npos) return path.substr(1);
  return {};
}

std::string describe(const Request& r, const std::string& peer) {
  return std::string(r.method_string()) + " " + std::string(targetPath(r.target())) + " from " +
         peer;
}

}  // namespace

std::shared_ptr<Response> makeResponse(const Request& request, http::status status,
                                       std::string body, const char* type) {
  auto res = std::make_shared<Response>(status, request.version());
  res->set(http::field::server, "cellguard");
  res->set(http::field::content_type, type);
  res->set(http::field::cache_control, "no-store");
  // The token may be in the address on the first load: it must not leak to other sites.
  res->set("Referrer-Policy", "no-referrer");
  res->set("X-Content-Type-Options", "nosniff");
  res->set("X-Frame-Options", "DENY");
  res->keep_alive(request.keep_alive());
  res->body() = std::move(body);
  res->prepare_payload();
  return res;
}

std::string refusal(const WebServer::Impl& server, const Request& r, bool websocket) {
  const Presented p =
      presentedToken(r[http::field::authorization], r.target(), r[http::field::cookie]);
  if (p.via == Presented::Via::kNone) return "no token";
  if (!constantTimeEqual(p.token, server.options.token)) return "wrong token";
  const auto origin = r.find(http::field::origin);
  // A browser always sends Origin on a WebSocket upgrade and on a POST; a client without one
  // is not a browser, so another site's page cannot be riding on the cookie.
  if (origin != r.end() && !originMatchesHost(origin->value(), r[http::field::host])) {
    return "Origin " + std::string(origin->value()) + " is not this host";
  }
  if (websocket && origin == r.end() && p.via == Presented::Via::kCookie) {
    return "no Origin on a cookie-authorised WebSocket";
  }
  return "";
}

std::shared_ptr<Response> answer(WebServer::Impl& server, const Request& r,
                                 const std::string& peer) {
  const std::string_view path = targetPath(r.target());
  const bool stop = path == "/stop";
  const std::string why = refusal(server, r, false);
  if (!why.empty()) {
    server.refuse(describe(r, peer) + ": " + why);
    const bool origin = why.rfind("Origin", 0) == 0;
    auto res = makeResponse(r, origin ? http::status::forbidden : http::status::unauthorized,
                            origin ? "403: wrong Origin\n"
                                   : "401: this page needs the access token that `cellguard "
                                     "monitor` printed (its address ends in ?token=...)\n",
                            "text/plain; charset=utf-8");
    if (!origin) res->set(http::field::www_authenticate, "Bearer");
    return res;
  }
  if (stop) {
    if (r.method() != http::verb::post) {
      server.refuse(describe(r, peer) + ": STOP wants POST");
      return makeResponse(r, http::status::method_not_allowed, "405: POST /stop\n", "text/plain");
    }
    server.addCommand({perception::CommandKind::kStop, "dashboard " + peer});
    return makeResponse(r, http::status::ok, "{\"stop\":true}\n", "application/json");
  }
  if (r.method() != http::verb::get && r.method() != http::verb::head) {
    server.refuse(describe(r, peer) + ": only GET (and POST /stop)");
    return makeResponse(r, http::status::method_not_allowed, "405\n", "text/plain");
  }
  const Presented p =
      presentedToken(r[http::field::authorization], r.target(), r[http::field::cookie]);
  if (p.via == Presented::Via::kQuery) {
    // The first load: the token moves into a cookie and out of the address bar.
    auto res = makeResponse(r, http::status::see_other, "", "text/plain");
    res->set(http::field::location, std::string(path));
    res->set(http::field::set_cookie,
             std::string(kTokenCookie) + "=" + p.token + "; HttpOnly; SameSite=Strict; Path=/");
    return res;
  }
  if (path == "/recording.json" && server.options.recording) {
    return makeResponse(r, http::status::ok, *server.options.recording, "application/json");
  }
  const std::string_view name = assetFor(path);
  const std::string_view body = name.empty() ? std::string_view() : webAsset(name);
  if (body.empty()) return makeResponse(r, http::status::not_found, "404\n", "text/plain");
  return makeResponse(r, http::status::ok, std::string(body), contentType(name));
}

HttpSession::HttpSession(std::shared_ptr<WebServer::Impl> server, tcp::socket socket)
    : server_(std::move(server)), stream_(std::move(socket)) {
  beast::error_code ec;
  const auto ep = stream_.socket().remote_endpoint(ec);
  peer_ = ec ? "?" : ep.address().to_string() + ":" + std::to_string(ep.port());
}

void HttpSession::start() { read(); }

void HttpSession::close() {
  beast::error_code ec;
  stream_.socket().close(ec);
}

void HttpSession::read() {
  parser_ = std::make_unique<http::request_parser<http::string_body>>();
  parser_->header_limit(kHeaderLimit);
  parser_->body_limit(kBodyLimit);
  stream_.expires_after(kReadTimeout);
  http::async_read(stream_, buffer_, *parser_,
                   [self = shared_from_this()](beast::error_code ec, std::size_t) {
                     if (ec) return self->close();
                     self->onRequest();
                   });
}

void HttpSession::onRequest() {
  const Request& r = parser_->get();
  if (websocket::is_upgrade(r)) return upgrade();
  send(answer(*server_, r, peer_));
}

void HttpSession::send(std::shared_ptr<Response> response) {
  stream_.expires_after(kReadTimeout);
  http::async_write(stream_, *response,
                    [self = shared_from_this(), response](beast::error_code ec, std::size_t) {
                      if (ec || !response->keep_alive()) return self->close();
                      self->read();
                    });
}

void HttpSession::upgrade() {
  const Request& r = parser_->get();
  std::string why = targetPath(r.target()) == "/ws" ? refusal(*server_, r, true) : "not /ws";
  if (why.empty() && server_->clients.load() >= server_->options.max_clients) {
    why = "already " + std::to_string(server_->options.max_clients) + " clients";
  }
  if (!why.empty()) {
    server_->refuse("WebSocket " + std::string(targetPath(r.target())) + " from " + peer_ + ": " +
                    why);
    const http::status status = why == "no token" || why == "wrong token"
                                    ? http::status::unauthorized
                                : why.rfind("already", 0) == 0 ? http::status::service_unavailable
                                                               : http::status::forbidden;
    auto res = makeResponse(r, status, why + "\n", "text/plain; charset=utf-8");
    res->keep_alive(false);
    return send(res);
  }
  stream_.expires_never();
  auto ws = std::make_shared<WsSession>(server_, stream_.release_socket(), peer_);
  server_->sessions.push_back(ws);
  server_->clients.store(static_cast<int>(server_->sessions.size()));
  ws->start(parser_->release());
}

}  // namespace cellguard::ui::web
