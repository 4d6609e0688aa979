#include "app/robot/modbus/modbus_server.hpp"

#include <arpa/inet.h>
#include <modbus/modbus.h>
#include <sys/select.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "app/robot/modbus/modbus_request.hpp"

namespace cellguard::robot {
namespace {

using Clock = std::chrono::steady_clock;

double steadySeconds(Clock::time_point t) {
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}

}  // namespace

namespace modbus_request {
namespace {

bool allowedFunction(int function) {
  switch (function) {
    case MODBUS_FC_READ_COILS:
    case MODBUS_FC_READ_DISCRETE_INPUTS:
    case MODBUS_FC_READ_HOLDING_REGISTERS:
    case MODBUS_FC_READ_INPUT_REGISTERS:
    case MODBUS_FC_WRITE_SINGLE_REGISTER:
    case MODBUS_FC_WRITE_MULTIPLE_REGISTERS:
    case MODBUS_FC_REPORT_SLAVE_ID:
    case MODBUS_FC_MASK_WRITE_REGISTER:
    case MODBUS_FC_WRITE_AND_READ_REGISTERS:
      return true;
    default:  // coil writes (0x05, 0x0F) and everything libmodbus does not implement
      return false;
  }
}

}  // namespace

void configure(modbus_t* ctx) {
  // A readable socket holds a request's start; the rest must follow quickly, and a client that
  // stalls mid-request must not hold the other clients up for libmodbus's default 0.5 s.
  modbus_set_indication_timeout(ctx, 0, 100000);
  modbus_set_byte_timeout(ctx, 0, 100000);
  // libmodbus answers some malformed requests by sleeping the response timeout (0.5 s by
  // default) before it flushes the socket, which would stall every other client that long.
  modbus_set_response_timeout(ctx, 0, 10000);
}

modbus_mapping_t* newMapping() {
  return modbus_mapping_new(modbus_map::kBitCount, modbus_map::kBitCount,
                            modbus_map::kHoldingRegisterCount, modbus_map::kInputRegisterCount);
}

int answer(modbus_t* ctx, const std::uint8_t* request, int length, modbus_mapping_t& map,
           const modbus_map::OutputTables& published) {
  map.tab_bits[modbus_map::kSafeToMove] = published.safe_to_move ? 1 : 0;
  map.tab_input_bits[modbus_map::kSafeToMove] = published.safe_to_move ? 1 : 0;
  std::copy(published.input.begin(), published.input.end(), map.tab_input_registers);
  const int function = request[modbus_get_header_length(ctx)];
  return allowedFunction(function)
             ? modbus_reply(ctx, request, length, &map)
             : modbus_reply_exception(ctx, request, MODBUS_EXCEPTION_ILLEGAL_FUNCTION);
}

}  // namespace modbus_request

struct ModbusServer::Loop {
  struct Client {
    int fd = -1;
    bool served_after_stop = false;
  };
  modbus_t* ctx = nullptr;
  modbus_mapping_t* map = nullptr;
  int listen_fd = -1;
  std::vector<Client> clients;

  ~Loop() {
    for (const Client& c : clients) ::close(c.fd);
    if (listen_fd >= 0) ::close(listen_fd);
    if (map) modbus_mapping_free(map);
    if (ctx) modbus_free(ctx);  // not modbus_close: the sockets above are ours
  }
};

ModbusServer::ModbusServer(const std::string& bind, int port) : loop_(std::make_unique<Loop>()) {
  const std::string where = "modbus: cannot listen on " + bind + ":" + std::to_string(port) + ": ";
  in_addr parsed{};
  if (port < 1 || port > 65535) throw std::runtime_error(where + "port out of 1..65535");
  if (inet_pton(AF_INET, bind.c_str(), &parsed) != 1) {
    throw std::runtime_error(where + "not a dotted IPv4 address");
  }
  loop_->ctx = modbus_new_tcp(bind.c_str(), port);
  if (!loop_->ctx) throw std::runtime_error(where + modbus_strerror(errno));
  modbus_request::configure(loop_->ctx);
  loop_->map = modbus_request::newMapping();
  if (!loop_->map) throw std::runtime_error(where + "out of memory");
  loop_->listen_fd = modbus_tcp_listen(loop_->ctx, kMaxClients);
  if (loop_->listen_fd < 0) throw std::runtime_error(where + std::strerror(errno));
  peer_.running = true;
  peer_.heartbeat_changed = Clock::now();
  thread_ = std::thread([this] { run(); });
}

ModbusServer::~ModbusServer() { stop(std::chrono::milliseconds(0)); }

void ModbusServer::publish(const modbus_map::OutputTables& tables) {
  std::lock_guard<std::mutex> lock(mutex_);
  published_ = tables;
}

ModbusPeerState ModbusServer::peer() const {
  std::lock_guard<std::mutex> lock(mutex_);
  ModbusPeerState copy = peer_;
  copy.request_rate = rate_.rate(steadySeconds(Clock::now()));
  return copy;
}

void ModbusServer::stop(std::chrono::milliseconds grace) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!stop_requested_) {
      stop_requested_ = true;
      stop_deadline_ = Clock::now() + grace;
    }
  }
  if (thread_.joinable()) thread_.join();
  loop_.reset();
}

