#include "app/robot/modbus/modbus_link.hpp"

#include <string>

#include "app/robot/modbus/modbus_server.hpp"

namespace cellguard::robot {
namespace {

using Clock = std::chrono::steady_clock;

class ModbusLink final : public live::RobotLink {
 public:
  ModbusLink(int port, const config::LiveConfig& live, const live::MonitorClock& clock)
      : config_(live.modbus),
        clock_(clock),
        name_("modbus:" + live.modbus.bind + ":" + std::to_string(port)),
        server_(live.modbus.bind, port) {}
  ~ModbusLink() override { close(); }

  live::SteadyTime send(const live::Decision& decision) override {
    if (closed_) return {};
    // Before the first frame (a start-up watchdog tick) the age is unknown: 0xffff.
    const double age = decision.frame_time < 0.0 ? -1.0 : clock_.now() - decision.frame_time;
    tables_ = modbus_map::encodeDecision(decision, age);
    server_.publish(tables_);
    return Clock::now();
  }

  live::LinkInput poll() override {
    live::LinkInput input;
    const ModbusPeerState peer = server_.peer();
    for (; stop_edges_ < peer.stop_edges; ++stop_edges_) {
      input.commands.push_back({perception::CommandKind::kStop, "modbus"});
    }
    input.hold = holdReason(peer);
    return input;
  }

  void close() override {
    if (closed_) return;
    closed_ = true;
    tables_.safe_to_move = false;
    tables_.input[modbus_map::kSpeedPermille] = 0;
    server_.publish(tables_);
    server_.stop(std::chrono::milliseconds(250));
  }

  live::LinkHealth health() const override {
    const ModbusPeerState peer = server_.peer();
    live::LinkHealth health;
    health.name = name_;
    const std::string hold = holdReason(peer);
    health.connected = hold.empty() && peer.clients > 0;
    health.detail = !hold.empty() ? hold : std::to_string(peer.clients) + " client(s)";
    health.rate_hz = peer.request_rate;
    health.last_message =
        peer.last_request == Clock::time_point{} ? -1.0 : clock_.toMonitor(peer.last_request);
    health.reconnects = peer.accepted > 0 ? peer.accepted - 1 : 0;
    return health;
  }

 private:
  std::string holdReason(const ModbusPeerState& peer) const {
    if (closed_) return "modbus: closed";
    if (!peer.running) return "modbus: server stopped: " + peer.error;
    if (config_.peer_timeout <= 0.0) return {};
    if (peer.clients == 0) return "modbus: no PLC connected";
    const double quiet =
        std::chrono::duration<double>(Clock::now() - peer.heartbeat_changed).count();
    if (quiet > config_.peer_timeout) return "modbus: PLC heartbeat stalled";
    return {};
  }

  config::ModbusLinkConfig config_;
  const live::MonitorClock& clock_;
  std::string name_;
  ModbusServer server_;
  modbus_map::OutputTables tables_ = modbus_map::initialTables();
  std::uint64_t stop_edges_ = 0;
  bool closed_ = false;
};

}  // namespace

std::unique_ptr<live::RobotLink> makeModbusLink(int port, const config::LiveConfig& live,
                                                const live::MonitorClock& clock) {
  return std::make_unique<ModbusLink>(port, live, clock);
}

}  // namespace cellguard::robot
