#pragma once

#include <string>

#include "config/cell_config.hpp"
#include "geometry/reach.hpp"
#include "perception/separation.hpp"

namespace cellguard::config {

/// The separation a cell's danger zone must give (perception::requiredSeparation) from its
/// `separation:` section, robot, zones and slowest camera. Throws ConfigError naming
/// separation.robot_stop_time when the robot has no stopping table and the cell states none.
perception::SeparationReport separationReport(const CellConfig& cell);

/// The zone is sized, not guessed: throws ConfigError(cell file,
/// "zones.danger_margin", what ω + Δω leave of S and the shortfall) when the zone is smaller
/// than the required separation, unless `allow_undersized` (the user's knowing override, the
/// commands' --allow-undersized). Every command that runs a monitor on a cell calls this.
void requireSizedZone(const CellConfig& cell, bool allow_undersized);

/// The report as '#'-comment lines (so the printout stays valid YAML): each term with its value,
/// unit and source, then S beside ω + Δω and "sufficient" or the shortfall.
std::string separationText(const CellConfig& cell, const perception::SeparationReport& report);

/// The reachable zone: how far the robot reaches (geometry::horizontalReach) plus ω + Δω,
/// as a radius around the base axis [m].
double reachableZoneRadius(const CellConfig& cell);

/// Throws ConfigError naming workspace.origin, workspace.width or workspace.height, with the
/// numbers, when the grid does not hold the disk of reachableZoneRadius() around the base.
/// Loading a cell runs it.
void requireGridHoldsReach(const CellConfig& cell, const std::string& file);

}  // namespace cellguard::config
