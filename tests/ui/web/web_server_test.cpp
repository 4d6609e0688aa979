// The dashboard's server on 127.0.0.1 with a real Beast client: the token on every door (page,
// WebSocket, STOP), the Origin check, STOP as the only command, and a client that never reads
// being dropped while another keeps getting frames and publish() stays fast.
#include "app/ui/web/web_server.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "tests/ui/web/web_client.hpp"

namespace cellguard::ui::web {
namespace {

using test::Headers;
using test::httpRequest;
using test::WsClient;
using namespace std::chrono_literals;

const std::string kToken = "0123456789abcdef0123456789abcdef";

WebOptions options() {
  WebOptions o;
  o.port = 0;
  o.token = kToken;
  o.log_refusals = false;
  return o;
}

// A snapshot over a width x width grid, with noisy heights (so that a message is tens of kB).
std::shared_ptr<UiFrame> frame(std::uint64_t seq, int width = 160) {
  static std::mt19937 rng(7);
  auto f = std::make_shared<UiFrame>();
  f->seq = seq;
  f->frame = seq;
  f->time = 0.05 * seq;
  f->state = seq % 2 ? perception::SafetyState::kRun : perception::SafetyState::kHalt;
  f->grid.width = f->grid.height = width;
  const std::size_t n = static_cast<std::size_t>(width) * width;
  f->danger.assign(n, 0);
  f->robot.assign(n, 0);
  f->changes.assign(n, 0);
  f->hidden.assign(n, 0);
  for (std::size_t i = n / 3; i < n / 2; ++i) f->danger[i] = 1;
  std::uniform_real_distribution<float> h(0.0f, 1.5f);
  f->heights.resize(n);
  for (float& v : f->heights) v = h(rng);
  f->min_distance = 0.4;
  f->latency_ms = 2.0;
  ButtonView stop;
  stop.name = "stop";
  stop.kind = perception::ButtonKind::kStop;
  f->buttons.push_back(stop);
  perception::Event e;
  e.frame = seq;
  e.detail = "event " + std::to_string(seq);
  f->events.push_back(e);
  return f;
}

Headers bearer() { return {{"Authorization", "Bearer " + kToken}}; }

std::string type(const std::string& message) {
  return nlohmann::json::parse(message, nullptr, false).value("type", "");
}

// Reads until a message of `want` arrives (or 3 s pass).
std::optional<nlohmann::json> readType(WsClient& c, const std::string& want) {
  const auto end = std::chrono::steady_clock::now() + 3s;
  while (std::chrono::steady_clock::now() < end) {
    auto m = c.read(3000ms);
    if (!m) return std::nullopt;
    if (type(*m) == want) return nlohmann::json::parse(*m);
  }
  return std::nullopt;
}

TEST(WebServer, PageNeedsTheToken) {
  WebServer server(options());
  const unsigned short port = server.port();
  ASSERT_GT(port, 0);
  auto none = httpRequest(port, test::http::verb::get, "/");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->result_int(), 401);
  auto wrong = httpRequest(port, test::http::verb::get, "/", {{"Authorization", "Bearer nope"}});
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->result_int(), 401);
  auto js = httpRequest(port, test::http::verb::get, "/dashboard.js");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->result_int(), 401);
  auto ok = httpRequest(port, test::http::verb::get, "/", bearer());
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->result_int(), 200);
  EXPECT_NE(ok->body().find("<html"), std::string::npos);
  EXPECT_EQ(server.stats().refused, 3u);
  const auto log = server.refusals();
  ASSERT_EQ(log.size(), 3u);
  EXPECT_NE(log[0].find("GET / from 127.0.0.1:"), std::string::npos) << log[0];
  EXPECT_NE(log[0].find("no token"), std::string::npos) << log[0];
  EXPECT_NE(log[1].find("wrong token"), std::string::npos) << log[1];
  EXPECT_NE(server.health().detail.find("3 refused"), std::string::npos);
}

