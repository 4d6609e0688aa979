#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "geometry/coverage.hpp"
#include "geometry/grid.hpp"
#include "geometry/mask.hpp"

namespace cellguard::app::coverage {

/// What the coverage PNG shows besides the coverage classes.
struct CoverageOverlay {
  geometry::Mask robot_zones;  ///< Z_r ∪ Z_d at the rest pose: its outline is drawn
  geometry::Mask table;        ///< the table's cells: its outline is drawn
  std::vector<std::string> camera_names;
};

/// Scale of the map: 1 pixel per cell, 2 when the grid is smaller than 300 cells on both sides.
int coverageScale(const geometry::WorkspaceGrid& grid);

/// Writes the coverage map as a PNG: a top view of the grid (+x to the right, +y up), one colour
/// per class (seen by every camera; seen by camera k only, one colour each for up to two
/// cameras, one for "some" beyond; robot-shadowed in the fused view at some pose; never seen),
/// the outlines of the table and of the danger zone at rest, and a legend on the right.
/// Returns false when OpenCV cannot write the file.
bool writeCoverageImage(const std::filesystem::path& path, const geometry::WorkspaceGrid& grid,
                        const geometry::CoverageResult& result, const CoverageOverlay& overlay);

}  // namespace cellguard::app::coverage
