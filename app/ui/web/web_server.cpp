#include <cmath>
#include <iostream>
#include <stdexcept>

#include "app/ui/web/frame_json.hpp"
#include "app/ui/web/web_auth.hpp"
#include "app/ui/web/web_server_impl.hpp"

namespace cellguard::ui::web {

namespace {

constexpr std::size_t kMaxPending = 256;  // snapshots the I/O thread has not taken yet
constexpr std::size_t kMaxRefusalLog = 100;
constexpr auto kTick = std::chrono::milliseconds(100);

std::string gridKey(const UiFrame& f) {
  return std::to_string(f.grid.origin_x) + "," + std::to_string(f.grid.origin_y) + "," +
         std::to_string(f.grid.cell_size) + "," + std::to_string(f.grid.width) + "," +
         std::to_string(f.grid.height) + "," + std::to_string(f.buttons.size());
}

}  // namespace

void parseHttpAddress(const std::string& text, WebOptions& options) {
  const auto colon = text.rfind(':');
  const std::string host = colon == std::string::npos ? "127.0.0.1" : text.substr(0, colon);
  const std::string port = colon == std::string::npos ? text : text.substr(colon + 1);
  if (host.empty() || port.empty() || port.find_first_not_of("0123456789") != std::string::npos ||
      port.size() > 5 || std::stoi(port) > 65535) {
    throw std::invalid_argument("--http wants HOST:PORT or PORT, e.g. 127.0.0.1:8080, not '" +
                                text + "'");
  }
  boost::system::error_code ec;
  asio::ip::make_address(host, ec);
  if (ec) throw std::invalid_argument("--http: '" + host + "' is not an IP address");
  options.address = host;
  options.port = static_cast<unsigned short>(std::stoi(port));
}

WebServer::Impl::Impl(WebOptions o) : options(std::move(o)) {}

void WebServer::Impl::start() {
  boost::system::error_code ec;
  const tcp::endpoint endpoint(asio::ip::make_address(options.address, ec), options.port);
  if (ec) throw std::runtime_error("web: bad address " + options.address);
  acceptor.open(endpoint.protocol(), ec);
  if (!ec) acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(endpoint, ec);
  if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    throw std::runtime_error("web: cannot listen on " + options.address + ":" +
                             std::to_string(options.port) + ": " + ec.message());
  }
  port = acceptor.local_endpoint().port();
  accept();
  tick.expires_after(kTick);
  tick.async_wait([self = shared_from_this()](beast::error_code e) {
    if (!e) self->onTick();
  });
  // A raw pointer: close() joins the thread before the server lets go of this object.
  thread = std::thread([this] {
    ioc.run();
    finished.set_value();
  });
}

void WebServer::Impl::accept() {
  acceptor.async_accept([self = shared_from_this()](beast::error_code ec, tcp::socket s) {
    if (ec) {
      if (ec != asio::error::operation_aborted && self->acceptor.is_open()) self->accept();
      return;
    }
    auto session = std::make_shared<HttpSession>(self, std::move(s));
    self->http_sessions.push_back(session);
    session->start();
    self->accept();
  });
}

void WebServer::Impl::onTick() {
  const auto now = std::chrono::steady_clock::now();
  const auto timeout = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options.write_timeout_s));
  for (const auto& s : std::vector<std::shared_ptr<WsSession>>(sessions)) {
    if (s->stalled(timeout)) {
      ++dropped;
      std::cerr << "web: dropped " << s->peer() << ": it took no message for "
                << options.write_timeout_s << " s\n";
      s->close();
      remove(s.get());
    }
  }
  const std::uint64_t sent = frames_sent.load();
  const double dt = std::chrono::duration<double>(now - last_tick).count();
  if (dt >= 1.0) {
    send_rate_hz.store((sent - sent_at_last_tick) / dt);
    sent_at_last_tick = sent;
    last_tick = now;
  }
  http_sessions.erase(std::remove_if(http_sessions.begin(), http_sessions.end(),
                                     [](const auto& w) { return w.expired(); }),
                      http_sessions.end());
  tick.expires_after(kTick);
  tick.async_wait([self = shared_from_this()](beast::error_code e) {
    if (!e) self->onTick();
  });
}

