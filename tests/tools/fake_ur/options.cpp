#include "tests/tools/fake_ur/options.hpp"

#include <cstdlib>
#include <functional>
#include <map>
#include <stdexcept>

namespace cellguard::fake_ur {

namespace {

double toDouble(const std::string& flag, const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) {
    throw std::invalid_argument(flag + ": '" + s + "' is not a number");
  }
  return v;
}

int toInt(const std::string& flag, const std::string& s) {
  const double v = toDouble(flag, s);
  if (v != static_cast<int>(v)) throw std::invalid_argument(flag + ": '" + s + "' is no integer");
  return static_cast<int>(v);
}

robot::rtde::ControllerVersion toVersion(const std::string& s) {
  robot::rtde::ControllerVersion v;
  std::uint32_t* parts[] = {&v.major, &v.minor, &v.bugfix, &v.build};
  std::size_t start = 0;
  for (int i = 0; i < 4 && start <= s.size(); ++i) {
    const auto dot = s.find('.', start);
    *parts[i] = static_cast<std::uint32_t>(toInt("--version", s.substr(start, dot - start)));
    if (dot == std::string::npos) return v;
    start = dot + 1;
  }
  throw std::invalid_argument("--version: '" + s + "' (expected e.g. 5.11 or 3.15.7)");
}

}  // namespace

const char* usage() {
  return "usage: fake_ur --rtde-port P --dashboard-port Q --trajectory FILE --log FILE\n"
         "               [--version 5.11] [--rate HZ] [--watchdog-hz 10] [--duration S]\n"
         "               [--protective-stop-at T] [--max-protocol 2] [--halt-register 24]\n"
         "               [--heartbeat-register 25] [--permit-bit 64] [--own-program 1]\n"
         "A test double of a Universal Robots controller on 127.0.0.1 (RTDE + dashboard).\n"
         "--trajectory: a dataset's joints.csv, or a scenario (.yaml) whose robot script is\n"
         "played without stops.\n"
         "--own-program 1: the controller runs a program that ignores cellguard (a calibration\n"
         "session): the trajectory plays whatever the permit, heartbeat and halt register say.\n"
         "Port 0 picks a free port; the ports are printed on stdout.\n";
}

Options parseOptions(int argc, char** argv) {
  Options o;
  const std::map<std::string, std::function<void(const std::string&)>> flags = {
      {"--rtde-port", [&](const std::string& v) { o.rtde_port = toInt("--rtde-port", v); }},
      {"--dashboard-port",
       [&](const std::string& v) { o.dashboard_port = toInt("--dashboard-port", v); }},
      {"--trajectory", [&](const std::string& v) { o.trajectory = v; }},
      {"--log", [&](const std::string& v) { o.log = v; }},
      {"--version", [&](const std::string& v) { o.version = toVersion(v); }},
      {"--rate", [&](const std::string& v) { o.rate = toDouble("--rate", v); }},
      {"--watchdog-hz",
       [&](const std::string& v) { o.watchdog_hz = toDouble("--watchdog-hz", v); }},
      {"--duration", [&](const std::string& v) { o.duration = toDouble("--duration", v); }},
      {"--protective-stop-at",
       [&](const std::string& v) { o.protective_stop_at = toDouble("--protective-stop-at", v); }},
      {"--max-protocol",
       [&](const std::string& v) { o.max_protocol = toInt("--max-protocol", v); }},
      {"--halt-register",
       [&](const std::string& v) { o.halt_register = toInt("--halt-register", v); }},
      {"--heartbeat-register",
       [&](const std::string& v) { o.heartbeat_register = toInt("--heartbeat-register", v); }},
      {"--permit-bit", [&](const std::string& v) { o.permit_bit = toInt("--permit-bit", v); }},
      {"--own-program",
       [&](const std::string& v) { o.own_program = toInt("--own-program", v) != 0; }},
  };
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto it = flags.find(flag);
    if (it == flags.end()) throw std::invalid_argument("unknown option '" + flag + "'");
    if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
    it->second(argv[++i]);
  }
  if (o.trajectory.empty() || o.log.empty()) {
    throw std::invalid_argument("--trajectory and --log are required");
  }
  if (o.rate < 0 || o.watchdog_hz <= 0 || o.max_protocol < 1) {
    throw std::invalid_argument("--rate must be >= 0, --watchdog-hz > 0, --max-protocol >= 1");
  }
  if (o.rate == 0) o.rate = robot::rtde::maxRate(o.version);
  return o;
}

}  // namespace cellguard::fake_ur
