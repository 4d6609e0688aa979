// The Modbus link against a real libmodbus client on 127.0.0.1 (free ports, never 502).
#include "app/robot/modbus/modbus_link.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>

#include <atomic>
#include <cerrno>
#include <thread>

#include "tests/robot/modbus_test_support.hpp"

namespace cellguard::robot {
namespace {

using test::ModbusClient;
using test::waitFor;

class ModbusLinkTest : public ::testing::Test {
 protected:
  void open(double peer_timeout = 0.0) {
    live_.modbus.peer_timeout = peer_timeout;
    for (int attempt = 0; attempt < 5 && !link_; ++attempt) {
      port_ = test::freeLoopbackPort();
      try {
        link_ = makeModbusLink(port_, live_, clock_);
      } catch (const std::runtime_error&) {  // another process took the port meanwhile
      }
    }
    ASSERT_TRUE(link_);
  }
  live::Decision run(std::uint64_t seq) const {
    live::Decision d;
    d.seq = seq;
    d.frame = seq;
    d.time = clock_.now();
    d.frame_time = d.time;
    d.state = perception::SafetyState::kRun;
    d.may_move = true;
    d.speed_fraction = 1.0;
    return d;
  }
  static int readCoil(ModbusClient& client) {
    std::uint8_t bit = 0xee;
    return modbus_read_bits(client.ctx(), 0, 1, &bit) == 1 ? bit : -1;
  }
  std::vector<perception::Command> stopsWithin(double seconds) {
    std::vector<perception::Command> all;
    waitFor(
        [&] {
          for (auto& c : link_->poll().commands) all.push_back(c);
          return false;
        },
        seconds);
    return all;
  }