void WebServer::Impl::takePending() {
  std::vector<std::shared_ptr<const UiFrame>> frames;
  std::int64_t published_ms = 0;
  {
    std::lock_guard<std::mutex> lock(mutex);
    frames.swap(pending);
    published_ms = pending_wall_ms;
    notify_posted.store(false);
  }
  if (frames.empty() || closed.load()) return;
  const std::size_t keep_events = static_cast<std::size_t>(std::max(1, options.event_backlog)) * 4;
  for (const auto& f : frames) {
    for (const perception::Event& e : f->events) {
      events.push_back(eventJson(e).dump());
      ++next_event;
      if (events.size() > keep_events) events.pop_front();
    }
    history.push_back({f->time, f->min_distance, f->latency_ms, static_cast<int>(f->state)});
  }
  while (!history.empty() && history.back().t - history.front().t > options.history_s) {
    history.pop_front();
  }
  const UiFrame& latest = *frames.back();
  const std::string key = gridKey(latest);
  if (key != cell_key) {
    cell_key = key;
    nlohmann::json cell = cellMessage(latest);
    cell["name"] = options.cell_name;
    cell["robot_margin"] = options.robot_margin;
    cell["danger_margin"] = options.danger_margin;
    cell["markers"] = markersJson(options.markers);
    cell_message = cell.dump();
  }
  nlohmann::json body = frameMessage(latest);
  body["published_ms"] = published_ms;  // the monitor handed it over: right after its decision
  frame_body = body.dump();
  ++frame_seq;
  for (const auto& s : sessions) s->offer();
}

std::string WebServer::Impl::frameFor(std::uint64_t event_cursor) const {
  const std::uint64_t first = next_event - events.size();
  std::string out = "{\"type\":\"frame\",\"events\":[";
  bool comma = false;
  for (std::uint64_t i = std::max(first, event_cursor); i < next_event; ++i) {
    if (comma) out += ',';
    out += events[i - first];
    comma = true;
  }
  // When the frame left the server [ms, wall clock], for the page's latency figures.
  const auto wall = std::chrono::system_clock::now().time_since_epoch();
  out += "],\"sent_ms\":" +
         std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(wall).count()) + ",";
  // frame_body is an object "{...}" whose keys follow.
  out.append(frame_body, 1, std::string::npos);
  return out;
}

std::string WebServer::Impl::historyMessage() const {
  nlohmann::json t = nlohmann::json::array(), d = nlohmann::json::array(),
                 l = nlohmann::json::array(), s = nlohmann::json::array();
  for (const Point& p : history) {
    t.push_back(p.t);
    d.push_back(p.distance < 0 ? nlohmann::json(nullptr) : nlohmann::json(p.distance));
    l.push_back(p.latency < 0 ? nlohmann::json(nullptr) : nlohmann::json(p.latency));
    s.push_back(p.state);
  }
  return nlohmann::json{
      {"type", "history"}, {"t", t}, {"distance", d}, {"latency", l}, {"state", s}}
      .dump();
}

void WebServer::Impl::refuse(const std::string& line) {
  ++refused;
  if (options.log_refusals) std::cerr << "web: refused " << line << "\n";
  std::lock_guard<std::mutex> lock(mutex);
  refusal_log.push_back(line);
  if (refusal_log.size() > kMaxRefusalLog) refusal_log.pop_front();
}

void WebServer::Impl::addCommand(perception::Command command) {
  std::cerr << "web: " << perception::toString(command.kind) << " from " << command.source << "\n";
  std::lock_guard<std::mutex> lock(mutex);
  commands.push_back(std::move(command));
}