TEST(WebServer, ServesTheArPageTheReplayAndItsRecordingWithTheTokenOnly) {
  WebOptions o = options();
  o.recording = std::make_shared<const std::string>(R"({"cell":null,"frames":[]})");
  WebServer server(o);
  for (const char* path : {"/ar", "/replay", "/recording.json", "/ar.js", "/charts.js"}) {
    auto none = httpRequest(server.port(), test::http::verb::get, path);
    ASSERT_TRUE(none);
    EXPECT_EQ(none->result_int(), 401) << path;
    auto ok = httpRequest(server.port(), test::http::verb::get, path, bearer());
    ASSERT_TRUE(ok);
    EXPECT_EQ(ok->result_int(), 200) << path;
    EXPECT_GT(ok->body().size(), 10u) << path;
  }
  auto missing = httpRequest(server.port(), test::http::verb::get, "/nothing.js", bearer());
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->result_int(), 404);
  // A live monitor's server has no recording.
  WebServer live(options());
  auto none = httpRequest(live.port(), test::http::verb::get, "/recording.json", bearer());
  ASSERT_TRUE(none);
  EXPECT_EQ(none->result_int(), 404);
}

TEST(WebServer, QueryTokenBecomesAStrictHttpOnlyCookie) {
  WebServer server(options());
  auto first = httpRequest(server.port(), test::http::verb::get, "/?token=" + kToken);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->result_int(), 303);
  EXPECT_EQ(first->at(test::http::field::location), "/");
  const std::string cookie(first->at(test::http::field::set_cookie));
  EXPECT_NE(cookie.find("cellguard_token=" + kToken), std::string::npos);
  EXPECT_NE(cookie.find("HttpOnly"), std::string::npos);
  EXPECT_NE(cookie.find("SameSite=Strict"), std::string::npos);
  auto page = httpRequest(server.port(), test::http::verb::get, "/",
                          {{"Cookie", "cellguard_token=" + kToken}});
  ASSERT_TRUE(page);
  EXPECT_EQ(page->result_int(), 200);
  auto wrong = httpRequest(server.port(), test::http::verb::get, "/?token=x" + kToken);
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->result_int(), 401);
  EXPECT_EQ(wrong->count(test::http::field::set_cookie), 0u);
}

TEST(WebServer, StopNeedsTheTokenAndIsTheOnlyCommand) {
  WebServer server(options());
  const unsigned short port = server.port();
  auto none = httpRequest(port, test::http::verb::post, "/stop");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->result_int(), 401);
  EXPECT_TRUE(server.takeCommands().empty());
  auto get = httpRequest(port, test::http::verb::get, "/stop", bearer());
  ASSERT_TRUE(get);
  EXPECT_EQ(get->result_int(), 405);
  auto other = httpRequest(port, test::http::verb::post, "/go", bearer());
  ASSERT_TRUE(other);
  EXPECT_EQ(other->result_int(), 405);
  EXPECT_TRUE(server.takeCommands().empty());
  auto cross =
      httpRequest(port, test::http::verb::post, "/stop",
                  {{"Cookie", "cellguard_token=" + kToken}, {"Origin", "http://evil.example"}});
  ASSERT_TRUE(cross);
  EXPECT_EQ(cross->result_int(), 403);
  EXPECT_TRUE(server.takeCommands().empty());
  auto ok = httpRequest(port, test::http::verb::post, "/stop", bearer());
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->result_int(), 200);
  auto cookie = httpRequest(port, test::http::verb::post, "/stop",
                            {{"Cookie", "cellguard_token=" + kToken},
                             {"Origin", "http://127.0.0.1:" + std::to_string(port)}});
  ASSERT_TRUE(cookie);
  EXPECT_EQ(cookie->result_int(), 200);
  const auto commands = server.takeCommands();
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_EQ(commands[0].kind, perception::CommandKind::kStop);
  EXPECT_EQ(commands[0].source.rfind("dashboard 127.0.0.1:", 0), 0u) << commands[0].source;
  EXPECT_TRUE(server.takeCommands().empty());
}

