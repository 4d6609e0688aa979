#include "app/robot/ur/rtde_client.hpp"

#include <chrono>

namespace cellguard::robot {

namespace {

/// A steady-clock time as seconds, for live::MessageRate.
double seconds(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}

using rtde::PackageType;
using rtde::ValueType;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kMaxQueue = 5000;  // 10 s at 500 Hz

const std::vector<ValueType>& expectedOutputTypes() {
  static const std::vector<ValueType> types = {
      ValueType::kDouble, ValueType::kVector6d, ValueType::kVector6d, ValueType::kInt32,
      ValueType::kInt32,  ValueType::kUint32,   ValueType::kDouble};
  return types;
}

std::vector<ValueType> expectedInputTypes(bool speed_slider) {
  std::vector<ValueType> t = {ValueType::kInt32, ValueType::kInt32, ValueType::kBool};
  if (speed_slider) {
    t.push_back(ValueType::kUint32);
    t.push_back(ValueType::kDouble);
  }
  return t;
}

/// Throws unless the controller's types are the ones cellguard reads or writes.
void checkTypes(const std::vector<std::string>& names, const std::vector<ValueType>& got,
                const std::vector<ValueType>& want) {
  for (std::size_t i = 0; i < names.size() && i < got.size(); ++i) {
    if (got[i] != want[i]) {
      throw RtdeError("RTDE " + names[i] + ": the controller says " + rtde::typeName(got[i]) +
                      ", cellguard expects " + rtde::typeName(want[i]));
    }
  }
}

bool sendPackage(const Socket& s, const rtde::Bytes& bytes, double timeout) {
  return !bytes.empty() && writeAll(s.fd(), bytes.data(), bytes.size(), timeout);
}

}  // namespace

const std::vector<std::string>& rtdeOutputNames() {
  static const std::vector<std::string> names = {"timestamp",    "actual_q",    "actual_qd",
                                                 "robot_mode",   "safety_mode", "runtime_state",
                                                 "speed_scaling"};
  return names;
}

std::vector<std::string> rtdeInputNames(const RtdeClientOptions& o) {
  std::vector<std::string> names = {"input_int_register_" + std::to_string(o.halt_register),
                                    "input_int_register_" + std::to_string(o.heartbeat_register),
                                    "input_bit_register_" + std::to_string(o.permit_bit)};
  if (o.speed_slider) {
    names.push_back("speed_slider_mask");
    names.push_back("speed_slider_fraction");
  }
  return names;
}

RtdeClient::RtdeClient(RtdeClientOptions options) : options_(std::move(options)) {}

RtdeClient::~RtdeClient() { close(); }

void RtdeClient::connect() {
  socket_ = connectTcp(options_.host, options_.port, options_.connect_timeout);
  negotiateProtocol();
  if (!sendPackage(socket_, rtde::encodeGetUrControlVersion(), options_.connect_timeout)) {
    throw RtdeError("RTDE: cannot send the version request");
  }
  std::string why;
  const auto version = rtde::decodeVersionReply(
      await(PackageType::kGetUrControlVersion, "controller version").payload, why);
  if (!version) throw RtdeError("RTDE controller version: " + why);
  version_ = *version;
  setupOutputs();
  setupInputs();
  if (!sendPackage(socket_, rtde::encodeStart(), options_.connect_timeout)) {
    throw RtdeError("RTDE: cannot send start");
  }
  const auto started = rtde::decodeAccepted(await(PackageType::kStart, "start").payload, why);
  if (!started || !*started) throw RtdeError("RTDE: the controller refused to start the stream");
  alive_ = true;
  reader_ = std::thread([this] { readerLoop(); });
}

void RtdeClient::negotiateProtocol() {
  for (std::uint16_t version : {2, 1}) {
    if (!sendPackage(socket_, rtde::encodeRequestProtocolVersion(version),
                     options_.connect_timeout)) {
      throw RtdeError("RTDE: cannot send the protocol request");
    }
    std::string why;
    const auto ok = rtde::decodeAccepted(
        await(PackageType::kRequestProtocolVersion, "protocol version").payload, why);
    if (!ok) throw RtdeError("RTDE protocol reply: " + why);
    if (*ok) {
      protocol_ = version;
      return;
    }
  }
  throw RtdeError("RTDE: the controller accepts neither protocol version 2 nor 1");
}

void RtdeClient::setupOutputs() {
  frequency_ = options_.frequency > 0 ? options_.frequency : rtde::maxRate(version_);
  const auto& names = rtdeOutputNames();
  if (!sendPackage(socket_, rtde::encodeSetupOutputs(protocol_, frequency_, names),
                   options_.connect_timeout)) {
    throw RtdeError("RTDE: cannot send the output setup");
  }
  std::string why;
  const auto reply = rtde::decodeSetupReply(
      protocol_ >= 2, await(PackageType::kSetupOutputs, "output setup").payload, why);
  if (!reply) throw RtdeError("RTDE output setup: " + why);
  const auto types = rtde::recipeTypes(names, *reply, why);
  if (!types) throw RtdeError("RTDE output " + why);
  checkTypes(names, *types, expectedOutputTypes());
  output_id_ = reply->recipe_id;
  output_types_ = *types;
}

void RtdeClient::setupInputs() {
  const auto names = rtdeInputNames(options_);
  if (!sendPackage(socket_, rtde::encodeSetupInputs(names), options_.connect_timeout)) {
    throw RtdeError("RTDE: cannot send the input setup");
  }
  std::string why;
  const auto reply =
      rtde::decodeSetupReply(true, await(PackageType::kSetupInputs, "input setup").payload, why);
  if (!reply) throw RtdeError("RTDE input setup: " + why);
  const auto types = rtde::recipeTypes(names, *reply, why);
  if (!types) throw RtdeError("RTDE input " + why);
  checkTypes(names, *types, expectedInputTypes(options_.speed_slider));
  if (reply->recipe_id == 0) throw RtdeError("RTDE input setup: recipe id 0 (refused)");
  input_id_ = reply->recipe_id;
}

rtde::Package RtdeClient::await(PackageType type, const char* what) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(options_.connect_timeout));
  std::uint8_t buf[4096];
  rtde::Package p;
  while (true) {
    const auto status = parser_.next(p);
    if (status == rtde::StreamParser::Status::kError) throw RtdeError("RTDE: " + parser_.error());
    if (status == rtde::StreamParser::Status::kPackage) {
      if (p.type == static_cast<std::uint8_t>(type)) return p;
      continue;  // text messages and strays before the reply
    }
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0 || waitReadable(socket_.fd(), left) <= 0) {
      throw RtdeError(std::string("RTDE: no reply to the ") + what + " request within " +
                      std::to_string(options_.connect_timeout) + " s");
    }
    const long n = readSome(socket_.fd(), buf, sizeof buf);
    if (n == 0 || n == -1) {
      throw RtdeError(std::string("RTDE: the controller closed the connection during the ") + what +
                      " request");
    }
    if (n > 0) parser_.feed(buf, static_cast<std::size_t>(n));
  }
}

