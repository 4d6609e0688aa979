// Step 5: Euclidean clustering of the changed cells on the grid (change_detection.hpp).

#include <algorithm>
#include <cmath>
#include <cstring>

#include "perception/change_detection.hpp"

namespace cellguard::perception {

GridClusterer::GridClusterer(int width, int height, double cell_size,
                             const ChangeDetectionConfig& config)
    : width_(width),
      height_(height),
      window_(static_cast<int>(std::floor(config.cluster_tolerance / cell_size)) + 1),
      tol2_(static_cast<float>(config.cluster_tolerance * config.cluster_tolerance)),
      min_size_(config.min_cluster_size),
      parent_(static_cast<size_t>(width) * static_cast<size_t>(height), -1),
      root_size_(parent_.size(), 0),
      root_label_(parent_.size(), -1),
      component_(parent_.size(), -1),
      component_id_(parent_.size() + 4, 0) {}

int GridClusterer::find(int a) {
  while (parent_[static_cast<size_t>(a)] != a) {
    int& p = parent_[static_cast<size_t>(a)];
    p = parent_[static_cast<size_t>(p)];
    a = p;
  }
  return a;
}

void GridClusterer::unite(int a, int b) {
  a = find(a);
  b = find(b);
  if (a == b) return;
  // The smaller index becomes the root, which keeps labels in row-major order of first cell.
  if (a < b) {
    parent_[static_cast<size_t>(b)] = a;
  } else {
    parent_[static_cast<size_t>(a)] = b;
  }
}

namespace {

// The high bit of each 16-bit lane of x is set when the lane is not 0.
inline std::uint64_t nonZeroLanes(std::uint64_t x) {
  constexpr std::uint64_t kLow = 0x7FFF7FFF7FFF7FFFull;
  return (((x & kLow) + kLow) | x) & ~kLow;
}

}  // namespace

bool GridClusterer::otherComponent(const std::uint16_t* id, int first, int last,
                                   std::uint16_t own) {
  // Four ids at a time (the array is padded for the last word's overhang).
  const std::uint64_t mine = own * 0x0001000100010001ull;
  std::uint64_t found = 0;
  for (int nx = first; nx <= last; nx += 4) {
    std::uint64_t word;
    std::memcpy(&word, id + nx, sizeof word);
    std::uint64_t lanes = nonZeroLanes(word) & nonZeroLanes(word ^ mine);
    const int valid = last - nx + 1;
    if (valid < 4) lanes &= (1ull << (16 * valid)) - 1;
    found |= lanes;
  }
  return found != 0;
}

void GridClusterer::windowPass(int c, const std::vector<std::uint8_t>& changed,
                               const std::vector<Eigen::Vector3f>& points) {
  const int r = window_;
  const int ix = c % width_, iy = c / width_;
  const int root = root_label_[static_cast<size_t>(c)];
  const std::uint16_t own = component_id_[static_cast<size_t>(c)];
  const Eigen::Vector3f& p = points[static_cast<size_t>(c)];
  for (int dy = 0; dy <= r && iy + dy < height_; ++dy) {
    const int x0 = std::max(0, ix - r), x1 = std::min(width_ - 1, ix + r);
    const size_t row = static_cast<size_t>((iy + dy) * width_);
    const int first = dy == 0 ? ix + 2 : x0;
    // Inside a blob every cell of the row belongs to the same component: a branch-free scan of
    // the 16-bit ids skips it (a component past the id range is never skipped).
    if (own != kManyComponents && !otherComponent(component_id_.data() + row, first, x1, own)) {
      continue;
    }
    for (int nx = first; nx <= x1; ++nx) {
      if (dy <= 1 && nx >= ix - 1 && nx <= ix + 1) continue;  // done in the first pass
      const size_t nc = row + static_cast<size_t>(nx);
      if (!changed[nc] || root_label_[nc] == root) continue;
      if ((points[nc] - p).squaredNorm() <= tol2_) unite(c, static_cast<int>(nc));
    }
  }
}

void GridClusterer::joinNearComponents(const std::vector<std::uint8_t>& changed,
                                       const std::vector<Eigen::Vector3f>& points) {
  // The 8-neighbourhood pass's components, with their cell boxes.
  boxes_.clear();
  for (const int c : changed_cells_) {
    const size_t root = static_cast<size_t>(root_label_[static_cast<size_t>(c)]);
    const int x = c % width_, y = c / width_;
    const float z = points[static_cast<size_t>(c)].z();
    if (component_[root] < 0) {
      component_[root] = static_cast<int>(boxes_.size());
      boxes_.push_back({x, y, x, y, z, z});
    } else {
      Box& b = boxes_[static_cast<size_t>(component_[root])];
      b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
      b.z0 = std::min(b.z0, z), b.z1 = std::max(b.z1, z);
    }
    component_id_[static_cast<size_t>(c)] =
        static_cast<std::uint16_t>(std::min<int>(component_[root] + 1, kManyComponents));
  }
  // windowPass(c) looks at cells in rows y..y+r within r columns, and only pairs from two
  // components can still join. So a cell needs it only when another component's box, grown by r
  // columns and r rows upwards, holds it, and the two components' heights come within the
  // tolerance (an arm over the table never joins the table-level changes beside it). One
  // component (the usual arm or hand) needs none. With many components the box tests would cost
  // more than they save.
  const int r = window_;
  const size_t k_count = boxes_.size();
  const bool all = k_count > kMaxBoxTests;
  if (k_count < 2) {
    clearComponents();
    return;
  }
  if (!all) {
    for (size_t a = 0; a < k_count; ++a) {
      boxes_[a].joinable = 0;
      for (size_t b = 0; b < k_count; ++b) {
        const float gap = std::max(boxes_[b].z0 - boxes_[a].z1, boxes_[a].z0 - boxes_[b].z1);
        if (b != a && (gap <= 0.0f || gap * gap <= tol2_)) boxes_[a].joinable |= 1u << b;
      }
    }
  }
  for (const int c : changed_cells_) {
    const int own = component_[static_cast<size_t>(root_label_[static_cast<size_t>(c)])];
    const int x = c % width_, y = c / width_;
    bool near = all;
    for (std::uint32_t bits = all ? 0 : boxes_[static_cast<size_t>(own)].joinable;
         bits != 0 && !near; bits &= bits - 1) {
      const Box& b = boxes_[static_cast<size_t>(__builtin_ctz(bits))];
      near = x >= b.x0 - r && x <= b.x1 + r && y >= b.y0 - r && y <= b.y1;
    }
    if (near) windowPass(c, changed, points);
  }
  clearComponents();
}

void GridClusterer::clearComponents() {
  for (const int c : changed_cells_) {
    component_[static_cast<size_t>(root_label_[static_cast<size_t>(c)])] = -1;
    component_id_[static_cast<size_t>(c)] = 0;
  }
}

void GridClusterer::collect(const std::vector<std::uint8_t>& changed, size_t begin, size_t end) {
  changed_cells_.clear();
  const std::uint8_t* m = changed.data();
  const size_t n = std::min(end, changed.size());
  size_t c = begin;
  // Eight cells at a time: most of the grid is unchanged.
  for (; c + 8 <= n; c += 8) {
    std::uint64_t word;
    std::memcpy(&word, m + c, sizeof word);
    if (word == 0) continue;
    for (size_t i = c; i < c + 8; ++i) {
      if (m[i]) changed_cells_.push_back(static_cast<int>(i));
    }
  }
  for (; c < n; ++c) {
    if (m[c]) changed_cells_.push_back(static_cast<int>(c));
  }
  for (const int i : changed_cells_) parent_[static_cast<size_t>(i)] = i;
}

void GridClusterer::cluster(const std::vector<std::uint8_t>& changed,
                            const std::vector<Eigen::Vector3f>& points, ChangeClusters& out) {
  cluster(changed, points, out, {0, height_});
}

void GridClusterer::cluster(const std::vector<std::uint8_t>& changed,
                            const std::vector<Eigen::Vector3f>& points, ChangeClusters& out,
                            std::pair<int, int> rows) {
  const auto row = [&](int y) {
    return static_cast<size_t>(std::clamp(y, 0, height_)) * static_cast<size_t>(width_);
  };
  collect(changed, row(rows.first), rows.second > rows.first ? row(rows.second) : row(rows.first));
  const int r = window_;
  // Pass 1: the 8-neighbourhood joins most pairs. Pass 2: the rest of the window, skipping pairs
  // already known to share a root (components only ever merge, so a stale equal root is exact).
  for (const int c : changed_cells_) {
    const int ix = c % width_;
    const Eigen::Vector3f& p = points[static_cast<size_t>(c)];
    for (const int off : {1, width_ - 1, width_, width_ + 1}) {
      const int nc = c + off;
      const int nx = ix + (off == 1 || off == width_ + 1 ? 1 : off == width_ - 1 ? -1 : 0);
      if (nc >= static_cast<int>(changed.size()) || nx < 0 || nx >= width_) continue;
      if (changed[static_cast<size_t>(nc)] &&
          (points[static_cast<size_t>(nc)] - p).squaredNorm() <= tol2_) {
        unite(c, nc);
      }
    }
  }
  if (r > 1) {
    for (const int c : changed_cells_) root_label_[static_cast<size_t>(c)] = find(c);
    joinNearComponents(changed, points);
    for (const int c : changed_cells_) root_label_[static_cast<size_t>(c)] = -1;
  }
  for (const int c : changed_cells_) ++root_size_[static_cast<size_t>(find(c))];
  // Only the cells of the previous result's clusters hold a label.
  if (out.label.size() == changed.size() &&
      out.start.size() == static_cast<size_t>(out.count) + 1 &&
      out.cells.size() == static_cast<size_t>(out.start.back())) {
    for (const int c : out.cells) out.label[static_cast<size_t>(c)] = -1;
  } else {
    out.label.assign(changed.size(), -1);
  }
  out.count = 0;
  for (const int c : changed_cells_) {
    const int root = find(c);
    if (root == c && root_size_[static_cast<size_t>(root)] >= min_size_) {
      root_label_[static_cast<size_t>(root)] = out.count++;
    }
  }
  out.start.assign(static_cast<size_t>(out.count) + 1, 0);
  for (const int c : changed_cells_) {
    const int k = root_label_[static_cast<size_t>(find(c))];
    out.label[static_cast<size_t>(c)] = k;
    if (k >= 0) ++out.start[static_cast<size_t>(k) + 1];
  }
  for (int k = 0; k < out.count; ++k)
    out.start[static_cast<size_t>(k) + 1] += out.start[static_cast<size_t>(k)];
  out.cells.resize(static_cast<size_t>(out.start[static_cast<size_t>(out.count)]));
  cursor_.assign(out.start.begin(), out.start.end() - 1);
  for (const int c : changed_cells_) {
    const int k = out.label[static_cast<size_t>(c)];
    if (k >= 0) out.cells[static_cast<size_t>(cursor_[static_cast<size_t>(k)]++)] = c;
  }
  // Leave the scratch arrays clean for the next frame.
  for (const int c : changed_cells_) {
    root_size_[static_cast<size_t>(c)] = 0;
    root_label_[static_cast<size_t>(c)] = -1;
    parent_[static_cast<size_t>(c)] = -1;
  }
}

}  // namespace cellguard::perception