TEST(WebServer, WebSocketNeedsTheTokenAndTheRightOrigin) {
  WebServer server(options());
  const unsigned short port = server.port();
  const std::string here = "http://127.0.0.1:" + std::to_string(port);
  test::HttpResponse refused;
  WsClient none;
  EXPECT_FALSE(none.connect(port, "/ws", {{"Origin", here}}, &refused));
  EXPECT_EQ(refused.result_int(), 401);
  WsClient evil;
  EXPECT_FALSE(evil.connect(
      port, "/ws", {{"Cookie", "cellguard_token=" + kToken}, {"Origin", "http://evil.example"}},
      &refused));
  EXPECT_EQ(refused.result_int(), 403);
  WsClient no_origin;
  EXPECT_FALSE(no_origin.connect(port, "/ws", {{"Cookie", "cellguard_token=" + kToken}}, &refused));
  EXPECT_EQ(refused.result_int(), 403);
  EXPECT_EQ(server.stats().refused, 3u);

  WsClient cookie;
  ASSERT_TRUE(
      cookie.connect(port, "/ws", {{"Cookie", "cellguard_token=" + kToken}, {"Origin", here}}));
  WsClient header;
  ASSERT_TRUE(header.connect(port, "/ws", bearer()));
  WsClient query;
  ASSERT_TRUE(query.connect(port, "/ws?token=" + kToken, {{"Origin", here}}));
  server.publish(frame(1, 20));
  for (WsClient* c : {&cookie, &header, &query}) {
    auto cell = c->read(3000ms);
    ASSERT_TRUE(cell);
    EXPECT_EQ(type(*cell), "cell");
    auto history = c->read(3000ms);
    ASSERT_TRUE(history);
    EXPECT_EQ(type(*history), "history");
    auto f = readType(*c, "frame");
    ASSERT_TRUE(f);
    EXPECT_EQ((*f)["frame"], 1);
    EXPECT_EQ((*f)["events"].size(), 1u);
  }
  EXPECT_EQ(server.stats().clients, 3);
}

TEST(WebServer, TheCellMessageCarriesTheRegistrationMarkers) {
  WebOptions o = options();
  o.markers = {{-1.1, -0.2, 0.0}, {1.1, -0.2, 0.0}, {1.1, 1.0, 0.0}, {-1.1, 1.0, 0.0}};
  WebServer server(o);
  WsClient c;
  ASSERT_TRUE(c.connect(server.port(), "/ws", bearer()));
  server.publish(frame(1, 20));
  const auto cell = readType(c, "cell");
  ASSERT_TRUE(cell);
  ASSERT_EQ((*cell)["markers"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ((*cell)["markers"][i]["x"], o.markers[i].x());
    EXPECT_EQ((*cell)["markers"][i]["y"], o.markers[i].y());
    EXPECT_EQ((*cell)["markers"][i]["z"], o.markers[i].z());
  }
}

TEST(WebServer, WebSocketTakesStopAndNothingElse) {
  WebServer server(options());
  WsClient c;
  ASSERT_TRUE(c.connect(server.port(), "/ws", bearer()));
  ASSERT_TRUE(c.write(R"({"type":"go"})"));
  ASSERT_TRUE(c.write(R"({"type":"confirm"})"));
  ASSERT_TRUE(c.write(R"({"type":"stop"})"));
  std::vector<perception::Command> got;
  const auto end = std::chrono::steady_clock::now() + 3s;
  while (got.empty() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(10ms);
    got = server.takeCommands();
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].kind, perception::CommandKind::kStop);
  EXPECT_EQ(got[0].source.rfind("dashboard 127.0.0.1:", 0), 0u);
  EXPECT_EQ(server.stats().refused, 2u);
}

TEST(WebServer, NewClientGetsTheEventsItMissedAndSkipsToTheNewestFrame) {
  WebServer server(options());
  for (std::uint64_t i = 1; i <= 5; ++i) server.publish(frame(i, 20));
  std::this_thread::sleep_for(200ms);
  WsClient c;
  ASSERT_TRUE(c.connect(server.port(), "/ws", bearer()));
  // Nothing new is published: the client still gets the newest frame with the past events.
  auto f = readType(c, "frame");
  ASSERT_TRUE(f);
  EXPECT_EQ((*f)["frame"], 5);
  EXPECT_EQ((*f)["events"].size(), 5u);
  server.publish(frame(6, 20));
  f = readType(c, "frame");
  ASSERT_TRUE(f);
  EXPECT_EQ((*f)["frame"], 6);
  ASSERT_EQ((*f)["events"].size(), 1u);
  EXPECT_EQ((*f)["events"][0]["detail"], "event 6");
}

