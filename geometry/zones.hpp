#pragma once

#include "geometry/grid.hpp"
#include "geometry/mask.hpp"
#include "geometry/robot_body.hpp"
#include "geometry/zone_config.hpp"

namespace cellguard::geometry {

/// The three zone masks on the workspace grid; they partition it.
struct Zones {
  Mask robot;   ///< Z_r = M_r(ω) ∪ M_obj(ω)
  Mask danger;  ///< Z_d = M_r(ω+Δω) ∪ M_obj(ω+Δω) \ Z_r
  Mask human;   ///< Z_h = grid \ (Z_r ∪ Z_d)
  /// Holds every cell of Z_r and Z_d (every cell outside it is in Z_h), so that per-cell work on
  /// the robot's zones can skip the rest of the grid. Not always the smallest such box.
  CellBox bounds;
};

/// M_r(margin): the convex hull of the disks of radius (capsule radius + margin) around the
/// robot's projected control points (the capsule end points), rendered on the grid.
Mask robotMask(const WorkspaceGrid& grid, const RobotBody& body, double margin, int segments = 32);
/// M_obj(margin): the convex hull of disks of radius margin around the carried object's projected
/// corners; empty without an object.
Mask objectMask(const WorkspaceGrid& grid, const RobotBody& body, double margin, int segments = 32);
/// Z_r, Z_d, Z_h for a body. Throws std::invalid_argument when config is out of its documented
/// bounds (margins > 0, disk_segments >= 8).
Zones computeZones(const WorkspaceGrid& grid, const RobotBody& body, const ZoneConfig& config);
/// The same, into `zones`, reusing its masks' storage when they already have the grid's size
/// (no allocation of the masks from frame to frame). Throws like the above.
void computeZones(const WorkspaceGrid& grid, const RobotBody& body, const ZoneConfig& config,
                  Zones& zones);

}  // namespace cellguard::geometry
