#include <iostream>
#include <nlohmann/json.hpp>

#include "app/ui/web/web_server_impl.hpp"

namespace cellguard::ui::web {

namespace {
constexpr std::size_t kMaxIncoming = 4096;  // bytes: the page only ever sends {"type":"stop"}
}

WsSession::WsSession(std::shared_ptr<WebServer::Impl> server, tcp::socket socket, std::string peer)
    : server_(std::move(server)), ws_(std::move(socket)), peer_(std::move(peer)) {
  beast::error_code ec;
  const int size = server_->options.send_buffer_bytes;
  if (size > 0) {
    beast::get_lowest_layer(ws_).socket().set_option(asio::socket_base::send_buffer_size(size), ec);
  }
}

void WsSession::start(Request request) {
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.read_message_max(kMaxIncoming);
  ws_.text(true);
  ws_.async_accept(request,
                   [self = shared_from_this()](beast::error_code ec) { self->onAccept(ec); });
}

void WsSession::onAccept(beast::error_code ec) {
  if (ec) return fail();
  open_ = true;
  const std::uint64_t backlog = static_cast<std::uint64_t>(server_->options.event_backlog);
  event_cursor_ = server_->next_event > backlog ? server_->next_event - backlog : 0;
  read();
  offer();
}

void WsSession::read() {
  ws_.async_read(
      in_, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->onRead(ec); });
}

void WsSession::onRead(beast::error_code ec) {
  if (ec) return fail();
  const std::string text = beast::buffers_to_string(in_.data());
  in_.consume(in_.size());
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  const std::string type = j.is_object() ? j.value("type", "") : "";
  if (type == "stop") {
    server_->addCommand({perception::CommandKind::kStop, "dashboard " + peer_});
  } else if (type == "ack") {
    // The page has handled the previous frame: from now on it gets one frame per ack, so that
    // frames cannot queue up in a busy browser (they would arrive late).
    acking_ = true;
    awaiting_ack_ = false;
    offer();
  } else {
    // GO, CONFIRM or anything else: a screen never makes the robot move.
    server_->refuse("WebSocket message from " + peer_ + ": only {\"type\":\"stop\"} is taken");
  }
  read();
}

void WsSession::offer() {
  if (!open_ || writing_ || closed_) return;
  if (server_->cell_message.empty()) return;  // no snapshot yet
  if (sent_cell_ != server_->cell_key) {
    sent_cell_ = server_->cell_key;
    return write(server_->cell_message);
  }
  if (!sent_history_) {
    sent_history_ = true;
    return write(server_->historyMessage());
  }
  if (sent_seq_ == server_->frame_seq || (acking_ && awaiting_ack_)) return;
  sent_seq_ = server_->frame_seq;
  awaiting_ack_ = acking_;
  ack_wait_started_ = std::chrono::steady_clock::now();
  write(server_->frameFor(event_cursor_));
  event_cursor_ = server_->next_event;
  ++server_->frames_sent;
}

void WsSession::write(std::string message) {
  out_ = std::move(message);
  writing_ = true;
  write_started_ = std::chrono::steady_clock::now();
  ws_.async_write(asio::buffer(out_),
                  [self = shared_from_this()](beast::error_code ec, std::size_t) {
                    self->writing_ = false;
                    if (ec) return self->fail();
                    self->offer();
                  });
}

bool WsSession::stalled(std::chrono::steady_clock::duration timeout) const {
  const auto now = std::chrono::steady_clock::now();
  return (writing_ && now - write_started_ > timeout) ||
         (awaiting_ack_ && now - ack_wait_started_ > timeout);
}

void WsSession::close() {
  if (closed_) return;
  closed_ = true;
  beast::error_code ec;
  beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ec);
  beast::get_lowest_layer(ws_).socket().close(ec);
}

void WsSession::fail() {
  close();
  server_->remove(this);
}

}  // namespace cellguard::ui::web
