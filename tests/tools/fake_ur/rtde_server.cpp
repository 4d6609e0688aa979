#include "tests/tools/fake_ur/rtde_server.hpp"

#include <sys/socket.h>

#include <algorithm>
#include <cmath>

namespace cellguard::fake_ur {

namespace {

namespace rtde = robot::rtde;
using rtde::PackageType;

constexpr std::size_t kMaxBacklog = 1 << 20;  // ~ 8 s at 500 Hz: the client stopped reading

nlohmann::json valueJson(const rtde::Value& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

}  // namespace

RtdeServer::RtdeServer(robot::Socket listener, const Options& options, RobotSim& sim)
    : listener_(std::move(listener)), options_(options), sim_(sim) {}

void RtdeServer::accept() {
  const int fd = ::accept4(listener_.fd(), nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
  if (fd < 0) return;
  auto s = std::make_unique<Session>();
  s->id = next_id_++;
  s->socket = robot::Socket(fd);
  sim_.log("connect", {{"port", "rtde"}, {"session", s->id}});
  sessions_[fd] = std::move(s);
}

std::vector<std::pair<int, bool>> RtdeServer::sessionFds() const {
  std::vector<std::pair<int, bool>> out;
  for (const auto& [fd, s] : sessions_) out.emplace_back(fd, !s->out.empty());
  return out;
}

void RtdeServer::onReadable(int fd) {
  const auto it = sessions_.find(fd);
  if (it == sessions_.end()) return;
  Session& s = *it->second;
  std::uint8_t buf[8192];
  const long n = robot::readSome(fd, buf, sizeof buf);
  if (n == 0 || n == -1) return drop(fd, n == 0 ? "closed by the client" : "read error");
  if (n < 0) return;
  s.parser.feed(buf, static_cast<std::size_t>(n));
  rtde::Package p;
  while (true) {
    const auto status = s.parser.next(p);
    if (status == rtde::StreamParser::Status::kError) return drop(fd, s.parser.error());
    if (status == rtde::StreamParser::Status::kNeedMore) break;
    handle(s, p);
    if (sessions_.count(fd) == 0) return;  // handle() dropped it
  }
}

void RtdeServer::onWritable(int fd) {
  const auto it = sessions_.find(fd);
  if (it != sessions_.end()) flush(*it->second);
}

void RtdeServer::handle(Session& s, const rtde::Package& p) {
  std::string why;
  switch (static_cast<PackageType>(p.type)) {
    case PackageType::kRequestProtocolVersion: {
      const auto v = rtde::decodeRequestProtocolVersion(p.payload, why);
      const bool ok = v && *v >= 1 && *v <= options_.max_protocol;
      if (ok) s.protocol = *v;
      sim_.log("rtde_setup",
               {{"session", s.id}, {"request", "V"}, {"version", v ? *v : -1}, {"accepted", ok}});
      return queue(s, rtde::encodeAccepted(PackageType::kRequestProtocolVersion, ok));
    }
    case PackageType::kGetUrControlVersion:
      sim_.log("rtde_setup", {{"session", s.id}, {"request", "v"}});
      return queue(s, rtde::encodeVersionReply(options_.version));
    case PackageType::kSetupOutputs:
      return setupOutputs(s, p.payload);
    case PackageType::kSetupInputs:
      return setupInputs(s, p.payload);
    case PackageType::kStart:
      s.started = !s.output_names.empty();
      s.next_send = 0.0;  // the first package goes out at the next tick
      sim_.log("rtde_setup", {{"session", s.id}, {"request", "S"}, {"accepted", s.started}});
      return queue(s, rtde::encodeAccepted(PackageType::kStart, s.started));
    case PackageType::kPause:
      s.started = false;
      sim_.log("rtde_setup", {{"session", s.id}, {"request", "P"}});
      return queue(s, rtde::encodeAccepted(PackageType::kPause, true));
    case PackageType::kDataPackage:
      return inputData(s, p.payload);
    case PackageType::kTextMessage:
      sim_.log("rtde_message", {{"session", s.id}});
      return;
  }
}

void RtdeServer::setupOutputs(Session& s, const rtde::Bytes& payload) {
  std::string why;
  const auto req = rtde::decodeSetupRequest(true, s.protocol, payload, why);
  if (!req) return drop(s.socket.fd(), "bad output setup: " + why);
  rtde::SetupReply reply;
  bool ok = true;
  for (const auto& name : req->names) {
    const auto type = RobotSim::outputType(name);
    reply.types.emplace_back(type ? rtde::typeName(*type) : "NOT_FOUND");
    ok = ok && type.has_value();
  }
  const double freq = s.protocol >= 2 ? req->frequency : 125.0;
  if (!(freq > 0)) ok = false;
  if (ok) {
    s.output_id = reply.recipe_id = next_recipe_++;
    s.output_names = req->names;
    s.period = 1.0 / std::min(freq, options_.rate);
  }
  sim_.log("rtde_setup", {{"session", s.id},
                          {"request", "O"},
                          {"names", req->names},
                          {"frequency", freq},
                          {"types", reply.types},
                          {"accepted", ok}});
  queue(s, rtde::encodeSetupReply(PackageType::kSetupOutputs, s.protocol, reply));
}

std::string RtdeServer::ownerOf(const std::string& input, int session) const {
  const auto it = owners_.find(input);
  return it != owners_.end() && it->second != session ? "IN_USE" : "";
}

void RtdeServer::setupInputs(Session& s, const rtde::Bytes& payload) {
  std::string why;
  const auto req = rtde::decodeSetupRequest(false, s.protocol, payload, why);
  if (!req) return drop(s.socket.fd(), "bad input setup: " + why);
  rtde::SetupReply reply;
  InputRecipe recipe;
  bool ok = true;
  for (const auto& name : req->names) {
    const auto type = RobotSim::inputType(name);
    std::string t = type ? ownerOf(name, s.id) : "NOT_FOUND";
    if (t.empty()) {
      t = rtde::typeName(*type);
      recipe.types.push_back(*type);
    }
    ok = ok && recipe.types.size() == reply.types.size() + 1;
    reply.types.push_back(t);
  }
  if (ok) {
    reply.recipe_id = next_recipe_++;
    recipe.names = req->names;
    for (const auto& name : req->names) owners_[name] = s.id;
    s.inputs[reply.recipe_id] = recipe;
  }
  sim_.log("rtde_setup", {{"session", s.id},
                          {"request", "I"},
                          {"names", req->names},
                          {"types", reply.types},
                          {"accepted", ok}});
  queue(s, rtde::encodeSetupReply(PackageType::kSetupInputs, s.protocol, reply));
}

void RtdeServer::inputData(Session& s, const rtde::Bytes& payload) {
  if (payload.empty()) return drop(s.socket.fd(), "empty input package");
  const auto it = s.inputs.find(payload[0]);
  if (it == s.inputs.end()) return drop(s.socket.fd(), "input package of an unknown recipe");
  std::string why;
  const auto data = rtde::decodeData(true, it->second.types, payload, why);
  if (!data) return drop(s.socket.fd(), "bad input package: " + why);
  nlohmann::json values = nlohmann::json::object();
  for (std::size_t i = 0; i < data->values.size(); ++i) {
    sim_.setInput(it->second.names[i], data->values[i]);
    values[it->second.names[i]] = valueJson(data->values[i]);
  }
  sim_.log("rtde_in", {{"session", s.id}, {"values", values}});
}

void RtdeServer::stream(double now) {
  for (auto& [fd, s] : sessions_) {
    if (!s->started || now < s->next_send) continue;
    // A late tick sends one package, not a burst (a busy controller skips packages too).
    s->next_send = std::max(s->next_send + s->period, now);
    std::vector<rtde::Value> values;
    for (const auto& name : s->output_names) values.push_back(sim_.output(name));
    queue(*s, rtde::encodeOutputData(s->protocol >= 2, s->output_id, values));
  }
  std::vector<int> stalled;
  for (const auto& [fd, s] : sessions_) {
    if (s->out.size() > kMaxBacklog) stalled.push_back(fd);
  }
  for (int fd : stalled) drop(fd, "the client stopped reading");
}

void RtdeServer::queue(Session& s, const rtde::Bytes& bytes) {
  s.out.insert(s.out.end(), bytes.begin(), bytes.end());
  flush(s);
}

void RtdeServer::flush(Session& s) {
  std::size_t done = 0;
  while (done < s.out.size()) {
    const ssize_t n = ::send(s.socket.fd(), s.out.data() + done, s.out.size() - done,
                             MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n <= 0) break;  // EAGAIN: poll for POLLOUT; a real error shows up as a read error
    done += static_cast<std::size_t>(n);
  }
  s.out.erase(s.out.begin(), s.out.begin() + static_cast<std::ptrdiff_t>(done));
}

void RtdeServer::drop(int fd, const std::string& why) {
  const auto it = sessions_.find(fd);
  if (it == sessions_.end()) return;
  const int id = it->second->id;
  for (auto o = owners_.begin(); o != owners_.end();) {
    o = o->second == id ? owners_.erase(o) : std::next(o);
  }
  sim_.log("disconnect", {{"port", "rtde"}, {"session", id}, {"reason", why}});
  sessions_.erase(it);
}

void RtdeServer::closeAll() {
  while (!sessions_.empty()) drop(sessions_.begin()->first, "fake_ur exits");
  listener_.close();
}

}  // namespace cellguard::fake_ur