void RtdeClient::readerLoop() {
  std::uint8_t buf[16384];
  rtde::Package p;
  while (!stop_.load()) {
    // Packages that arrived with the start reply are already in the parser.
    auto status = parser_.next(p);
    for (; status == rtde::StreamParser::Status::kPackage; status = parser_.next(p)) handle(p);
    if (status == rtde::StreamParser::Status::kError) return fail(parser_.error());
    if (!alive_.load()) return;
    const int ready = waitReadable(socket_.fd(), 0.05);
    if (ready < 0) return fail("poll failed");
    if (ready == 0) continue;
    const long n = readSome(socket_.fd(), buf, sizeof buf);
    if (n == 0) return fail("the controller closed the connection");
    if (n == -1) return fail("read failed");
    if (n > 0) parser_.feed(buf, static_cast<std::size_t>(n));
  }
}

void RtdeClient::handle(const rtde::Package& p) {
  if (p.type != static_cast<std::uint8_t>(PackageType::kDataPackage)) return;
  std::string why;
  const bool with_id = protocol_ >= 2;
  const auto data = rtde::decodeData(with_id, output_types_, p.payload, why);
  if (!data || (with_id && data->recipe_id != output_id_)) {
    return fail(data ? "data package of an unknown recipe" : "bad data package: " + why);
  }
  RtdeSample s;
  s.arrival = Clock::now();
  s.controller_time = std::get<double>(data->values[0]);
  s.q = std::get<std::array<double, 6>>(data->values[1]);
  s.qd = std::get<std::array<double, 6>>(data->values[2]);
  s.robot_mode = std::get<std::int32_t>(data->values[3]);
  s.safety_mode = std::get<std::int32_t>(data->values[4]);
  s.runtime_state = std::get<std::uint32_t>(data->values[5]);
  s.speed_scaling = std::get<double>(data->values[6]);
  std::lock_guard<std::mutex> lock(mutex_);
  queue_.push_back(s);
  if (queue_.size() > kMaxQueue) queue_.pop_front();
  rate_.add(seconds(s.arrival));
  latest_ = s;
  ++received_;
}

void RtdeClient::fail(const std::string& why) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (error_.empty()) error_ = why;
  }
  alive_ = false;
}

live::SteadyTime RtdeClient::write(const RtdeInputs& in) {
  std::lock_guard<std::mutex> lock(write_mutex_);
  if (!alive_.load() || !socket_.valid()) return {};
  std::vector<rtde::Value> values = {in.halt, in.heartbeat, in.permit};
  if (options_.speed_slider) {
    values.emplace_back(std::uint32_t{1});
    values.emplace_back(in.speed_fraction);
  }
  if (!sendPackage(socket_, rtde::encodeInputData(input_id_, values), 0.001)) {
    fail("write failed");
    socket_.shutdown();  // a partial package would corrupt the stream: end the session
    return {};
  }
  return Clock::now();
}

std::vector<RtdeSample> RtdeClient::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<RtdeSample> out(queue_.begin(), queue_.end());
  queue_.clear();
  return out;
}

std::optional<RtdeSample> RtdeClient::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

std::string RtdeClient::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

double RtdeClient::rateHz() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rate_.rate(seconds(Clock::now()));
}

void RtdeClient::close() {
  stop_ = true;
  socket_.shutdown();
  if (reader_.joinable()) reader_.join();
  std::lock_guard<std::mutex> lock(write_mutex_);
  if (alive_.load()) fail("closed");
  socket_.close();
}

}  // namespace cellguard::robot
