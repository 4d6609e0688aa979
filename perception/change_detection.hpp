#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "geometry/mask.hpp"
#include "perception/change_detection_config.hpp"

namespace cellguard::perception {

/// Change clusters of one frame, in compressed form (no allocation once sized).
/// Cluster k's cells are cells[start[k] .. start[k + 1]), row-major cell indices.
struct ChangeClusters {
  std::vector<int> label;  ///< per grid cell: cluster id 0..count-1, or -1 (not in a cluster)
  std::vector<int> start;  ///< count + 1 offsets into cells
  std::vector<int> cells;  ///< cells of all clusters, grouped by cluster
  int count = 0;
  int size(int k) const {
    return start[static_cast<size_t>(k) + 1] - start[static_cast<size_t>(k)];
  }
};

/// Step 4: marks changed cells. A cell changed when both rasters know it and |I_S − I| >= τ, or
/// when I knows it and I_S does not (a cell unknown in either is never "unchanged"; a cell
/// unknown in I has no point to cluster and is handled as unseen). Heights in metres, NaN =
/// unknown; all three vectors have one entry per grid cell. Returns the number of changed cells.
/// `observed` (optional, one per cell): 0 = the cell was never seen while learning, so its model
/// height is only an upper bound (the table surface assumed there): such a cell changes only
/// when I is at least τ above it. Readings below it (the floor past the table's edge, mixed
/// pixels at a depth edge the camera never saw) are not something that entered the cell.
int markChanges(const std::vector<float>& model, const std::vector<float>& current, float tau,
                std::vector<std::uint8_t>& changed,
                const std::vector<std::uint8_t>* observed = nullptr);

/// Step 4, second half: keeps only the changed cells that lie in some k × k square of changed
/// cells (a morphological opening), so that lines one or two cells wide (an edge whose cells
/// flicker between the two surfaces) are no change; anything holding a k-cell square (a hand,
/// an arm) is kept whole. It only ever removes cells. `scratch` is reused between calls.
/// k <= 1 changes nothing. Returns the number of changed cells left.
int keepWideChanges(std::vector<std::uint8_t>& changed, int width, int height, int k,
                    std::vector<std::uint8_t>& scratch);

/// The same, looking only at the cells of `box` (clipped to the grid), which must hold every set
/// cell of `changed`: the result is then the same as over the whole grid, at the cost of the
/// box. `kept_rows`, when given, receives the rows [first, second) that hold every cell left
/// ({0, 0} when none is; the whole grid's rows when k <= 1).
int keepWideChanges(std::vector<std::uint8_t>& changed, int width, int height, int k,
                    const geometry::CellBox& box, std::vector<std::uint8_t>& scratch,
                    std::pair<int, int>* kept_rows = nullptr);

/// Step 5: Euclidean clustering of the changed cells on the grid. Two changed cells join when
/// the 3-D distance between their points is at most `tolerance`; every pair of cells that close
/// can be is examined (a window of floor(tolerance / cell_size) + 1 cells, which is the 8-
/// neighbourhood when tolerance < cell_size), so the partition equals PCL's
/// EuclideanClusterExtraction on the same points. Clusters smaller than min_size are dropped.
class GridClusterer {
 public:
  GridClusterer(int width, int height, double cell_size, const ChangeDetectionConfig& config);

  /// `points` holds one point per grid cell [m]; only those of changed cells are read. `out` is
  /// reused: pass a fresh ChangeClusters or the previous result, unmodified (only the labels of
  /// its clusters' cells are cleared).
  void cluster(const std::vector<std::uint8_t>& changed, const std::vector<Eigen::Vector3f>& points,
               ChangeClusters& out);
  /// The same when every changed cell lies in the grid rows [rows.first, rows.second): only they
  /// are looked at.
  void cluster(const std::vector<std::uint8_t>& changed, const std::vector<Eigen::Vector3f>& points,
               ChangeClusters& out, std::pair<int, int> rows);

  int window() const { return window_; }

 private:
  int find(int a);
  /// changed_cells_, parent_, from the cells [begin, end)
  void collect(const std::vector<std::uint8_t>& changed, size_t begin, size_t end);
  void windowPass(int c, const std::vector<std::uint8_t>& changed,
                  const std::vector<Eigen::Vector3f>& points);
  void unite(int a, int b);
  /// True when ids[first..last] holds another component's cell (an id neither 0 nor own).
  static bool otherComponent(const std::uint16_t* id, int first, int last, std::uint16_t own);
  /// Pass 2: the window pass for the cells that lie near another component.
  void joinNearComponents(const std::vector<std::uint8_t>& changed,
                          const std::vector<Eigen::Vector3f>& points);

  void clearComponents();  ///< resets component_ and component_id_ for the changed cells

  struct Box {
    int x0, y0, x1, y1;          // cells, inclusive
    float z0, z1;                // the points' heights [m]
    std::uint32_t joinable = 0;  // bit k: component k's heights come within the tolerance
  };
  static constexpr size_t kMaxBoxTests = 16;
  static constexpr std::uint16_t kManyComponents = 0xFFFF;  // the id of components past 65534

  int width_;
  int height_;
  int window_;
  float tol2_;
  int min_size_;
  std::vector<int> parent_;
  std::vector<int> changed_cells_;
  std::vector<int> root_size_;
  std::vector<int> root_label_;
  std::vector<int> cursor_;
  std::vector<int> component_;  // per root cell, its index in boxes_ during pass 2; else -1
  std::vector<Box> boxes_;
  std::vector<std::uint16_t> component_id_;  // per changed cell in pass 2: component + 1, else 0
                                             // (4 more entries of 0, read by otherComponent)
};

}  // namespace cellguard::perception