bool ModbusServer::stopNow(const Loop& loop) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!stop_requested_) return false;
  const bool all_served = std::all_of(loop.clients.begin(), loop.clients.end(),
                                      [](const Loop::Client& c) { return c.served_after_stop; });
  return all_served || Clock::now() >= stop_deadline_;
}

void ModbusServer::acceptClient() {
  int listen_fd = loop_->listen_fd;
  const int fd = modbus_tcp_accept(loop_->ctx, &listen_fd);
  if (fd < 0) return;  // the client went away before accept: nothing to serve
  bool stopping = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping = stop_requested_;
  }
  if (stopping || static_cast<int>(loop_->clients.size()) >= kMaxClients) {
    ::close(fd);
    return;
  }
  loop_->clients.push_back({fd, false});
  std::lock_guard<std::mutex> lock(mutex_);
  peer_.clients = static_cast<int>(loop_->clients.size());
  ++peer_.accepted;
}

bool ModbusServer::serve(int fd, bool& after_stop) {
  std::uint8_t request[MODBUS_TCP_MAX_ADU_LENGTH];
  modbus_set_socket(loop_->ctx, fd);
  const int length = modbus_receive(loop_->ctx, request);
  if (length < 0) return false;  // closed, reset, or a malformed request
  if (length == 0) return true;  // not for this server
  modbus_mapping_t& map = *loop_->map;
  bool stopping = false;
  modbus_map::OutputTables published;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    published = published_;
    stopping = stop_requested_;
  }
  const int sent = modbus_request::answer(loop_->ctx, request, length, map, published);
  const Clock::time_point now = Clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  const std::uint16_t stop = map.tab_registers[modbus_map::kStopRequest];
  const std::uint16_t beat = map.tab_registers[modbus_map::kPeerHeartbeat];
  if (peer_.holding[modbus_map::kStopRequest] == 0 && stop != 0) ++peer_.stop_edges;
  if (peer_.holding[modbus_map::kPeerHeartbeat] != beat) peer_.heartbeat_changed = now;
  peer_.holding[modbus_map::kStopRequest] = stop;
  peer_.holding[modbus_map::kPeerHeartbeat] = beat;
  peer_.last_request = now;
  rate_.add(steadySeconds(now));
  if (sent < 0) return false;
  after_stop = after_stop || stopping;
  return true;
}

void ModbusServer::run() {
  std::vector<Loop::Client>& clients = loop_->clients;
  std::string error;
  while (!stopNow(*loop_)) {
    fd_set readable;
    FD_ZERO(&readable);
    FD_SET(loop_->listen_fd, &readable);
    int max_fd = loop_->listen_fd;
    for (const Loop::Client& c : clients) {
      FD_SET(c.fd, &readable);
      max_fd = std::max(max_fd, c.fd);
    }
    timeval timeout{0, 20000};  // also how soon stop() is noticed
    const int ready = select(max_fd + 1, &readable, nullptr, nullptr, &timeout);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) {
      error = std::string("select: ") + std::strerror(errno);
      break;
    }
    const std::size_t before = clients.size();  // accepted ones are served from the next turn
    for (std::size_t i = 0; i < before; ++i) {
      if (FD_ISSET(clients[i].fd, &readable) &&
          !serve(clients[i].fd, clients[i].served_after_stop)) {
        ::close(clients[i].fd);
        clients[i].fd = -1;
      }
    }
    clients.erase(std::remove_if(clients.begin(), clients.end(),
                                 [](const Loop::Client& c) { return c.fd < 0; }),
                  clients.end());
    if (FD_ISSET(loop_->listen_fd, &readable)) acceptClient();
    std::lock_guard<std::mutex> lock(mutex_);
    peer_.clients = static_cast<int>(clients.size());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  peer_.running = false;
  peer_.clients = 0;
  peer_.error = error;
}

}  // namespace cellguard::robot