TEST(WebServer, AClientThatAcksGetsOneFramePerAck) {
  WebServer server(options());
  WsClient c;
  ASSERT_TRUE(c.connect(server.port(), "/ws", bearer()));
  server.publish(frame(1, 20));
  auto f = readType(c, "frame");
  ASSERT_TRUE(f);
  ASSERT_TRUE(c.write(R"({"type":"ack"})"));  // from now on: one frame per ack
  // The server must have read the ack before frame 2 exists: an ack that arrives after frame 2
  // went out un-gated would let frame 3 out before the next ack (seen on a loaded machine).
  std::this_thread::sleep_for(300ms);
  server.publish(frame(2, 20));
  f = readType(c, "frame");
  ASSERT_TRUE(f);
  EXPECT_EQ((*f)["frame"], 2);
  server.publish(frame(3, 20));
  server.publish(frame(4, 20));
  std::this_thread::sleep_for(300ms);
  ASSERT_TRUE(c.write(R"({"type":"ack"})"));
  f = readType(c, "frame");
  ASSERT_TRUE(f);
  EXPECT_EQ((*f)["frame"], 4) << "frame 3 went out before the ack";
  EXPECT_EQ((*f)["events"].size(), 2u);   // frame 3's event is not lost
  EXPECT_EQ(server.stats().refused, 0u);  // an ack is not a refused command
}

TEST(WebServer, SlowClientIsDroppedWhileAnotherKeepsUp) {
  WebOptions o = options();
  o.write_timeout_s = 0.5;
  o.send_buffer_bytes = 16 * 1024;
  WebServer server(o);
  const unsigned short port = server.port();
  WsClient slow;  // connects, then never reads
  ASSERT_TRUE(slow.connect(port, "/ws", bearer(), nullptr, 4096));
  WsClient fast;
  ASSERT_TRUE(fast.connect(port, "/ws", bearer()));

  std::atomic<bool> running{true};
  std::atomic<int> clients_at_end{-1};
  std::vector<double> publish_us;
  std::thread publisher([&] {
    std::uint64_t seq = 0;
    const auto end = std::chrono::steady_clock::now() + 3s;
    while (std::chrono::steady_clock::now() < end) {
      std::shared_ptr<const UiFrame> f = frame(++seq);
      const auto t0 = std::chrono::steady_clock::now();
      server.publish(std::move(f));
      publish_us.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      std::this_thread::sleep_for(33ms);  // 30 snapshots a second
    }
    clients_at_end = server.stats().clients;  // before the fast client stops reading
    running = false;
  });
  std::vector<std::chrono::steady_clock::time_point> frames;
  while (running) {
    auto m = fast.read(1000ms);
    if (!m) break;
    if (type(*m) == "frame") frames.push_back(std::chrono::steady_clock::now());
  }
  publisher.join();

  EXPECT_EQ(server.stats().dropped, 1u);
  EXPECT_EQ(clients_at_end.load(), 1);
  ASSERT_FALSE(frames.empty());
  // Over the last two seconds (the slow client was dropped after half a second).
  const auto from = frames.back() - 2s;
  const auto recent =
      std::count_if(frames.begin(), frames.end(), [&](auto t) { return t >= from; });
  EXPECT_GE(recent, 20) << frames.size() << " frames in all";
  std::sort(publish_us.begin(), publish_us.end());
#ifndef __SANITIZE_ADDRESS__  // the sanitizers' allocator and the other threads' slowness
  // Microseconds; the 90th percentile leaves room for the thread being preempted on a busy
  // machine (2 shared cores), which is not the server's doing.
  EXPECT_LT(publish_us[publish_us.size() / 2], 50.0);
  EXPECT_LT(publish_us[publish_us.size() * 9 / 10], 1000.0);
#endif
}

TEST(WebServer, CloseIsPromptWithClientsConnected) {
  auto server = std::make_unique<WebServer>(options());
  WsClient c;
  ASSERT_TRUE(c.connect(server->port(), "/ws", bearer()));
  const auto t0 = std::chrono::steady_clock::now();
  server->close();
  server->close();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 1500ms);
  server->publish(frame(1, 10));  // after close: ignored
}

TEST(WebServer, CannotBindATakenPort) {
  WebServer first(options());
  WebOptions o = options();
  o.port = first.port();
  EXPECT_THROW(WebServer second(o), std::runtime_error);
}

}  // namespace
}  // namespace cellguard::ui::web
