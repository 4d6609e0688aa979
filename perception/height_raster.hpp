#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/camera.hpp"
#include "geometry/grid.hpp"
#include "geometry/mask.hpp"
#include "perception/depth_frame.hpp"
#include "perception/monitor_config.hpp"
#include "perception/row_spans.hpp"
#include "perception/self_filter.hpp"

namespace cellguard::perception {

/// The current height raster I on the workspace grid (row-major, index = iy * width + ix).
struct HeightRaster {
  std::vector<float> height;           ///< highest non-robot point's z [m]; NaN = no valid point
  std::vector<Eigen::Vector3f> point;  ///< that point (robot frame) [m], for 3-D clustering;
                                       ///< only as filled by Rasteriser::fillPoints
  std::vector<int> source;             ///< that point's pixel index, -1 for unseen cells
  std::vector<std::uint8_t> camera;    ///< fused from several cameras: whose pixel `source` is
                                       ///< (the camera's slot, 0 = MonitorSetup::camera); empty
                                       ///< for one camera's raster
  std::vector<std::uint8_t> hidden;    ///< 1 = no valid point, and the robot is what the camera
                                       ///< sees there or blocks its view of the table
                                       ///< (robot-hidden)
  std::vector<std::uint8_t> occluded;  ///< 1 = no valid point, but the pixel that would see the
                                       ///< cell's background has a depth reading: something
                                       ///< else is in the way (not a sensor dropout)
  // Both are judged by the background's surface pixel only in cells whose background was
  // measured (Rasteriser::setBackground's observed), or everywhere before a background is set:
  // a never-seen cell's surface is assumed, so its pixel tells nothing (and every rule that
  // reads these flags excuses such a cell). Elsewhere hidden marks the robot's own points and
  // their table shadows only, and occluded is 0. Occluded is judged only where the caller asks
  // (Rasteriser::rasterise's judge_occluded; the monitor asks for Z_d) and is 0 elsewhere.
  int robot_points = 0;  ///< points the self-filter removed this frame
  int known_cells = 0;   ///< cells with a height (not NaN)

  bool known(int cell) const { return !std::isnan(height[static_cast<size_t>(cell)]); }
  /// True when the cell has no valid point (unknown or robot-hidden): "unseen is not empty".
  bool unseen(int cell) const { return !known(cell); }
};

/// Step 3 (with step 2 folded into the same pass): rasterises a robot-frame cloud into I.
/// Points outside the grid, more than kBelowTableMargin below the table or above table_height +
/// max_height are ignored. A cell with no point of its own is robot-hidden (the robot's shadow)
/// when the robot is what the camera sees where the cell's background surface would be: the pixel
/// that images the surface (from setBackground(); the table plane until then) is a robot point,
/// or the ray of a robot pixel meets the table plane in the cell.
class Rasteriser {
 public:
  /// Precomputes, per pixel, the cell where its ray meets the table plane, and per cell the
  /// pixel that images the table surface in it.
  /// `mixed_pixel_gap` [m] is used by the depth-frame overload (flagMixedPixels' gap, as the
  /// Deprojector's DeprojectOptions in tests/support/deprojector.hpp).
  Rasteriser(const geometry::WorkspaceGrid& grid, const geometry::PinholeCamera& camera,
             double table_height, double max_height, double mixed_pixel_gap = 0.0);

  /// The background surface I_S [m, one per cell, NaN = unknown: the table plane is used], for
  /// the shadow test, and which cells of it were measured (`observed`, one per cell; empty =
  /// every cell with a height). In a measured cell whose surface stands at the table plane or
  /// above, a point more than kUnderSurfaceDepth below the plane was seen under that surface
  /// (the floor under the table's top, past its edge, from a camera at the side): it is not
  /// kept, and the cell is unseen unless another point shows its surface. Cells with
  /// observed = 0 (an assumed surface) are not judged for robot-hidden or occluded (see
  /// HeightRaster::hidden). Until the first call every point is kept and every cell judged.
  /// Call it again (or updateBackground) whenever the model changes.
  void setBackground(const std::vector<float>& heights,
                     const std::vector<std::uint8_t>& observed = {});
  /// As setBackground, for the listed cells only (heights[i] belongs to cells[i]); they count
  /// as measured.
  void updateBackground(const std::vector<int>& cells, const std::vector<float>& heights);

  /// Steps 1-3 in one pass, the monitor's per-frame path: deprojects each pixel of the spans
  /// (dropping invalid and mixed pixels exactly as a Deprojector with the same gap and spans
  /// would) and rasterises it at once, so the organized cloud is never written. Fills
  /// `occluded` too: in every judged cell, or with `judge_occluded` only in its cells, 0
  /// elsewhere (the monitor reads occluded in Z_d only and passes Z_d: judging a cell costs a
  /// look at its surface pixel). Robot-hidden does not depend on it. Preconditions: the frame
  /// has the camera's size (Monitor checks this); a mask has the grid's width and height (else
  /// std::invalid_argument).
  void rasterise(const DepthFrame& frame, const SelfFilter& filter, HeightRaster& out,
                 const geometry::Mask* judge_occluded = nullptr) const;

  /// Resets and fills `out` from organized robot-frame points [m], one per pixel of the camera
  /// (NaN = none), dropping robot points: pixel i's x, y, z are xyz[i * stride + 0, 1, 2]. Only
  /// the pixels of rowSpans() are read. With the depth frame the points came from, also fills
  /// `occluded` (else it stays all 0). The reference path's entry: rasterise(rasteriser, cloud,
  /// ...) in tests/support/cloud_raster.hpp hands it a Deprojector's PCL cloud.
  void rasterisePoints(const float* xyz, std::size_t stride, const SelfFilter& filter,
                       HeightRaster& out, const DepthFrame* frame = nullptr) const;

