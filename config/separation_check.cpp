#include "config/separation_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "config/config_error.hpp"

namespace cellguard::config {

namespace {

std::string fileOf(const CellConfig& cell) {
  return cell.source.empty() ? cell.name : cell.source.string();
}

std::string fixed(double v, int digits = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace

perception::SeparationReport separationReport(const CellConfig& cell) {
  perception::SeparationInputs in;
  in.robot = cell.robot;
  in.detection = cell.detection;
  in.cell_size = cell.workspace.grid.cell_size;
  in.frame_period = 0.0;
  for (const auto& cam : cell.cameras)
    in.frame_period = std::max(in.frame_period, 1.0 / cam.rate_hz);
  in.robot_margin = cell.zones.robot_margin;
  in.danger_margin = cell.zones.danger_margin;
  try {
    return perception::requiredSeparation(cell.separation, in);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(fileOf(cell), "separation.robot_stop_time", e.what());
  }
}

void requireSizedZone(const CellConfig& cell, bool allow_undersized) {
  const perception::SeparationReport r = separationReport(cell);
  if (r.sufficient || allow_undersized) return;
  throw ConfigError(
      fileOf(cell), "zones.danger_margin",
      perception::undersizedMessage(r, cell.zones.robot_margin, cell.zones.danger_margin) +
          "; widen the margin, state faster timing or stopping limits the robot "
          "enforces, or run with --allow-undersized (docs/separation.md)");
}

std::string separationText(const CellConfig& cell, const perception::SeparationReport& r) {
  std::ostringstream o;
  o << "# separation (docs/separation.md): S = K·T + C + S_s + v_r·T_r + Z\n";
  for (const perception::SeparationTerm& t : r.terms) {
    std::string name = t.name;
    // Pad to 40 characters, not bytes: the names hold UTF-8 symbols (·, ω).
    const auto chars = static_cast<size_t>(std::count_if(name.begin(), name.end(), [](char ch) {
      return (static_cast<unsigned char>(ch) & 0xC0) != 0x80;
    }));
    if (chars < 40) name.append(40 - chars, ' ');
    o << "#   " << name << " " << fixed(t.value, 3) << " " << t.unit << "   [" << t.source << "]\n";
  }
  o << "#   ω + Δω = zones.robot_margin " << fixed(cell.zones.robot_margin)
    << " + zones.danger_margin " << fixed(cell.zones.danger_margin) << " = "
    << fixed(r.configured, 3) << " m against S " << fixed(r.required, 3) << " m: ";
  if (r.sufficient) {
    o << "sufficient (" << fixed(r.configured - r.required, 3) << " m to spare)\n";
  } else {
    o << "UNDERSIZED, zones.danger_margin: "
      << perception::undersizedMessage(r, cell.zones.robot_margin, cell.zones.danger_margin)
      << "\n";
  }
  const geometry::Reach reach = geometry::horizontalReach(cell.robot, cell.objects);
  o << "# reachable zone: reach " << fixed(reach.total, 3) << " m (flange " << fixed(reach.arm, 3)
    << " m of " << fixed(reach.arm_full, 3) << " m + gripper/object "
    << fixed(reach.beyond_flange, 3) << " m) + ω + Δω = radius "
    << fixed(reachableZoneRadius(cell), 3) << " m around the base, inside the workspace grid\n";
  return o.str();
}

double reachableZoneRadius(const CellConfig& cell) {
  const geometry::Reach reach = geometry::horizontalReach(cell.robot, cell.objects);
  return reach.total + cell.zones.robot_margin + cell.zones.danger_margin;
}

void requireGridHoldsReach(const CellConfig& cell, const std::string& file) {
  const geometry::Reach reach = geometry::horizontalReach(cell.robot, cell.objects);
  const double radius = reach.total + cell.zones.robot_margin + cell.zones.danger_margin;
  const geometry::GridConfig& g = cell.workspace.grid;
  const std::string side = geometry::diskOutsideGrid(g, radius);
  if (side.empty()) return;
  const int cells = static_cast<int>(std::ceil(2.0 * radius / g.cell_size - 1e-9));
  std::ostringstream m;
  m << "the grid spans x in [" << fixed(g.origin_x) << ", "
    << fixed(g.origin_x + g.width * g.cell_size) << "] m, y in [" << fixed(g.origin_y) << ", "
    << fixed(g.origin_y + g.height * g.cell_size)
    << "] m, but the robot's reachable zone is a disk "
    << "of radius " << fixed(radius, 3) << " m around the base (reach " << fixed(reach.total, 3)
    << " m = flange " << fixed(reach.arm, 3) << " m"
    << (cell.robot.max_reach > 0 ? " (robot.max_reach)" : " (full reach; robot.max_reach = 0)")
    << " + gripper/object " << fixed(reach.beyond_flange, 3) << " m, then ω "
    << fixed(cell.zones.robot_margin) << " + Δω " << fixed(cell.zones.danger_margin)
    << " m): use origin [" << fixed(-radius, 3) << ", " << fixed(-radius, 3)
    << "] with width and height >= " << cells
    << " cells, or state the reach the controller enforces in robot.max_reach";
  throw ConfigError(file, "workspace." + side, m.str());
}

}  // namespace cellguard::config
