#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cellguard::geometry {

/// A rectangle of grid cells: columns [x0, x1), rows [y0, y1). Empty when x0 >= x1 or y0 >= y1.
struct CellBox {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;

  bool empty() const { return x0 >= x1 || y0 >= y1; }
  /// Grows this box to the smallest one holding both (an empty box adds nothing).
  void extend(const CellBox& other);
};

/// A W×H binary raster on the workspace grid (row-major, index = y * width + x), with the set
/// operations of the paper's zone model. Binary operations require equal sizes and throw
/// std::invalid_argument otherwise.
class Mask {
 public:
  Mask() = default;
  /// Throws std::invalid_argument for a negative width or height.
  Mask(int width, int height, bool value = false);

  int width() const { return width_; }
  int height() const { return height_; }
  int size() const { return static_cast<int>(data_.size()); }

  bool get(int x, int y) const { return data_[static_cast<size_t>(y * width_ + x)] != 0; }
  void set(int x, int y, bool value = true) {
    data_[static_cast<size_t>(y * width_ + x)] = value ? 1 : 0;
  }
  bool at(int index) const { return data_[static_cast<size_t>(index)] != 0; }
  void setAt(int index, bool value = true) { data_[static_cast<size_t>(index)] = value ? 1 : 0; }
  const std::vector<std::uint8_t>& data() const { return data_; }
  std::vector<std::uint8_t>& data() { return data_; }

  /// Number of set cells.
  int count() const;
  bool any() const;
  void fill(bool value);

  Mask& operator|=(const Mask& other);  ///< union
  Mask& operator&=(const Mask& other);  ///< intersection
  Mask& operator-=(const Mask& other);  ///< set difference (this \ other)
  Mask operator|(const Mask& other) const;
  Mask operator&(const Mask& other) const;
  Mask operator-(const Mask& other) const;
  Mask operator~() const;  ///< complement within the grid
  /// Same size and same set cells; masks of different sizes compare unequal (no throw).
  bool operator==(const Mask& other) const;
  /// True when some cell is set in both masks.
  bool intersects(const Mask& other) const;
  /// The smallest box holding every set cell; an empty box when none is set.
  CellBox bounds() const;

  /// Every cell within Euclidean distance radius_cells (in cells, centre to centre) of a set cell.
  /// A relative tolerance of ~1e-12 absorbs rounding (0.29 / 0.01 still reaches 29 cells).
  /// radius 0 copies the mask; a negative or NaN radius gives an empty mask.
  Mask dilated(double radius_cells) const;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> data_;
};

/// Connected regions of a mask: label per cell (0 = not set, 1..count otherwise).
struct Regions {
  std::vector<int> labels;  ///< row-major, same size as the mask
  int count = 0;            ///< number of regions
  std::vector<int> sizes;   ///< sizes[k] is the cell count of region k+1
};

/// Labels the 8-connected (or 4-connected) regions of a mask, in row-major order of first cell.
Regions connectedRegions(const Mask& mask, bool eight_connected = true);

/// The cells of one region as a mask. Throws std::invalid_argument when regions.labels does not
/// have width * height entries.
Mask regionMask(const Regions& regions, int label, int width, int height);

}  // namespace cellguard::geometry
