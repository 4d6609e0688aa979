#include "app/coverage/coverage_run.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "app/coverage/coverage_image.hpp"
#include "app/coverage/coverage_poses.hpp"
#include "config/config_error.hpp"
#include "config/scenario.hpp"
#include "geometry/coverage.hpp"
#include "geometry/zones.hpp"

namespace cellguard::app::coverage {
namespace {

struct TableRect {
  std::array<double, 4> bounds{};  // x_min, x_max, y_min, y_max [m]
  std::string source;
};

TableRect tableOf(const config::TableConfig& t, const std::string& source) {
  return {{t.center[0] - t.size[0] / 2, t.center[0] + t.size[0] / 2, t.center[1] - t.size[1] / 2,
           t.center[1] + t.size[1] / 2},
          source};
}

geometry::Mask tableMask(const geometry::WorkspaceGrid& grid, const TableRect& t) {
  geometry::Mask m(grid.width(), grid.height());
  for (int i = 0; i < grid.size(); ++i) {
    const Eigen::Vector2d c = grid.center(grid.cellAt(i));
    const auto& b = t.bounds;
    if (c.x() >= b[0] && c.x() <= b[1] && c.y() >= b[2] && c.y() <= b[3]) m.setAt(i);
  }
  return m;
}

std::string percent(double share) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << 100.0 * share << " %";
  return out.str();
}

std::string sharesLine(const std::string& region, const geometry::CoverageShares& s,
                       const config::CellConfig& cell) {
  std::ostringstream out;
  out << "coverage of " << region << " (" << s.cells << " cells): ";
  for (size_t k = 0; k < s.seen.size(); ++k) {
    out << cell.cameras[k].name << " sees " << percent(s.seen[k]) << ", ";
  }
  out << "fused: " << percent(s.seen_any);
  if (s.seen.size() > 1) out << ", all cameras: " << percent(s.seen_all);
  out << "; robot-shadowed at some pose: ";
  for (size_t k = 0; k < s.shadowed.size(); ++k) {
    out << (k ? ", " : "") << percent(s.shadowed[k]) << " (" << cell.cameras[k].name << " alone)";
  }
  out << " -> " << percent(s.fused_shadowed) << " (fused); never seen: " << percent(s.never_seen)
      << "\n";
  return out.str();
}

void printSetup(const config::CellConfig& cell, const CoveragePoses& poses, const TableRect& table,
                std::ostream& out) {
  out << std::fixed << std::setprecision(2);
  out << "coverage: poses: " << poses.description << "\n";
  out << "coverage: table x in [" << table.bounds[0] << ", " << table.bounds[1] << "], y in ["
      << table.bounds[2] << ", " << table.bounds[3] << "] m (" << table.source
      << "); every cell's surface is the table plane z = " << cell.workspace.table_height << " m\n";
  for (const auto& c : cell.cameras) {
    const Eigen::Vector3d p = c.T_robot_camera.translation();
    out << "coverage: camera " << c.name << " at (" << p.x() << ", " << p.y() << ", " << p.z()
        << ") m, range " << c.min_range << "-" << c.max_range << " m\n";
  }
  out << std::defaultfloat << std::setprecision(6);
}

}  // namespace

void checkCoverageRequest(const CoverageRequest& r) {
  namespace fs = std::filesystem;
  const std::string out = r.out_png.string();
  if (r.out_png.extension() != ".png") {
    throw config::ConfigError(out, "--coverage", "the map is written as PNG: give a .png file");
  }
  const fs::path dir = r.out_png.parent_path();
  if (!dir.empty() && !fs::is_directory(dir)) {
    throw config::ConfigError(out, "--coverage", "folder " + dir.string() + " does not exist");
  }
  if (!r.scenario.empty() && !fs::is_regular_file(r.scenario)) {
    throw config::ConfigError(r.scenario.string(), "--scenario", "no such file");
  }
  if (r.table) {
    const auto& b = *r.table;
    for (double v : b) {
      if (!std::isfinite(v)) throw config::ConfigError("--table", "", "values must be finite");
    }
    if (!(b[0] < b[1] && b[2] < b[3])) {
      throw config::ConfigError("--table", "", "give x_min < x_max and y_min < y_max");
    }
  }
}

void runCoverage(const config::CellConfig& cell, const CoverageRequest& request,
                 std::ostream& out) {
  const geometry::WorkspaceGrid grid(cell.workspace.grid);
  const geometry::RobotModel robot(cell.robot);
  CoveragePoses poses;
  TableRect table = tableOf(config::TableConfig{}, "the scenarios' default table");
  if (!request.scenario.empty()) {
    const config::ScenarioConfig scenario = config::loadScenario(request.scenario);
    poses = scenarioPoses(scenario, robot);
    table = tableOf(scenario.table, "table: of " + request.scenario.string());
  } else {
    poses = defaultPoses();
  }
  if (request.table) table = {*request.table, "--table"};
  printSetup(cell, poses, table, out);

  const double z = cell.workspace.table_height;
  const geometry::CoverageResult result =
      geometry::computeCoverage(grid, cell.cameras, bodiesOf(poses, robot, cell), z);
  const geometry::Zones rest = geometry::computeZones(grid, robot.bodyAt(poses.rest), cell.zones);
  const geometry::Mask table_cells = tableMask(grid, table);
  out << sharesLine(
             "the workspace",
             geometry::coverageShares(result, geometry::Mask(grid.width(), grid.height(), true)),
             cell)
      << sharesLine("the table", geometry::coverageShares(result, table_cells), cell)
      << sharesLine("Z_d at rest", geometry::coverageShares(result, rest.danger), cell);

  CoverageOverlay overlay{rest.robot | rest.danger, table_cells, {}};
  for (const auto& c : cell.cameras) overlay.camera_names.push_back(c.name);
  if (!writeCoverageImage(request.out_png, grid, result, overlay)) {
    throw config::ConfigError(request.out_png.string(), "--coverage", "cannot write the PNG");
  }
  out << "coverage: wrote " << request.out_png.string() << " (" << grid.width() << " x "
      << grid.height() << " cells, " << coverageScale(grid) << " px per cell)\n";
}

}  // namespace cellguard::app::coverage
