#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "geometry/grid_config.hpp"

namespace cellguard::geometry {

/// Empty string when usable, else the reason (non-finite origin or cell size, non-positive cell
/// size or dimensions, more than 100 million cells).
std::string validate(const GridConfig& config);

/// Integer cell coordinates: ix along x, iy along y.
struct Cell {
  int ix = 0;
  int iy = 0;
  bool operator==(const Cell& o) const { return ix == o.ix && iy == o.iy; }
};

/// World <-> cell mapping for the workspace grid. Cell (ix, iy) covers
/// [origin_x + ix*s, origin_x + (ix+1)*s) x [origin_y + iy*s, origin_y + (iy+1)*s).
/// Cells are stored row-major: index = iy * width + ix.
class WorkspaceGrid {
 public:
  /// Throws std::invalid_argument when validate(config) reports a problem.
  explicit WorkspaceGrid(const GridConfig& config);

  const GridConfig& config() const { return config_; }
  int width() const { return config_.width; }
  int height() const { return config_.height; }
  int size() const { return config_.width * config_.height; }
  double cellSize() const { return config_.cell_size; }

  /// Cell containing the point (x, y) [m], or nullopt outside the grid.
  std::optional<Cell> cellOf(double x, double y) const;
  /// Continuous cell coordinates of (x, y): cell (ix, iy) spans [ix, ix+1) x [iy, iy+1).
  Eigen::Vector2d toGrid(double x, double y) const;
  /// World (x, y) of a cell's centre [m].
  Eigen::Vector2d center(Cell c) const;
  bool contains(Cell c) const {
    return c.ix >= 0 && c.iy >= 0 && c.ix < config_.width && c.iy < config_.height;
  }
  int index(Cell c) const { return c.iy * config_.width + c.ix; }
  Cell cellAt(int index) const { return {index % config_.width, index / config_.width}; }

 private:
  GridConfig config_;
};

}  // namespace cellguard::geometry