  config::LiveConfig live_;
  live::MonitorClock clock_;
  int port_ = 0;
  std::unique_ptr<live::RobotLink> link_;
};

TEST_F(ModbusLinkTest, ServesTheSafeTablesBeforeTheFirstDecision) {
  open();
  ModbusClient client(port_);
  ASSERT_TRUE(client.connected());
  EXPECT_EQ(readCoil(client), 0);
  std::uint16_t regs[7] = {};
  ASSERT_EQ(modbus_read_input_registers(client.ctx(), 0, 7, regs), 7);
  EXPECT_EQ(regs[0], 1);  // HALT
  EXPECT_EQ(regs[4], 0xffff);
  EXPECT_EQ(regs[6], 0xffff);
  EXPECT_TRUE(link_->poll().hold.empty());  // peer_timeout 0: no client is no hold
}

TEST_F(ModbusLinkTest, ClientReadsTheWholeMap) {
  open();
  ModbusClient client(port_);
  ASSERT_TRUE(client.connected());
  // Monitor-clock times are never negative: let the clock pass 40 ms first.
  while (clock_.now() < 0.05) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  live::Decision d = run(70001);
  d.time = d.frame_time = clock_.now() - 0.040;  // the frame arrived 40 ms ago
  d.speed_fraction = 0.25;
  d.min_distance = 0.8765;
  d.reasons = live::reasonBit(perception::Reason::kSeparationLost) | 1u;
  const auto before = std::chrono::steady_clock::now();
  const live::SteadyTime sent = link_->send(d);
  EXPECT_GE(sent, before);
  EXPECT_EQ(readCoil(client), 1);
  std::uint8_t input = 0;
  ASSERT_EQ(modbus_read_input_bits(client.ctx(), 0, 1, &input), 1);
  EXPECT_EQ(input, 1);
  std::uint16_t regs[7] = {};
  ASSERT_EQ(modbus_read_input_registers(client.ctx(), 0, 7, regs), 7);
  EXPECT_EQ(regs[0], 0);
  EXPECT_EQ(regs[1], 1u | (live::reasonBit(perception::Reason::kSeparationLost) & 0xffff));
  EXPECT_EQ(regs[2], live::reasonBit(perception::Reason::kSeparationLost) >> 16);
  EXPECT_EQ(regs[3], 70001 & 0xffff);
  EXPECT_EQ(regs[4], 877);
  EXPECT_EQ(regs[5], 250);
  EXPECT_GE(regs[6], 40);
  EXPECT_LT(regs[6], 200);
  // Out of the map: an exception, not data.
  EXPECT_EQ(modbus_read_input_registers(client.ctx(), 7, 1, regs), -1);
  EXPECT_EQ(errno, EMBXILADD);
  // A HALT decision clears the coil at once.
  d = run(70002);
  d.state = perception::SafetyState::kHalt;
  d.may_move = false;
  link_->send(d);
  EXPECT_EQ(readCoil(client), 0);
  ASSERT_EQ(modbus_read_input_registers(client.ctx(), 0, 7, regs), 7);
  EXPECT_EQ(regs[0], 1);
  EXPECT_EQ(regs[3], 70002 & 0xffff);
  EXPECT_EQ(regs[5], 0);
}

// A watchdog tick before the first frame has no frame to age: 0xffff, not the tick's own age.
// Ticks after a frame report that frame's age, growing until the next frame.
TEST_F(ModbusLinkTest, FrameAgeIsUnknownUntilTheFirstFrame) {
  open();
  ModbusClient client(port_);
  ASSERT_TRUE(client.connected());
  auto age = [&] {
    std::uint16_t reg = 0;
    return modbus_read_input_registers(client.ctx(), 6, 1, &reg) == 1 ? int{reg} : -1;
  };
  live::Decision tick;
  tick.seq = 1;
  tick.time = clock_.now();  // frame 0, frame_time -1: no frame yet
  link_->send(tick);
  EXPECT_EQ(age(), 0xffff);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  ++tick.seq;
  tick.time = clock_.now();
  link_->send(tick);
  EXPECT_EQ(age(), 0xffff) << "a start-up tick's age is not a frame's";
  live::Decision frame = run(3);
  frame.frame = 0;  // the first frame is frame 0, as the start-up ticks said
  frame.frame_time = clock_.now() - 0.010;  // > 0: 30 ms have passed
  link_->send(frame);
  const int first = age();
  EXPECT_GE(first, 10);
  EXPECT_LT(first, 200);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  live::Decision later = frame;  // a watchdog tick after it: same frame, older
  later.seq = 4;
  later.time = clock_.now();
  link_->send(later);
  EXPECT_GE(age(), first + 45);
}

TEST_F(ModbusLinkTest, StopRequestGivesOneStopPerRisingEdge) {
  open();
  ModbusClient client(port_);
  ASSERT_TRUE(client.connected());
  EXPECT_TRUE(link_->poll().commands.empty());
  ASSERT_EQ(modbus_write_register(client.ctx(), 0, 1), 1);
  auto stops = stopsWithin(0.1);
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_EQ(stops[0].kind, perception::CommandKind::kStop);
  EXPECT_EQ(stops[0].source, "modbus");
  ASSERT_EQ(modbus_write_register(client.ctx(), 0, 7), 1);  // still nonzero: no new edge
  EXPECT_TRUE(stopsWithin(0.05).empty());
  const std::uint16_t low_high[2] = {0, 0};
  ASSERT_EQ(modbus_write_registers(client.ctx(), 0, 2, low_high), 2);
  ASSERT_EQ(modbus_write_register(client.ctx(), 0, 1), 1);
  EXPECT_EQ(stopsWithin(0.1).size(), 1u);
  std::uint16_t back = 0;
  ASSERT_EQ(modbus_read_registers(client.ctx(), 0, 1, &back), 1);
  EXPECT_EQ(back, 1);
}

TEST_F(ModbusLinkTest, StalledPlcHeartbeatHolds) {
  open(0.2);
  EXPECT_EQ(link_->poll().hold, "modbus: no PLC connected");
  EXPECT_FALSE(link_->health().connected);
  ModbusClient client(port_);
  ASSERT_TRUE(client.connected());
  std::uint16_t beat = 0;
  const auto beating = [&](double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    bool held = false;
    while (std::chrono::steady_clock::now() < end) {
      EXPECT_EQ(modbus_write_register(client.ctx(), 1, ++beat), 1);
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
      held = held || !link_->poll().hold.empty();
    }
    return held;
  };
  beating(0.1);  // the first beats clear the hold
  EXPECT_FALSE(beating(0.5));
  EXPECT_TRUE(link_->health().connected);
  // The PLC keeps polling but its counter stops.
  const auto stalled = std::chrono::steady_clock::now();
  ASSERT_TRUE(waitFor(
      [&] {
        std::uint8_t bit;
        modbus_read_bits(client.ctx(), 0, 1, &bit);
        return link_->poll().hold == "modbus: PLC heartbeat stalled";
      },
      2.0));
  EXPECT_GE(std::chrono::steady_clock::now() - stalled, std::chrono::milliseconds(150));
  EXPECT_FALSE(link_->health().connected);
  beating(0.1);
  EXPECT_TRUE(link_->poll().hold.empty());
  client.disconnect();
  EXPECT_TRUE(waitFor([&] { return link_->poll().hold == "modbus: no PLC connected"; }, 1.0));
}

TEST_F(ModbusLinkTest, ServesTwoClientsAtOnce) {
  open();
  ModbusClient a(port_), b(port_);
  ASSERT_TRUE(a.connected() && b.connected());
  link_->send(run(1));
  std::atomic<int> failures{0};
  std::thread other([&] {
    for (int i = 0; i < 50; ++i) failures += readCoil(b) == 1 ? 0 : 1;
  });
  for (int i = 0; i < 50; ++i) EXPECT_EQ(readCoil(a), 1);
  other.join();
  EXPECT_EQ(failures, 0);
  EXPECT_TRUE(waitFor([&] { return link_->health().detail == "2 client(s)"; }, 1.0));
  EXPECT_GT(link_->health().rate_hz, 50.0);
  EXPECT_GE(link_->health().last_message, 0.0);
}

TEST_F(ModbusLinkTest, SurvivesDisconnectsAndGarbage) {
  open();
  {
    ModbusClient gone(port_);
    ASSERT_TRUE(gone.connected());
    EXPECT_EQ(readCoil(gone), 0);
  }
  ASSERT_TRUE(waitFor([&] { return link_->health().detail == "0 client(s)"; }, 1.0));
  link_->send(run(2));
  // Not Modbus at all: the server drops that connection and goes on serving the others at once
  // (libmodbus would sleep its response timeout on some malformed requests).
  ModbusClient raw(port_);
  ASSERT_TRUE(raw.connected());
  const char junk[] = "\x00\x01\x00\x00\xff\xff\x01\x03garbage-garbage-garbage";
  ::send(modbus_get_socket(raw.ctx()), junk, sizeof(junk), MSG_NOSIGNAL);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto t0 = std::chrono::steady_clock::now();
  ModbusClient again(port_);
  ASSERT_TRUE(again.connected());
  EXPECT_EQ(readCoil(again), 1);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(200));
  EXPECT_EQ(link_->health().reconnects, 2u);
  EXPECT_TRUE(link_->health().connected);
}

TEST_F(ModbusLinkTest, RefusesWritesToTheCoil) {
  open();
  ModbusClient client(port_);
  ASSERT_TRUE(client.connected());
  EXPECT_EQ(modbus_write_bit(client.ctx(), 0, 1), -1);
  EXPECT_EQ(errno, EMBXILFUN);
  const std::uint8_t on = 1;
  EXPECT_EQ(modbus_write_bits(client.ctx(), 0, 1, &on), -1);
  EXPECT_EQ(errno, EMBXILFUN);
  EXPECT_EQ(readCoil(client), 0);
  EXPECT_EQ(modbus_write_register(client.ctx(), 2, 1), -1);  // beyond the holding registers
  EXPECT_EQ(errno, EMBXILADD);
}

TEST_F(ModbusLinkTest, CloseClearsTheCoilBeforeItStops) {
  open();
  ModbusClient client(port_);
  ASSERT_TRUE(client.connected());
  link_->send(run(1));
  std::atomic<int> last{-1};
  std::atomic<bool> ran_out{false};
  std::thread poller([&] {  // a PLC that keeps polling every 10 ms until the link is gone
    for (int i = 0; i < 300; ++i) {
      const int value = readCoil(client);
      if (value < 0) break;
      last = value;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ran_out = true;
  });
  ASSERT_TRUE(waitFor([&] { return last == 1; }, 1.0));
  const auto t0 = std::chrono::steady_clock::now();
  link_->close();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(400));
  poller.join();
  EXPECT_TRUE(ran_out);
  EXPECT_EQ(last, 0);  // its last successful read saw the cleared permit
  link_->close();      // idempotent
  EXPECT_EQ(link_->send(run(2)), live::SteadyTime{});
  EXPECT_FALSE(link_->poll().hold.empty());
  ModbusClient late(port_);
  EXPECT_FALSE(late.connected());
}

TEST_F(ModbusLinkTest, BusyPortIsAClearError) {
  open();
  try {
    makeModbusLink(port_, live_, clock_);
    FAIL() << "a second server bound the same port";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "modbus: cannot listen on 127.0.0.1:" + std::to_string(port_) + ": ", 0),
              0u)
        << e.what();
  }
  config::LiveConfig bad = live_;
  bad.modbus.bind = "localhost";
  EXPECT_THROW(makeModbusLink(port_ + 1, bad, clock_), std::runtime_error);
}

}  // namespace
}  // namespace cellguard::robot
