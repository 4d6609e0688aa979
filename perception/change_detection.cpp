#include "perception/change_detection.hpp"

#include <algorithm>
#include <cmath>

namespace cellguard::perception {

int markChanges(const std::vector<float>& model, const std::vector<float>& current, float tau,
                std::vector<std::uint8_t>& changed, const std::vector<std::uint8_t>* observed) {
  const size_t n = current.size();
  changed.resize(n);
  int count = 0;
  for (size_t c = 0; c < n; ++c) {
    const float now = current[c];
    const float ref = model[c];
    // NaN in `now` fails both tests; NaN in `ref` with a valid `now` must count as a change.
    // A never-observed cell's model is an upper bound: only a rise of τ above it is a change.
    const float diff = (observed && !(*observed)[c]) ? now - ref : std::abs(ref - now);
    const bool is_changed = (now == now) && !(diff < tau);
    changed[c] = is_changed ? 1 : 0;
    count += is_changed ? 1 : 0;
  }
  return count;
}

namespace {

// In place, on a row-major width × height mask: erode keeps cell (x, y) when the k cells from it
// forward along the axis are all set (anchors past the end are cleared); dilate sets it when
// any of the k cells from it backward is set. Flat loops over bytes with fixed offsets, so that
// they vectorise.
void erode(std::uint8_t* m, std::uint8_t* tmp, int width, int height, int k, bool horizontal) {
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  const size_t step = horizontal ? 1 : static_cast<size_t>(width);
  std::copy(m, m + n, tmp);
  for (int j = 1; j < k; ++j) {
    const size_t off = static_cast<size_t>(j) * step;
    for (size_t i = 0; i + off < n; ++i) tmp[i] &= m[i + off];
    for (size_t i = n - std::min(n, off); i < n; ++i) tmp[i] = 0;
  }
  if (horizontal) {
    for (int y = 0; y < height; ++y) {
      for (int x = std::max(0, width - k + 1); x < width; ++x) {
        tmp[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)] = 0;
      }
    }
  }
  std::copy(tmp, tmp + n, m);
}

void dilate(std::uint8_t* m, std::uint8_t* tmp, int width, int height, int k, bool horizontal) {
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  const size_t step = horizontal ? 1 : static_cast<size_t>(width);
  std::copy(m, m + n, tmp);
  // Horizontally, reaching back past x = 0 reads the previous row's last k - 1 cells, which the
  // erosion cleared.
  for (int j = 1; j < k; ++j) {
    const size_t off = static_cast<size_t>(j) * step;
    for (size_t i = off; i < n; ++i) tmp[i] |= m[i - off];
  }
  std::copy(tmp, tmp + n, m);
}

}  // namespace

int keepWideChanges(std::vector<std::uint8_t>& changed, int width, int height, int k,
                    std::vector<std::uint8_t>& scratch) {
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  if (k > 1 && changed.size() == n && width >= k && height >= k) {
    scratch.resize(2 * n);
    std::uint8_t *a = scratch.data(), *tmp = scratch.data() + n;
    std::copy(changed.begin(), changed.end(), a);
    // Opening = erosion to the anchors of the k × k squares, then dilation back to their cells.
    erode(a, tmp, width, height, k, true);
    erode(a, tmp, width, height, k, false);
    dilate(a, tmp, width, height, k, true);
    dilate(a, tmp, width, height, k, false);
    for (size_t i = 0; i < n; ++i) changed[i] &= a[i];
  } else if (k > 1 && changed.size() == n) {
    std::fill(changed.begin(), changed.end(), 0);  // no k × k square fits
  }
  int count = 0;
  for (const std::uint8_t v : changed) count += v;
  return count;
}

GridClusterer::GridClusterer(int width, int height, double cell_size,
                             const ChangeDetectionConfig& config)
    : width_(width),
      height_(height),
      window_(static_cast<int>(std::floor(config.cluster_tolerance / cell_size)) + 1),
      tol2_(static_cast<float>(config.cluster_tolerance * config.cluster_tolerance)),
      min_size_(config.min_cluster_size),
      parent_(static_cast<size_t>(width) * static_cast<size_t>(height), -1),
      root_size_(parent_.size(), 0),
      root_label_(parent_.size(), -1) {}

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

void GridClusterer::windowPass(int c, const std::vector<std::uint8_t>& changed,
                               const std::vector<Eigen::Vector3f>& points) {
  const int r = window_;
  const int ix = c % width_, iy = c / width_;
  const int root = root_label_[static_cast<size_t>(c)];
  const Eigen::Vector3f& p = points[static_cast<size_t>(c)];
  for (int dy = 0; dy <= r && iy + dy < height_; ++dy) {
    const int x0 = std::max(0, ix - r), x1 = std::min(width_ - 1, ix + r);
    const size_t row = static_cast<size_t>((iy + dy) * width_);
    const int first = dy == 0 ? ix + 2 : x0;
    // Inside a blob every cell of the row already shares the root: a branch-free scan skips it.
    bool any = false;
    for (int nx = first; nx <= x1; ++nx) {
      any |= changed[row + static_cast<size_t>(nx)] != 0 &&
             root_label_[row + static_cast<size_t>(nx)] != root;
    }
    if (!any) continue;
    for (int nx = first; nx <= x1; ++nx) {
      if (dy <= 1 && nx >= ix - 1 && nx <= ix + 1) continue;  // done in the first pass
      const size_t nc = row + static_cast<size_t>(nx);
      if (!changed[nc] || root_label_[nc] == root) continue;
      if ((points[nc] - p).squaredNorm() <= tol2_) unite(c, static_cast<int>(nc));
    }
  }
}

void GridClusterer::cluster(const std::vector<std::uint8_t>& changed,
                            const std::vector<Eigen::Vector3f>& points, ChangeClusters& out) {
  changed_cells_.clear();
  for (size_t c = 0; c < changed.size(); ++c) {
    if (changed[c]) {
      changed_cells_.push_back(static_cast<int>(c));
      parent_[c] = static_cast<int>(c);
    }
  }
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
    for (const int c : changed_cells_) windowPass(c, changed, points);
    for (const int c : changed_cells_) root_label_[static_cast<size_t>(c)] = -1;
  }
  for (const int c : changed_cells_) ++root_size_[static_cast<size_t>(find(c))];
  out.label.assign(changed.size(), -1);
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
