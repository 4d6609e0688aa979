#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/grid_config.hpp"

namespace cellguard::ui {

/// What the registration markers need to know of a calibrated projector.
struct ProjectorImage {
  int width = 0;   ///< [px]
  int height = 0;  ///< [px]
  /// Robot (x, y) on the table plane -> projector pixels (homogeneous; a table point is in
  /// front of the projector when the third component of H (x, y, 1) is positive).
  Eigen::Matrix3d H_projector_table = Eigen::Matrix3d::Identity();
};

/// Where the registration markers go (docs/operator-ui.md, "Registering the AR view").
struct MarkerOptions {
  /// With a projector: the marker pixels lie this share of the image's width and height in from
  /// its corners. 0.2 rather than less: at 0.15 the engine cell's nominal projector (it lights
  /// 3.7 x 2.1 m of table plane) would put two of them beyond the 2.4 m table's ends.
  double inset = 0.2;
  double grid_margin = 0.05;  ///< [m] every marker at least this far inside the grid's edges
  /// [m] Without a projector: half the side of the square around the robot base.
  double around_robot = 0.4;
  double min_spacing = 0.2;  ///< [m] markers closer than this to each other are refused
};

/// The four points [m, robot frame] that the user touches to register the AR view (the
/// headset-to-robot transform), numbered 1..4 in this order; all on the table plane
/// (z = table_height) and at least grid_margin inside the workspace grid.
///
/// With `projector` (the projector shows them): the table points under the projector pixels
/// (inset·W, inset·H), ((1-inset)·W, inset·H), ((1-inset)·W, (1-inset)·H), (inset·W, (1-inset)·H)
/// (image top-left, top-right, bottom-right, bottom-left), through the inverse of the table
/// homography. A corner whose table point lies outside the grid (less the margin) or behind
/// the projector is moved along the image diagonal towards the image centre, in steps of 0.5 %
/// of the image, until it lies inside; so every marker lies inside the image.
///
/// Without a projector: the corners of a square of side 2·around_robot centred on the robot
/// base (robot x, y = 0), in the order (-,-), (+,-), (+,+), (-,+) (counter-clockwise seen from
/// above), each clamped into the grid less the margin.
///
/// Pure and deterministic: the projector view and the web views that compute them from the
/// same inputs agree. Throws std::invalid_argument (a configuration error, at start-up) when
/// the projector lights no part of the grid or two markers would lie closer than min_spacing.
std::vector<Eigen::Vector3d> registrationMarkers(const geometry::GridConfig& grid,
                                                 double table_height,
                                                 const ProjectorImage* projector = nullptr,
                                                 const MarkerOptions& options = {});

}  // namespace cellguard::ui
