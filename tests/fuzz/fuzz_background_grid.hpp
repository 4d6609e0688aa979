#pragma once

// The grid of the `.bt` harness and of its seeds (make_seeds.cpp).

#include "geometry/grid.hpp"

namespace cellguard::fuzz {

inline geometry::GridConfig backgroundGrid() {
  geometry::GridConfig g;
  g.origin_x = -0.2;  // [m]
  g.origin_y = -0.2;  // [m]
  g.cell_size = 0.05;
  g.width = 8;
  g.height = 8;
  return g;
}
constexpr double kTableHeight = 0.0;  ///< [m]
constexpr double kMaxHeight = 0.5;    ///< [m]

}  // namespace cellguard::fuzz
