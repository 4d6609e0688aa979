#include "app/live/live_status.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <system_error>

namespace cellguard::live {

namespace {

nlohmann::json linkJson(const LinkHealth& h, const char* role) {
  nlohmann::json j;
  j["name"] = h.name;
  j["role"] = role;
  j["connected"] = h.connected;
  j["detail"] = h.detail;
  j["rate_hz"] = h.rate_hz;
  j["last_message_s"] =
      h.last_message < 0 ? nlohmann::json(nullptr) : nlohmann::json(h.last_message);
  j["reconnects"] = h.reconnects;
  return j;
}

std::string linkText(const LinkHealth& h) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), " %.0f Hz", h.rate_hz);
  std::string s = h.name + (h.connected ? " ok" : " DOWN") + buf;
  if (!h.detail.empty()) s += " (" + h.detail + ")";
  return s;
}

}  // namespace

double residentMemoryMb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;  // kB
  }
  return 0.0;
}

nlohmann::json toJson(const LiveStatus& s) {
  nlohmann::json j;
  j["time_s"] = s.time;
  j["unix_time_s"] = s.unix_time;
  j["state"] = s.state;
  j["reasons"] = s.reasons;
  j["learning"] = s.learning;
  j["fps"] = s.fps;
  j["frames"] = s.frames;
  j["halts"] = s.halts;
  j["faults"] = s.faults;
  j["latency_ms"] = {
      {"p50", s.latency_ms.median}, {"p99", s.latency_ms.p99}, {"max", s.latency_ms.max}};
  j["speed_fraction"] = s.speed_fraction;
  j["rss_mb"] = s.rss_mb;
  j["min_distance_m"] =
      s.min_distance < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.min_distance);
  nlohmann::json links = nlohmann::json::array();
  links.push_back(linkJson(s.source, "source"));
  for (const LinkHealth& h : s.links) links.push_back(linkJson(h, "robot"));
  for (const LinkHealth& h : s.views) links.push_back(linkJson(h, "view"));
  j["links"] = links;
  return j;
}

bool writeStatusFile(const std::filesystem::path& path, const LiveStatus& status) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << toJson(status).dump(2) << "\n";
    if (!out) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

std::string progressLine(const LiveStatus& s) {
  char head[160];
  std::snprintf(
      head, sizeof(head),
      "monitor: %.1f s %s%s %.1f fps, %llu frames, %d halts, latency p50 %.2f p99 %.2f ms", s.time,
      s.state.c_str(), s.learning ? " (learning)" : "", s.fps,
      static_cast<unsigned long long>(s.frames), s.halts, s.latency_ms.median, s.latency_ms.p99);
  std::string line = head;
  if (!s.reasons.empty()) {
    line += " [";
    for (size_t k = 0; k < s.reasons.size(); ++k) line += (k ? "," : "") + s.reasons[k];
    line += "]";
  }
  line += " | " + linkText(s.source);
  for (const LinkHealth& h : s.links) line += " | " + linkText(h);
  for (const LinkHealth& h : s.views) line += " | " + linkText(h);
  return line;
}

}  // namespace cellguard::live
