#pragma once

// The workspace grid's configuration, plain data (cellguard_config_types): geometry/grid.hpp
// holds the grid built from it.

namespace cellguard::geometry {

/// The workspace raster over the table, in the robot base frame (x, y; z is height).
struct GridConfig {
  double origin_x = -0.8;   ///< x of the grid's min corner (cell (0,0)'s outer corner) [m]
  double origin_y = -0.8;   ///< y of the grid's min corner [m]
  double cell_size = 0.01;  ///< edge length of a square cell [m]
  int width = 160;          ///< cells along x
  int height = 160;         ///< cells along y
};

}  // namespace cellguard::geometry
