#include "app/robot/ur/ur_link.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "app/robot/ur/dashboard_client.hpp"
#include "app/robot/ur/rtde_client.hpp"
#include "app/robot/ur/ur_modes.hpp"

namespace cellguard::robot {

namespace {

using Clock = std::chrono::steady_clock;

bool parsePort(const std::string& s, int& port) {
  if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos) {
    return false;
  }
  port = std::stoi(s);
  return port >= 1 && port <= 65535;
}

std::string seconds(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

enum class DashboardAction { kOff, kPause, kStop };

DashboardAction parseDashboard(const std::string& s) {
  if (s == "off") return DashboardAction::kOff;
  if (s == "pause_on_halt") return DashboardAction::kPause;
  if (s == "stop_on_halt") return DashboardAction::kStop;
  throw std::invalid_argument("live.ur.dashboard '" + s +
                              "': expected off, pause_on_halt or stop_on_halt");
}

class UrLink : public live::RobotLink {
 public:
  UrLink(const UrAddress& address, const config::LiveConfig& live, const live::MonitorClock& clock)
      : address_(address),
        live_(live),
        clock_(clock),
        dashboard_action_(parseDashboard(live.ur.dashboard)),
        worker_([this] { run(); }) {}
  ~UrLink() override { close(); }

  live::SteadyTime send(const live::Decision& d) override;
  live::LinkInput poll() override;
  bool providesJoints() const override { return true; }
  void close() override;
  live::LinkHealth health() const override;

 private:
  std::shared_ptr<RtdeClient> client() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return client_;
  }
  RtdeInputs inputsFor(const live::Decision& d) const;
  std::string holdReason(const std::shared_ptr<RtdeClient>& c) const;
  void run();
  bool connectOnce();
  void dropIfDead();
  void sendDashboard();
  void waitFor(double seconds);

  const UrAddress address_;
  const config::LiveConfig live_;
  const live::MonitorClock clock_;
  const DashboardAction dashboard_action_;

  // Loop thread only.
  /// The controller's clock on the monitor clock: the smallest (arrival - controller time)
  /// seen, i.e. the least-delayed package, rising by at most kDriftAllowance per second so
  /// that a controller clock slower than ours is followed. Readings stamped with it keep the
  /// controller's even spacing when the host delivers packages in bursts (a busy CPU).
  double controllerOffset(const RtdeSample& s);
  bool have_offset_ = false;
  double offset_ = 0.0;
  double last_controller_time_ = 0.0;
  bool last_may_move_ = false;
  std::uint64_t last_seq_ = 0;
  bool closed_ = false;

  mutable std::mutex mutex_;  ///< guards client_, last_error_, dashboard_detail_
  std::shared_ptr<RtdeClient> client_;
  std::string last_error_;
  std::string dashboard_detail_;
  std::atomic<std::uint64_t> reconnects_{0};
  std::atomic<bool> dashboard_pending_{false};
  std::atomic<bool> stop_{false};
  std::unique_ptr<DashboardClient> dashboard_;  ///< worker thread only
  Clock::time_point connected_at_{};            ///< worker thread only
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  std::thread worker_;  ///< last member: starts after everything above exists
};

RtdeInputs UrLink::inputsFor(const live::Decision& d) const {
  RtdeInputs in;
  in.permit = d.may_move;
  in.halt = d.may_move ? 0 : 1 + static_cast<std::int32_t>(d.state);
  in.heartbeat = static_cast<std::int32_t>(static_cast<std::uint32_t>(d.seq));
  const double floor = live_.ur.min_speed_fraction;
  double fraction = d.may_move ? d.speed_fraction : floor;
  if (!(fraction >= floor)) fraction = floor;  // also catches NaN
  in.speed_fraction = std::min(fraction, 1.0);
  return in;
}

live::SteadyTime UrLink::send(const live::Decision& d) {
  if (closed_) return {};
  if (dashboard_action_ != DashboardAction::kOff && last_may_move_ && !d.may_move) {
    dashboard_pending_ = true;
    wake_.notify_one();
  }
  last_may_move_ = d.may_move;
  last_seq_ = d.seq;
  const auto c = client();
  return c ? c->write(inputsFor(d)) : live::SteadyTime{};
}

std::string UrLink::holdReason(const std::shared_ptr<RtdeClient>& c) const {
  if (!c) {
    std::lock_guard<std::mutex> lock(mutex_);
    return "ur: not connected" + (last_error_.empty() ? "" : " (" + last_error_ + ")");
  }
  if (!c->connected()) return "ur: connection lost (" + c->error() + ")";
  const auto latest = c->latest();
  const double age =
      latest ? std::chrono::duration<double>(Clock::now() - latest->arrival).count() : 1e9;
  if (age > live_.ur.link_timeout)
    return "ur: no RTDE data for " + seconds(live_.ur.link_timeout) + " s";
  if (latest->safety_mode != kSafetyModeNormal) {
    return "ur: safety_mode " + safetyModeName(latest->safety_mode);
  }
  if (latest->robot_mode != kRobotModeRunning) {
    return "ur: robot_mode " + robotModeName(latest->robot_mode);
  }
  return {};
}

constexpr double kDriftAllowance = 1e-4;  // [s/s] 100 ppm, above any quartz clock's drift

double UrLink::controllerOffset(const RtdeSample& s) {
  const double d = clock_.toMonitor(s.arrival) - s.controller_time;
  const double dt = s.controller_time - last_controller_time_;
  if (!have_offset_ || dt < 0) {  // first package, or the controller restarted
    offset_ = d;
  } else {
    offset_ = std::min(d, offset_ + kDriftAllowance * dt);
  }
  have_offset_ = true;
  last_controller_time_ = s.controller_time;
  return offset_;
}

live::LinkInput UrLink::poll() {
  live::LinkInput in;
  const auto c = client();
  if (c) {
    for (const auto& s : c->take()) {
      perception::RobotState r;
      r.timestamp = s.controller_time + controllerOffset(s);
      for (int j = 0; j < 6; ++j) r.q[j] = s.q[static_cast<std::size_t>(j)];
      r.valid = true;
      in.joints.push_back(r);
    }
  }
  in.hold = holdReason(c);
  return in;
}

live::LinkHealth UrLink::health() const {
  live::LinkHealth h;
  h.name = "ur:" + address_.host + ":" + std::to_string(address_.rtde_port);
  const auto c = client();
  h.detail = holdReason(c);
  h.connected = c && c->connected();
  if (c) {
    h.rate_hz = c->rateHz();
    if (const auto latest = c->latest()) h.last_message = clock_.toMonitor(latest->arrival);
  }
  h.reconnects = reconnects_.load();
  std::lock_guard<std::mutex> lock(mutex_);
  if (h.detail.empty()) h.detail = dashboard_detail_;
  return h;
}

void UrLink::close() {
  if (closed_) return;
  closed_ = true;
  if (const auto c = client()) {
    live::Decision halt;
    halt.seq = last_seq_ + 1;
    halt.state = perception::SafetyState::kStop;
    c->write(inputsFor(halt));
  }
  stop_ = true;
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  if (client_) client_->close();
  client_.reset();
}

void UrLink::waitFor(double s) {
  std::unique_lock<std::mutex> lock(wake_mutex_);
  wake_.wait_for(lock, std::chrono::duration<double>(s),
                 [this] { return stop_.load() || dashboard_pending_.load(); });
}

bool UrLink::connectOnce() {
  RtdeClientOptions o;
  o.host = address_.host;
  o.port = address_.rtde_port;
  o.connect_timeout = live_.ur.connect_timeout;
  o.frequency = live_.ur.frequency;
  o.halt_register = live_.ur.halt_register;
  o.heartbeat_register = live_.ur.heartbeat_register;
  o.permit_bit = live_.ur.permit_bit;
  o.speed_slider = live_.ur.speed_slider;
  auto c = std::make_shared<RtdeClient>(o);
  try {
    c->connect();
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_error_ = e.what();
    return false;
  }
  connected_at_ = Clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  client_ = std::move(c);
  last_error_.clear();
  return true;
}

void UrLink::dropIfDead() {
  const auto c = client();
  if (!c) return;
  // A controller that keeps the socket open but sends nothing is as lost as a closed one.
  const double stale = std::max(1.0, 10.0 * live_.ur.link_timeout);
  const auto latest = c->latest();
  const auto last = latest ? latest->arrival : connected_at_;
  const bool silent = Clock::now() - last > std::chrono::duration<double>(stale);
  if (c->connected() && !silent) return;
  c->close();
  std::lock_guard<std::mutex> lock(mutex_);
  last_error_ = silent ? "no RTDE data for " + seconds(stale) + " s" : c->error();
  client_.reset();
}

void UrLink::sendDashboard() {
  dashboard_pending_ = false;
  if (!dashboard_) {
    dashboard_ = std::make_unique<DashboardClient>(address_.host, address_.dashboard_port,
                                                   live_.ur.connect_timeout);
  }
  std::string detail;
  const char* what = dashboard_action_ == DashboardAction::kPause ? "pause" : "stop";
  try {
    if (!dashboard_->connected()) dashboard_->connect();
    const std::string reply =
        dashboard_action_ == DashboardAction::kPause ? dashboard_->pause() : dashboard_->stop();
    detail = std::string("dashboard ") + what + ": " + reply;
  } catch (const std::exception& e) {
    dashboard_->close();
    detail = std::string("dashboard ") + what + " failed: " + e.what();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  dashboard_detail_ = detail;
}

void UrLink::run() {
  double backoff = live_.reconnect_min;
  bool ever_connected = false;
  while (!stop_.load()) {
    if (dashboard_pending_.load()) sendDashboard();
    dropIfDead();
    if (client()) {
      waitFor(0.02);
      continue;
    }
    if (connectOnce()) {
      if (ever_connected) ++reconnects_;
      ever_connected = true;
      backoff = live_.reconnect_min;
      continue;
    }
    const auto until = Clock::now() + std::chrono::duration<double>(backoff);
    while (!stop_.load() && Clock::now() < until) {
      if (dashboard_pending_.load()) sendDashboard();
      waitFor(std::chrono::duration<double>(until - Clock::now()).count());
    }
    backoff = std::min(2.0 * backoff, live_.reconnect_max);
  }
  if (dashboard_) dashboard_->close();
}

}  // namespace

UrAddress parseUrAddress(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("ur address '" + text + "': " + why +
                                 "; expected HOST[:RTDE_PORT[:DASHBOARD_PORT]], e.g. "
                                 "ur:192.168.1.10 or ur:192.168.1.10:30004:29999");
  };
  UrAddress a;
  std::string rest;
  if (!text.empty() && text[0] == '[') {
    const auto close = text.find(']');
    if (close == std::string::npos) throw bad("no ']' after the IPv6 host");
    a.host = text.substr(1, close - 1);
    rest = text.substr(close + 1);
    if (!rest.empty() && rest[0] != ':') throw bad("':' expected after ']'");
  } else {
    const auto colon = text.find(':');
    a.host = text.substr(0, colon);
    rest = colon == std::string::npos ? "" : text.substr(colon);
  }
  if (a.host.empty()) throw bad("no host");
  if (rest.empty()) return a;
  const auto second = rest.find(':', 1);
  if (!parsePort(rest.substr(1, second == std::string::npos ? second : second - 1), a.rtde_port)) {
    throw bad("bad RTDE port");
  }
  if (second != std::string::npos && !parsePort(rest.substr(second + 1), a.dashboard_port)) {
    throw bad("bad dashboard port");
  }
  return a;
}

std::unique_ptr<live::RobotLink> makeUrLink(const UrAddress& address,
                                            const config::LiveConfig& live,
                                            const live::MonitorClock& clock) {
  return std::make_unique<UrLink>(address, live, clock);
}

}  // namespace cellguard::robot
