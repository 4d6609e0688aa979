#include "perception/separation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "geometry/ur_stopping.hpp"

namespace cellguard::perception {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFineLimit = 0.040;  // [m] d up to 40 mm: C = 8 (d − 14 mm)

std::string fixed(double v, int digits = 3) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

struct Stopping {
  double time = 0.0;
  double distance = 0.0;
  std::string time_source;
  std::string distance_source;
};

Stopping stoppingOf(const SeparationConfig& c, const geometry::RobotConfig& robot) {
  Stopping s{c.robot_stop_time, c.robot_stop_distance, "separation.robot_stop_time",
             "separation.robot_stop_distance"};
  if (s.time > 0.0 && s.distance > 0.0) return s;
  const auto model = geometry::parseUrModel(robot.model);
  const auto table = model ? geometry::urSafeguardStop(*model, c.max_tool_speed)
                           : std::optional<geometry::UrStopping>{};
  if (!table) {
    throw std::invalid_argument(
        "robot.model " + robot.model +
        " has no published stopping figures: state separation.robot_stop_time and "
        "separation.robot_stop_distance (the controller's stopping time and distance limits "
        "plus their tolerance)");
  }
  const std::string src = table->source + (table->verified ? "" : " [unverified]");
  if (s.time <= 0.0) {
    s.time = table->stop_time;
    s.time_source = src;
  }
  if (s.distance <= 0.0) {
    s.distance = table->stop_distance;
    s.distance_source = src + ", at separation.max_tool_speed";
  }
  return s;
}

void addTerm(SeparationReport& r, std::string name, double value, std::string unit,
             std::string source) {
  r.terms.push_back({std::move(name), value, std::move(unit), std::move(source)});
}

}  // namespace

double detectionCapability(const ChangeDetectionConfig& detection, double cell_size) {
  const double squares = std::round(detection.min_change_width / cell_size);
  const double width = squares > 1.0 ? squares * cell_size : 0.0;
  const double disk = std::sqrt(4.0 * std::max(detection.min_cluster_size, 1) / kPi) * cell_size;
  return std::max({detection.change_threshold, width, disk});
}

double intrusionDistance(double d) {
  if (d > kFineLimit) return 0.850;
  return std::max(0.0, 8.0 * (d - 0.014));
}

double iso13855Distance(double total_time, double intrusion, bool coarse, double floor_speed,
                        double& k_used) {
  if (!coarse) {
    k_used = std::max(2.0, floor_speed);
    const double s = std::max(0.1, k_used * total_time + intrusion);
    if (s <= 0.5) return s;
  }
  k_used = std::max(1.6, floor_speed);
  return std::max(0.5, k_used * total_time + intrusion);
}

SeparationReport requiredSeparation(const SeparationConfig& c, const SeparationInputs& in) {
  SeparationReport r;
  r.detection_capability = detectionCapability(in.detection, in.cell_size);
  r.reaction_time = c.camera_latency + in.frame_period + c.processing + c.link_latency;
  const Stopping stop = stoppingOf(c, in.robot);
  r.stop_time = stop.time;
  r.total_time = r.reaction_time + r.stop_time;
  r.intrusion = intrusionDistance(r.detection_capability);
  const bool coarse = r.detection_capability > kFineLimit;
  const double iso =
      iso13855Distance(r.total_time, r.intrusion, coarse, c.approach_speed, r.approach_speed);
  r.stop_distance = stop.distance;
  const double travel = c.max_tool_speed * r.reaction_time;
  r.required = iso + r.stop_distance + travel + c.position_uncertainty;
  r.configured = in.robot_margin + in.danger_margin;
  r.sufficient = r.configured >= r.required - 1e-9;

  addTerm(r, "camera latency", c.camera_latency, "s", "separation.camera_latency");
  addTerm(r, "frame period", in.frame_period, "s", "1 / cameras[].rate_hz (slowest camera)");
  addTerm(r, "processing", c.processing, "s", "separation.processing");
  addTerm(r, "link latency", c.link_latency, "s", "separation.link_latency");
  addTerm(r, "T_r (reaction time)", r.reaction_time, "s", "sum of the four above");
  addTerm(r, "T_s (robot stopping time)", r.stop_time, "s", stop.time_source);
  addTerm(r, "T = T_r + T_s", r.total_time, "s", "ISO 13855 overall stopping time");
  addTerm(r, "d (detection capability)", r.detection_capability * 1000.0, "mm",
          "max(zones.change_threshold, zones.min_change_width, disk of zones.min_cluster_size)");
  addTerm(r, "K (approach speed)", r.approach_speed, "m/s",
          coarse ? "ISO 13855: d > 40 mm uses 1.6; floor separation.approach_speed"
                 : "ISO 13855: 2.0, or 1.6 if K·T + C > 0.5 m; floor separation.approach_speed");
  addTerm(r, "K·T + C (ISO 13855, floor applied)", iso, "m",
          "K·T = " + fixed(r.approach_speed * r.total_time) + " m, C = " + fixed(r.intrusion) +
              (coarse ? " m (850 mm for d > 40 mm)" : " m = 8 (d − 14 mm)"));
  addTerm(r, "S_s (robot stopping distance)", r.stop_distance, "m", stop.distance_source);
  addTerm(r, "v_r·T_r (robot travel while reacting)", travel, "m",
          "separation.max_tool_speed × T_r");
  addTerm(r, "Z (position uncertainty)", c.position_uncertainty, "m",
          "separation.position_uncertainty");
  addTerm(r, "S (required separation)", r.required, "m", "sum of the m terms above");
  return r;
}

std::string undersizedMessage(const SeparationReport& r, double robot_margin,
                              double danger_margin) {
  if (r.sufficient) return "";
  std::ostringstream m;
  m << fixed(danger_margin, 2) << " m (+ zones.robot_margin " << fixed(robot_margin, 2)
    << " m) leaves " << fixed(r.configured, 2) << " m of the required " << fixed(r.required, 2)
    << " m (";
  bool first = true;
  for (const SeparationTerm& t : r.terms) {
    if (t.unit != "m" || t.name.rfind("S (", 0) == 0) continue;
    m << (first ? "" : " + ") << t.name.substr(0, t.name.find(" (")) << " " << fixed(t.value, 2);
    first = false;
  }
  m << "; T = " << fixed(r.total_time, 3) << " s): short by " << fixed(r.required - r.configured, 2)
    << " m";
  return m.str();
}

double maxSeparationSpeed(const SpeedSeparationInput& in) {
  const double a = in.deceleration;
  const double aT = a * in.reaction_time;
  const double vh = in.human_speed;
  const double radicand =
      vh * vh + aT * aT - 2.0 * a * (in.intrusion + in.uncertainty) + 2.0 * a * in.distance;
  if (radicand <= 0.0) return 0.0;
  return std::max(0.0, std::sqrt(radicand) - (aT + vh));
}

bool separationLost(const SpeedSeparationInput& in) {
  return in.distance < in.human_speed * in.reaction_time + in.intrusion + in.uncertainty;
}

double allowedSpeedFraction(const SpeedSeparationInput& in) {
  if (separationLost(in)) return 0.0;
  const double v_max = maxSeparationSpeed(in);
  constexpr double kStill = 1e-6;  // [m/s]
  if (in.robot_speed <= kStill) return 1.0;
  return std::clamp(v_max / in.robot_speed, 0.0, 1.0);
}

}  // namespace cellguard::perception
