#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "geometry/grid.hpp"
#include "perception/monitor_config.hpp"

namespace cellguard::perception {

/// The static background: an OctoMap (octomap::OcTree, resolution = cell size, robot frame) is
/// the model of record; I_S, its top-down rendering (centre height of the highest occupied voxel
/// per cell column, NaN where the column is empty), is what the per-frame path reads.
/// A column's surface is either measured or assumed: a cell the camera never saw while learning,
/// modelled as the table, whose height is only an upper bound. An assumed column also holds an
/// occupied marker voxel at the bottom of the column (z = table_height - kBelowTableMargin),
/// below its surface. `.bt` files keep only occupied and free, and the marker survives that, so a
/// loaded model knows which cells it never saw.
/// Heights are quantised to the voxel size (±half a cell size). Accepting a change rewrites only
/// the affected columns and re-renders only their cells; nothing here runs per frame unless the
/// model accepts a change, and nothing ray-casts into the tree (one insert of a whole frame takes
/// seconds). OctoMap types stay inside the implementation.
class BackgroundModel {
 public:
  /// An empty model (every column unknown). Columns span z in
  /// [table_height - kBelowTableMargin, table_height + max_height] [m].
  BackgroundModel(const geometry::WorkspaceGrid& grid, double table_height, double max_height);
  ~BackgroundModel();
  BackgroundModel(BackgroundModel&&) noexcept;
  BackgroundModel& operator=(BackgroundModel&&) noexcept;

  /// A model whose column surfaces are `heights` (one per cell [m], NaN = leave unknown).
  /// `observed` (empty = all, else one per cell): 0 marks an assumed surface (see above).
  static BackgroundModel fromHeights(const geometry::WorkspaceGrid& grid, double table_height,
                                     double max_height, const std::vector<float>& heights,
                                     const std::vector<std::uint8_t>& observed = {});
  /// Reads a `.bt` file written by save() for the cell and camera whose
  /// geometry::backgroundIdentity is `identity`. Throws std::runtime_error naming the file and
  /// the reason when it cannot be read, carries no identity (not written by cellguard's save),
  /// carries another cell's or camera's identity (saying which differs), or its resolution is
  /// not the grid's cell size.
  static BackgroundModel load(const std::filesystem::path& path,
                              const geometry::WorkspaceGrid& grid, double table_height,
                              double max_height, const std::string& identity);
  /// Writes the tree as a `.bt` file (octovis can show it) with a comment line after the header
  /// that carries `identity` (geometry::backgroundIdentity of the cell and camera), first to a
  /// temporary name beside it, then renamed, so that a failed write leaves no half file. Throws
  /// std::runtime_error on failure.
  void save(const std::filesystem::path& path, const std::string& identity) const;

  /// The identity a `.bt` file carries ("" when none). Throws std::runtime_error when the file
  /// cannot be read.
  static std::string savedIdentity(const std::filesystem::path& path);

  /// I_S: one height per cell [m], NaN = unknown.
  const std::vector<float>& heights() const { return heights_; }
  /// Per cell: 1 = the surface was measured (or the column is empty), 0 = assumed, never seen.
  const std::vector<std::uint8_t>& observed() const { return observed_; }
  /// Rewrites the columns of `cells` so that their only occupied voxel holds `heights[i]` [m]
  /// (NaN empties the column), then re-renders those cells, which count as observed from then
  /// on. Sizes must match.
  void acceptColumns(const std::vector<int>& cells, const std::vector<float>& heights);
  /// Renders every column from the tree afresh (start-up and tests); `observed`, when given,
  /// receives the observed mask.
  std::vector<float> renderAll(std::vector<std::uint8_t>* observed = nullptr) const;

  /// Number of columns rewritten since construction.
  long columnWrites() const { return column_writes_; }

 private:
  struct Tree;
  float renderColumn(int cell) const;
  double markerZ() const;  // centre of the assumed-column marker voxel [m]
  void writeColumn(int cell, float height, bool measured = true);

  geometry::WorkspaceGrid grid_;
  double z_lo_;
  double z_hi_;
  std::unique_ptr<Tree> tree_;
  std::vector<float> heights_;
  std::vector<std::uint8_t> observed_;
  long column_writes_ = 0;
};

/// Builds the start-up background from the first frames of an empty cell (robot at rest): the
/// per-cell median height over the frames in which the cell was seen. A cell seen in fewer than
/// min_valid_share of them (under the resting robot, in its shadow, out of view) is modelled as
/// the table surface, so that the table it reveals when it moves reads as unchanged, while
/// anything else there still reads as a change.
class BackgroundBuilder {
 public:
  BackgroundBuilder(int cells, const BackgroundConfig& config, double table_height);

  /// Adds one frame's current raster (heights [m], NaN = unknown) and, optionally, its
  /// robot-hidden flags (one per cell; empty = none hidden).
  void add(const std::vector<float>& heights, const std::vector<std::uint8_t>& hidden = {});
  bool complete() const { return frames_ >= config_.frames; }
  int frames() const { return frames_; }
  /// Forgets every frame added so far (learning starts again).
  void reset();
  /// The per-cell background heights [m] from the frames so far (table height where too few).
  std::vector<float> heights() const;
  /// Per cell: 1 = seen in at least min_valid_share of the frames so far (its height is a
  /// measured surface), 0 = structurally unobserved (its table height is only an upper bound).
  std::vector<std::uint8_t> observed() const;
  /// Per cell: 1 = not observed, and the robot hid it in most of the frames it went unseen
  /// (under or behind the resting arm): what the robot will reveal when it first moves.
  std::vector<std::uint8_t> robotHidden() const;
  /// Per cell: 1 = seen in the frames so far with a spread (10th to 90th percentile of its
  /// heights) of at least `threshold` [m]: something moved while learning.
  std::vector<std::uint8_t> unstable(float threshold) const;

 private:
  int neededFrames() const;
  int cells_;
  BackgroundConfig config_;
  float table_height_;
  int frames_ = 0;
  /// Frames that saw cell `c` (`column` is scratch).
  int seen(int cell, std::vector<float>& column) const;
  /// The heights of cell `c` in the frames that saw its surface, into `column` (cleared first):
  /// not those far below a surface at the table plane it shows in other frames.
  void seenHeights(int c, std::vector<float>& column) const;

  std::vector<float> samples_;  // frames × cells
  std::vector<int> hidden_;     // per cell, frames in which the robot hid it
};

}  // namespace cellguard::perception