void WebServer::Impl::remove(const WsSession* session) {
  const auto before = sessions.size();
  sessions.erase(std::remove_if(sessions.begin(), sessions.end(),
                                [&](const auto& s) { return s.get() == session; }),
                 sessions.end());
  if (sessions.size() != before) clients.store(static_cast<int>(sessions.size()));
}

void WebServer::Impl::shutdown() {
  beast::error_code ec;
  acceptor.close(ec);
  tick.cancel();
  for (const auto& s : sessions) s->close();
  sessions.clear();
  clients.store(0);
  for (const auto& w : http_sessions) {
    if (auto h = w.lock()) h->close();
  }
  http_sessions.clear();
}

WebServer::WebServer(WebOptions options) {
  if (options.token.empty()) options.token = randomToken();
  impl_ = std::make_shared<Impl>(std::move(options));
  impl_->start();
}

WebServer::~WebServer() { close(); }

unsigned short WebServer::port() const { return impl_->port; }

const std::string& WebServer::token() const { return impl_->options.token; }

std::string WebServer::url() const {
  const std::string host = impl_->options.address.find(':') != std::string::npos
                               ? "[" + impl_->options.address + "]"
                               : impl_->options.address;
  return "http://" + host + ":" + std::to_string(impl_->port) + "/?token=" + token();
}

void WebServer::publish(std::shared_ptr<const UiFrame> frame) {
  if (!frame || impl_->closed.load()) return;
  impl_->last_publish.store(frame->time);
  const auto wall = std::chrono::system_clock::now().time_since_epoch();
  const std::int64_t wall_ms = std::chrono::duration_cast<std::chrono::milliseconds>(wall).count();
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->pending_wall_ms = wall_ms;
    impl_->pending.push_back(std::move(frame));
    if (impl_->pending.size() > kMaxPending) impl_->pending.erase(impl_->pending.begin());
  }
  if (!impl_->notify_posted.exchange(true)) {
    asio::post(impl_->ioc, [impl = impl_] { impl->takePending(); });
  }
}

double WebServer::maxRateHz() const { return impl_->options.rate_hz; }

std::vector<perception::Command> WebServer::takeCommands() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<perception::Command> out;
  out.swap(impl_->commands);
  return out;
}

live::LinkHealth WebServer::health() const {
  live::LinkHealth h;
  h.name = "http://" + impl_->options.address + ":" + std::to_string(impl_->port);
  h.connected = !impl_->closed.load();
  h.rate_hz = impl_->send_rate_hz.load();
  h.last_message = impl_->last_publish.load();
  h.reconnects = impl_->dropped.load();
  h.detail = std::to_string(impl_->clients.load()) + " client(s)";
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->refusal_log.empty()) {
    h.detail += ", " + std::to_string(impl_->refused.load()) +
                " refused (latest: " + impl_->refusal_log.back() + ")";
  }
  return h;
}

void WebServer::close() {
  if (!impl_ || impl_->closed.exchange(true)) return;
  asio::post(impl_->ioc, [impl = impl_] { impl->shutdown(); });
  // With every socket closed the I/O thread runs out of work and ends; should anything still
  // hold it after a second, it is stopped (its handlers are then dropped undone).
  const bool stopped =
      impl_->finished.get_future().wait_for(std::chrono::seconds(1)) != std::future_status::ready;
  if (stopped) impl_->ioc.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
  if (stopped) {
    // The handlers a stop left queued hold the server's state (shared_ptr<Impl>), which holds
    // the io_context that holds them: run them out (their sockets are closed, so each ends at
    // once), or the state would never be freed.
    impl_->ioc.restart();
    impl_->ioc.run_for(std::chrono::seconds(1));
  }
}

WebServer::Stats WebServer::stats() const {
  Stats s;
  s.frames_sent = impl_->frames_sent.load();
  s.refused = impl_->refused.load();
  s.dropped = impl_->dropped.load();
  s.clients = impl_->clients.load();
  return s;
}

std::vector<std::string> WebServer::refusals() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return {impl_->refusal_log.begin(), impl_->refusal_log.end()};
}

}  // namespace cellguard::ui::web
