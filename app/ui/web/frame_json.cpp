#include "app/ui/web/frame_json.hpp"

#include <algorithm>
#include <cmath>

namespace cellguard::ui::web {

std::vector<std::uint32_t> runLengths(const std::vector<std::uint8_t>& mask) {
  std::vector<std::uint32_t> runs;
  bool value = false;
  std::uint32_t run = 0;
  for (std::uint8_t m : mask) {
    if ((m != 0) != value) {
      runs.push_back(run);
      value = !value;
      run = 0;
    }
    ++run;
  }
  if (run > 0 || runs.empty()) runs.push_back(run);
  return runs;
}

std::vector<std::uint8_t> quantiseHeights(const std::vector<float>& heights, double table_height) {
  std::vector<std::uint8_t> out(heights.size(), 255);
  for (std::size_t i = 0; i < heights.size(); ++i) {
    if (std::isnan(heights[i])) continue;
    const double q = std::round((heights[i] - table_height + kHeightBelow) / kHeightStep);
    out[i] = static_cast<std::uint8_t>(std::clamp(q, 0.0, 254.0));
  }
  return out;
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kChars[(v >> 18) & 63];
    out += kChars[(v >> 12) & 63];
    out += kChars[(v >> 6) & 63];
    out += kChars[v & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned v = (bytes[i] << 16) | (two ? bytes[i + 1] << 8 : 0);
    out += kChars[(v >> 18) & 63];
    out += kChars[(v >> 12) & 63];
    out += two ? kChars[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

nlohmann::json cellMessage(const UiFrame& f) {
  nlohmann::json buttons = nlohmann::json::array();
  for (const ButtonView& b : f.buttons) {
    buttons.push_back({{"name", b.name},
                       {"kind", perception::toString(b.kind)},
                       {"x", b.x},
                       {"y", b.y},
                       {"radius", b.radius}});
  }
  return {{"type", "cell"},
          {"grid",
           {{"origin_x", f.grid.origin_x},
            {"origin_y", f.grid.origin_y},
            {"cell_size", f.grid.cell_size},
            {"width", f.grid.width},
            {"height", f.grid.height}}},
          {"table_height", f.table_height},
          {"buttons", buttons}};
}

nlohmann::json markersJson(const std::vector<Eigen::Vector3d>& markers) {
  nlohmann::json out = nlohmann::json::array();
  for (const Eigen::Vector3d& m : markers)
    out.push_back({{"x", m.x()}, {"y", m.y()}, {"z", m.z()}});
  return out;
}

nlohmann::json healthJson(const live::LinkHealth& h) {
  return {{"name", h.name},       {"connected", h.connected},       {"detail", h.detail},
          {"rate_hz", h.rate_hz}, {"last_message", h.last_message}, {"reconnects", h.reconnects}};
}

nlohmann::json eventJson(const perception::Event& e) {
  return {{"from", perception::toString(e.from)},
          {"to", perception::toString(e.to)},
          {"reason", perception::toString(e.reason)},
          {"frame", e.frame},
          {"time", e.time},
          {"detail", e.detail}};
}

namespace {

nlohmann::json clustersJson(const UiFrame& f) {
  nlohmann::json out = nlohmann::json::array();
  for (const perception::ClusterSummary& c : f.clusters) {
    out.push_back({{"size", c.size},
                   {"in_danger", c.in_danger},
                   {"robot_zone_only", c.robot_zone_only},
                   {"unseen_danger", c.unseen_danger},
                   {"press", c.press},
                   {"still", c.still},
                   {"top", c.top},
                   {"danger_cells", c.danger_cells},
                   {"x", c.centroid_x},
                   {"y", c.centroid_y}});
  }
  return out;
}

nlohmann::json confirmJson(const UiFrame& f) {
  nlohmann::json out = nlohmann::json::array();
  const std::size_t n = static_cast<std::size_t>(f.grid.width) * f.grid.height;
  for (const RegionView& r : f.confirm) {
    std::vector<std::uint8_t> mask(n, 0);
    for (int c : r.cells) {
      if (c >= 0 && static_cast<std::size_t>(c) < n) mask[c] = 1;
    }
    out.push_back({{"cluster", r.cluster}, {"pressed", r.pressed}, {"cells", runLengths(mask)}});
  }
  return out;
}

// A value that may be unknown (negative) as null.
nlohmann::json orNull(double v) { return v < 0 ? nlohmann::json(nullptr) : nlohmann::json(v); }

}  // namespace

nlohmann::json frameMessage(const UiFrame& f) {
  nlohmann::json buttons = nlohmann::json::array();
  for (const ButtonView& b : f.buttons) {
    buttons.push_back({{"look", toString(b.look)}, {"coverage", b.coverage}});
  }
  nlohmann::json links = nlohmann::json::array();
  for (const live::LinkHealth& h : f.links) links.push_back(healthJson(h));
  return {{"type", "frame"},
          {"seq", f.seq},
          {"frame", f.frame},
          {"time", f.time},
          {"state", perception::toString(f.state)},
          {"reasons", f.reasons},
          {"learning", f.learning},
          {"min_distance", orNull(f.min_distance)},
          {"speed_fraction", f.speed_fraction},
          {"latency_ms", orNull(f.latency_ms)},
          {"latency_p50_ms", orNull(f.latency_p50_ms)},
          {"latency_p99_ms", orNull(f.latency_p99_ms)},
          {"fps", f.fps},
          {"masks",
           {{"danger", runLengths(f.danger)},
            {"robot", runLengths(f.robot)},
            {"changes", runLengths(f.changes)},
            {"hidden", runLengths(f.hidden)}}},
          {"heights",
           {{"below", kHeightBelow},
            {"step", kHeightStep},
            {"data", base64(quantiseHeights(f.heights, f.table_height))}}},
          {"clusters", clustersJson(f)},
          {"confirm", confirmJson(f)},
          {"buttons", buttons},
          {"camera", healthJson(f.camera)},
          {"links", links}};
}

}  // namespace cellguard::ui::web
