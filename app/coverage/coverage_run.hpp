#pragma once

#include <array>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "config/cell_config.hpp"

namespace cellguard::app::coverage {

/// What `cellguard config CELL --coverage OUT.png [--scenario FILE] [--table ...]` asks for.
struct CoverageRequest {
  std::filesystem::path out_png;   ///< the map to write; its folder must exist
  std::filesystem::path scenario;  ///< robot program and table; empty: defaultPoses()
  /// Table top x_min, x_max, y_min, y_max [m]; overrides the scenario's `table:`.
  std::optional<std::array<double, 4>> table;
};

/// Checks what can be checked before computing: OUT ends in .png and its folder exists, the
/// scenario file exists, a given table is finite and not empty. Throws config::ConfigError
/// naming the path and the flag.
void checkCoverageRequest(const CoverageRequest& request);

/// Computes the coverage of the cell's cameras over the workspace grid (geometry::
/// computeCoverage on the table plane at workspace.table_height) at the poses of the request,
/// prints the poses used and the shares of the workspace's, the table's and the danger zone's
/// (at rest) cells per class and camera to `out`, and writes the PNG. Throws
/// config::ConfigError for a bad scenario or a PNG that cannot be written.
void runCoverage(const config::CellConfig& cell, const CoverageRequest& request, std::ostream& out);

}  // namespace cellguard::app::coverage
