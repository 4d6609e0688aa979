#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "app/sim/renderer.hpp"
#include "config/cell_config.hpp"
#include "geometry/camera.hpp"
#include "geometry/grid.hpp"
#include "geometry/mask.hpp"
#include "geometry/robot_body.hpp"
#include "geometry/zones.hpp"

namespace cellguard::sim {

/// What really happened in one frame, from the exact scene geometry (never from rendered depth).
struct FrameTruth {
  std::uint64_t frame = 0;
  double timestamp = 0.0;  ///< [s], the frame's capture time
  bool person_present = false;
  /// The person's body above the table top, projected to the table, overlaps Z_d ∪ Z_r of the
  /// robot's true pose by at least the detection capability.
  bool person_in_danger = false;
  int danger_overlap_cells = 0;  ///< cells of the person mask inside Z_d ∪ Z_r
  /// Horizontal distance between the person's body and the robot body with its object [m];
  /// +infinity without a person; 0 when the footprints touch.
  double min_distance_xy_m = 0.0;
  /// 3-D distance between the person's capsules and the robot's capsules and carried object [m];
  /// +infinity without a person; 0 when they touch or overlap.
  double min_distance_m = 0.0;
  /// The person touches the robot (min_distance_m = 0) while the robot moves (robot_moving).
  bool contact = false;
  int person_visible_cells = 0;  ///< grid cells where the person is the first surface seen
  bool robot_moving = false;
  std::string carried_object;  ///< what the robot holds
  /// Button under each hand (index 0 left, 1 right), empty when none: the hand's centre lies
  /// within the button's radius and between its min and max height above the table, and the
  /// person's surface seen by the camera lies in that height band over at least min_coverage of
  /// the button's cells (buttonCoverage).
  std::array<std::string, 2> hand_buttons;
  std::string buttons_pressed;  ///< "left:GO;right:ENABLE": hand_buttons as text
  std::string fault;            ///< active faults joined by '+', empty when none
  /// The footprint on the workspace grid of the person's body above the table top (the part of
  /// the body the ceiling camera can see as a height above the table's surface).
  geometry::Mask person_mask;
  geometry::Mask objects_mask;  ///< footprints of movable objects lying still (not held)
};

/// Cells whose centres lie within the horizontal projection of the part of a capsule at or above
/// height `min_z` [m] (the whole capsule, a 2-D stadium, for min_z = -infinity): the vertical
/// half-line up from (cell centre, min_z) comes within the capsule's radius of its segment.
void rasteriseCapsulesXY(const geometry::WorkspaceGrid& grid,
                         const std::vector<geometry::Capsule>& capsules, geometry::Mask& mask,
                         double min_z = -std::numeric_limits<double>::infinity());
/// Cells whose centres lie inside a box's horizontal footprint.
void rasteriseBoxXY(const geometry::WorkspaceGrid& grid, const geometry::OrientedBox& box,
                    geometry::Mask& mask);
/// Horizontal distance [m] between any capsule and the robot body (capsules and object box);
/// 0 when footprints overlap, +infinity for no capsules.
double distanceXY(const std::vector<geometry::Capsule>& person, const geometry::RobotBody& robot);
/// 3-D distance [m] between any capsule and the robot body (capsules and object box); 0 when they
/// touch or overlap, +infinity for no capsules or an empty body.
double distance3D(const std::vector<geometry::Capsule>& person, const geometry::RobotBody& robot);
/// Sets in `seen` (a mask of `grid`) the cells where a pixel's first hit belongs to one of `ids`
/// (ids[k] true), from an exact render of `camera`; calls for several cameras give the cells
/// seen by any of them.
void markVisibleCells(const geometry::WorkspaceGrid& grid, const geometry::PinholeCamera& camera,
                      const RenderImage& image, const std::vector<bool>& ids, geometry::Mask& seen);
/// Cells where a pixel's first hit belongs to one of `ids` (ids[k] true), from an exact render.
int visibleCells(const geometry::WorkspaceGrid& grid, const geometry::PinholeCamera& camera,
                 const RenderImage& image, const std::vector<bool>& ids);

/// z of the first capsule surface on the segment from `from` to `to`, or -infinity when the
/// segment misses them all.
double firstHitZ(const std::vector<geometry::Capsule>& capsules, const Eigen::Vector3d& from,
                 const Eigen::Vector3d& to);

/// Share of a button's grid cells (centres within its radius) where the first capsule surface
/// on the ray from the camera centre `camera` to the cell centre on the table lies between
/// min_height and max_height above the table: what the ceiling camera sees pressing it.
double buttonCoverage(const geometry::WorkspaceGrid& grid, const perception::ButtonConfig& button,
                      double table_z, const Eigen::Vector3d& camera,
                      const std::vector<geometry::Capsule>& capsules);

/// Button truth: fills hand_buttons and buttons_pressed from the hand centres and the person's
/// capsules (see FrameTruth::hand_buttons).
void buttonTruth(const geometry::WorkspaceGrid& grid,
                 const std::vector<config::NamedButton>& buttons, double table_z,
                 const Eigen::Vector3d& camera, const std::array<Eigen::Vector3d, 2>& hands,
                 const std::vector<geometry::Capsule>& capsules, FrameTruth& truth);

/// Danger-zone truth: fills person_mask (the body above `table_z` [m]), danger_overlap_cells and
/// person_in_danger. `capability_cells` is the smallest overlap that counts. Body parts below
/// the table top (legs under its edge) never count: the monitor sees heights above the surface.
void dangerTruth(const geometry::WorkspaceGrid& grid, const geometry::Zones& zones,
                 const std::vector<geometry::Capsule>& person, int capability_cells, double table_z,
                 FrameTruth& truth);

}  // namespace cellguard::sim
