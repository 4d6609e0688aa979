#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/mask.hpp"

namespace cellguard::geometry {

/// Convex hull of 2-D points (Andrew's monotone chain), counter-clockwise, without repeated or
/// collinear points. Fewer than 3 distinct points give those points; all-collinear points give
/// the two end points. Non-finite points are ignored.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

/// Convex hull of disks of the given radii (same length as centers), as a polygon that contains
/// every disk: each disk is approximated by a circumscribed regular polygon of `segments` sides
/// (at least 3). Negative radii count as 0. Throws std::invalid_argument when the sizes differ.
std::vector<Eigen::Vector2d> convexHullOfDisks(const std::vector<Eigen::Vector2d>& centers,
                                               const std::vector<double>& radii, int segments = 32);

/// Sets every cell of `mask` whose centre lies inside the convex polygon (in continuous cell
/// coordinates, so cell (x, y) has its centre at (x + 0.5, y + 0.5)). Cells outside the mask are
/// clipped. Degenerate polygons (< 3 points) and polygons with non-finite vertices set nothing.
/// Cells on the boundary are set. A non-convex polygon fills each row between its outermost
/// boundary crossings.
void fillConvexPolygon(const std::vector<Eigen::Vector2d>& polygon, Mask& mask);

/// The rows [first, last] of a mask `height` rows high whose centres (row + 0.5) lie within the
/// polygon's y extent (cell coordinates). False when there is none, or the polygon has fewer
/// than 3 points or a non-finite vertex: fillConvexPolygon sets nothing then.
bool polygonRows(const std::vector<Eigen::Vector2d>& polygon, int height, int& first, int& last);

/// Widens [lo, hi] to take in where the edge a-b meets the horizontal line at `y` (both end
/// points' x for a horizontal edge on the line); leaves them alone when the edge does not reach
/// `y`. The x is interpolated from the edge's lower end, so an edge gives the same x whichever
/// way it runs. fillConvexPolygon's row spans are made of these.
void widenByEdge(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double y, double& lo,
                 double& hi);

}  // namespace cellguard::geometry