  /// Fills `out.point` for the known cells c with cells[c] != 0 from the frame `out` was
  /// rasterised from (the monitor asks for the changed cells only; the others keep stale values).
  void fillPoints(const DepthFrame& frame, const std::vector<std::uint8_t>& cells,
                  HeightRaster& out) const;
  /// The same for the cells in [begin, end) only (the caller knows the others are not wanted).
  /// `camera` >= 0: only the cells of a fused raster whose point came from that camera slot
  /// (HeightRaster::camera), i.e. from this rasteriser's camera and `frame`.
  void fillPoints(const DepthFrame& frame, const std::vector<std::uint8_t>& cells,
                  HeightRaster& out, std::size_t begin, std::size_t end, int camera = -1) const;

  const geometry::WorkspaceGrid& grid() const { return grid_; }
  /// Per image row, the pixels whose ray can cross the grid at a kept height (the only ones
  /// rasterise() reads; the reference path gives them to the Deprojector).
  const RowSpans& rowSpans() const { return row_span_; }

 private:
  struct Pass;
  // The depths [mm] outside which a pixel's point certainly misses the kept box (the grid's
  // columns between z_min and z_max); lo > hi when its ray misses the box.
  struct Reach {
    std::uint16_t lo = 1;
    std::uint16_t hi = 0;
  };

  void begin(HeightRaster& out) const;
  void finish(int robot, const DepthFrame* frame, const std::uint8_t* judge_occluded,
              HeightRaster& out) const;
  /// finish(), part 1: the keys into heights and sources, under-surface points dropped; marks
  /// the unseen cells to judge for occluded in out.occluded (judged, and judge_occluded != 0
  /// unless it is null). Returns the number of seen cells.
  int unpackCells(const std::uint8_t* judge_occluded, HeightRaster& out) const;
  /// finish(), part 2: robot-hidden for the judged unseen cells, from the robot's pixels.
  void markRobotHidden(HeightRaster& out) const;
  /// finish(), part 3: occluded for the marked cells.
  void judgeOccluded(const DepthFrame* frame, HeightRaster& out) const;

  int surfacePixel(int cell, float height) const;
  /// Sets a cell's surface pixel and whether it is judged, keeping the per-pixel lists.
  void setSurface(int cell, int pixel, bool judged);
  Reach reachOf(const Eigen::Vector3f& ray) const;
  void rasteriseRow(int v, const std::uint16_t* depth, Pass& pass) const;
  Eigen::Vector3f pointOf(int pixel, std::uint16_t depth_mm) const;

  geometry::WorkspaceGrid grid_;
  geometry::PinholeCamera camera_;
  float table_height_;
  float z_min_;
  float z_max_;
  float under_;  // [m] points below this height in a top_ cell are dropped
  std::uint16_t gap_mm_;
  std::uint16_t min_mm_;
  std::uint16_t max_mm_;
  std::vector<int> table_cell_;       // per pixel, -1 when the ray misses the grid
  std::vector<int> surface_pixel_;    // per cell, the pixel imaging its background; -1 = none
  std::vector<std::uint8_t> top_;     // per cell, 1 = a measured surface at the table plane or
                                      // above stands there (points far below it are dropped)
  std::vector<std::uint8_t> judged_;  // per cell, 1 = unseen, it is judged for robot-hidden
                                      // and occluded (its background was measured)
  // Per pixel, the judged cells whose surface pixel it is, as singly linked lists: the first
  // cell (-1 = none), and per cell the next one. The robot's pixels mark their cells hidden.
  std::vector<int> surface_head_;
  std::vector<int> surface_next_;
  // Per pixel, the Reach, as int16 for vector compares. Most pixels of the spans see the floor
  // around the table: this sends them past every other test.
  std::vector<std::int16_t> reach_lo_;
  std::vector<std::int16_t> reach_hi_;
  mutable std::vector<std::uint64_t> key_;   // per cell, the pass's highest point (cell_key.hpp)
  mutable std::vector<std::uint8_t> inbox_;  // one image row: the depth is within the reach
  mutable std::vector<std::uint8_t> robot_pixel_;    // per pixel, this frame: the robot is seen
  mutable std::vector<int> robot_list_;              // the pixels set in robot_pixel_
  mutable std::vector<std::uint8_t> mixed_;          // one image row of mixed-pixel flags
  mutable std::vector<std::int32_t> row_candidate_;  // one image row: -1 = in reach, not mixed
  // The camera's robot-frame rays, one array per axis (vector loads), and for one image row the
  // kept pixels' cells (-1 = dropped), heights [m] and whether they lie in the body's box.
  std::vector<float> ray_x_, ray_y_, ray_z_;
  mutable std::vector<int> row_cell_;
  mutable std::vector<float> row_z_;
  mutable std::vector<std::uint64_t> row_key_;  // one image row: each pixel's cell key
  mutable std::vector<std::int32_t> row_near_body_;
  int image_width_ = 0;
  // Per image row, the pixels [first, last] whose ray can cross the grid at a kept height; the
  // rest of the image (about half of it in the reference cell) is never looked at.
  RowSpans row_span_;
};

}  // namespace cellguard::perception
