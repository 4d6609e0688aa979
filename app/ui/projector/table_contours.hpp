#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "geometry/grid_config.hpp"

namespace cellguard::ui::projector {

/// A piece of a contour on the table: robot (x, y) [m].
struct Segment {
  Eigen::Vector2d a, b;
};

/// The curve around the cells marked non-zero in `mask` (row-major over `grid`, as UiFrame's
/// masks) at `offset` >= 0 [m] outside the union of their squares: every point lies at a
/// distance of `offset` from the marked squares: exactly along straight sides; around convex
/// corners the chords of the marching squares cut the arc by up to interpolationSlack().
/// Marching squares over the distance field (exact near the level: the nearest marked square
/// of each cell centre), one segment per crossed square;
/// the curve closes also where the marked cells touch the grid's edge. Empty when no cell is
/// marked or the mask does not match the grid.
/// [m] How far inside the true offset curve offsetContour() may cut at convex corners:
/// c^2 / (8 offset) for cells of c (0.6 mm for 1 cm cells at 2 cm), at most c / 4.
inline double interpolationSlack(const geometry::GridConfig& grid, double offset) {
  const double c = grid.cell_size;
  return offset > 0 ? std::min(c / 4, c * c / (8 * offset)) : c / 4;
}

std::vector<Segment> offsetContour(const std::vector<std::uint8_t>& mask,
                                   const geometry::GridConfig& grid, double offset);

}  // namespace cellguard::ui::projector
