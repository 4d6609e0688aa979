#include "geometry/mask.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace cellguard::geometry {
namespace {

void requireSameSize(const Mask& a, const Mask& b, const char* op) {
  if (a.width() != b.width() || a.height() != b.height()) {
    throw std::invalid_argument(std::string("Mask ") + op + ": size mismatch " +
                                std::to_string(a.width()) + "x" + std::to_string(a.height()) +
                                " vs " + std::to_string(b.width()) + "x" +
                                std::to_string(b.height()));
  }
}

template <typename Op>
Mask& combine(Mask& a, const Mask& b, const char* name, Op op) {
  requireSameSize(a, b, name);
  // Raw pointers: a store through a byte pointer may alias the vector's own members, which would
  // make the compiler reload them every cell and keep the loop from vectorising.
  std::uint8_t* d = a.data().data();
  const std::uint8_t* o = b.data().data();
  const size_t n = a.data().size();
  for (size_t i = 0; i < n; ++i) {
    d[i] = op(static_cast<std::uint8_t>(d[i] != 0), static_cast<std::uint8_t>(o[i] != 0));
  }
  return a;
}

// Scans the cells in blocks of 64, testing `f(i)` (a byte, nonzero = hit) without a branch inside a
// block, so that the test vectorises; true at the first block with a hit.
template <typename F>
bool anyCell(size_t n, F f) {
  constexpr size_t kBlock = 64;
  size_t i = 0;
  for (; i + kBlock <= n; i += kBlock) {
    std::uint8_t hit = 0;
    for (size_t j = i; j < i + kBlock; ++j) hit |= f(j);
    if (hit != 0) return true;
  }
  std::uint8_t hit = 0;
  for (; i < n; ++i) hit |= f(i);
  return hit != 0;
}

// gap[i] = rows between cell i and the nearest set cell of its column (capped at `cap`).
std::vector<int> verticalGaps(const Mask& m, int cap) {
  const int w = m.width();
  const int h = m.height();
  std::vector<int> gap(static_cast<size_t>(m.size()), cap);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int i = y * w + x;
      if (m.at(i)) {
        gap[static_cast<size_t>(i)] = 0;
      } else if (y > 0) {
        gap[static_cast<size_t>(i)] = std::min(cap, gap[static_cast<size_t>(i - w)] + 1);
      }
    }
  }
  for (int y = h - 2; y >= 0; --y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y * w + x);
      gap[i] = std::min(gap[i], gap[i + static_cast<size_t>(w)] + 1);
    }
  }
  return gap;
}

// half_width[g] = largest k with k^2 + g^2 <= r^2 (within a hair, so that r = 0.29 / 0.01
// = 28.999999999999996 still reaches 29 cells), or -1 when even k = 0 is too far.
std::vector<int> diskHalfWidths(double radius, int reach) {
  const double r2 = radius * radius * (1.0 + 1e-12) + 1e-9;
  std::vector<int> half_width(static_cast<size_t>(reach) + 1, -1);
  for (int g = 0; g <= reach; ++g) {
    const double rest = r2 - static_cast<double>(g) * g;
    if (rest < 0.0) break;
    int k = static_cast<int>(std::sqrt(rest));
    while (static_cast<double>(k + 1) * (k + 1) <= rest) ++k;
    while (k > 0 && static_cast<double>(k) * k > rest) --k;
    half_width[static_cast<size_t>(g)] = k;
  }
  return half_width;
}

// Labels the region of `start` with an explicit stack (no recursion: regions can span the whole
// grid); returns its size.
int floodFill(const Mask& mask, int start, int label, bool eight_connected,
              std::vector<int>& labels, std::vector<int>& stack) {
  static constexpr int kOffsets[8][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                         {1, 1}, {-1, 1}, {1, -1}, {-1, -1}};
  const int neighbours = eight_connected ? 8 : 4;
  const int w = mask.width();
  const int h = mask.height();
  int size = 0;
  labels[static_cast<size_t>(start)] = label;
  stack.assign(1, start);
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    ++size;
    const int x = i % w;
    const int y = i / w;
    for (int k = 0; k < neighbours; ++k) {
      const int nx = x + kOffsets[k][0];
      const int ny = y + kOffsets[k][1];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const int n = ny * w + nx;
      if (!mask.at(n) || labels[static_cast<size_t>(n)] != 0) continue;
      labels[static_cast<size_t>(n)] = label;
      stack.push_back(n);
    }
  }
  return size;
}

}  // namespace

void CellBox::extend(const CellBox& other) {
  if (other.empty()) return;
  if (empty()) {
    *this = other;
    return;
  }
  x0 = std::min(x0, other.x0);
  y0 = std::min(y0, other.y0);
  x1 = std::max(x1, other.x1);
  y1 = std::max(y1, other.y1);
}

Mask::Mask(int width, int height, bool value) : width_(width), height_(height) {
  if (width < 0 || height < 0) {
    throw std::invalid_argument("Mask: negative size " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  data_.assign(static_cast<size_t>(width) * static_cast<size_t>(height), value ? 1 : 0);
}

int Mask::count() const {
  const std::uint8_t* d = data_.data();
  int n = 0;
  for (size_t i = 0, size = data_.size(); i < size; ++i) n += d[i] != 0 ? 1 : 0;
  return n;
}

bool Mask::any() const {
  const std::uint8_t* d = data_.data();
  return anyCell(data_.size(), [d](size_t i) -> std::uint8_t { return d[i]; });
}

void Mask::fill(bool value) {
  if (!data_.empty()) std::memset(data_.data(), value ? 1 : 0, data_.size());
}

CellBox Mask::bounds() const {
  CellBox box;
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = data_.data() + static_cast<size_t>(y) * static_cast<size_t>(width_);
    if (!anyCell(static_cast<size_t>(width_), [row](size_t x) -> std::uint8_t { return row[x]; })) {
      continue;
    }
    int first = 0, last = width_ - 1;
    while (!row[first]) ++first;
    while (!row[last]) --last;
    box.extend({first, y, last + 1, y + 1});
  }
  return box;
}

Mask& Mask::operator|=(const Mask& other) {
  return combine(*this, other, "|", [](std::uint8_t a, std::uint8_t b) { return a | b; });
}

Mask& Mask::operator&=(const Mask& other) {
  return combine(*this, other, "&", [](std::uint8_t a, std::uint8_t b) { return a & b; });
}

Mask& Mask::operator-=(const Mask& other) {
  return combine(*this, other, "-",
                 [](std::uint8_t a, std::uint8_t b) { return a & (b ^ std::uint8_t{1}); });
}

Mask Mask::operator|(const Mask& other) const { return Mask(*this) |= other; }
Mask Mask::operator&(const Mask& other) const { return Mask(*this) &= other; }
Mask Mask::operator-(const Mask& other) const { return Mask(*this) -= other; }

Mask Mask::operator~() const {
  Mask out(*this);
  std::uint8_t* d = out.data_.data();
  for (size_t i = 0, n = out.data_.size(); i < n; ++i) d[i] = d[i] != 0 ? 0 : 1;
  return out;
}

bool Mask::operator==(const Mask& other) const {
  if (width_ != other.width_ || height_ != other.height_) return false;
  const std::uint8_t* a = data_.data();
  const std::uint8_t* b = other.data_.data();
  return !anyCell(data_.size(),
                  [a, b](size_t i) -> std::uint8_t { return (a[i] != 0) != (b[i] != 0); });
}

bool Mask::intersects(const Mask& other) const {
  requireSameSize(*this, other, "intersects");
  const std::uint8_t* a = data_.data();
  const std::uint8_t* b = other.data_.data();
  return anyCell(data_.size(),
                 [a, b](size_t i) -> std::uint8_t { return (a[i] != 0) & (b[i] != 0); });
}

Mask Mask::dilated(double radius_cells) const {
  Mask out(width_, height_, false);
  if (!(radius_cells >= 0.0) || !any()) return out;
  // No two cells are farther apart than width + height, so larger radii change nothing.
  const double radius = std::min(radius_cells, static_cast<double>(width_ + height_));
  const int reach = static_cast<int>(std::floor(radius)) + 1;
  const std::vector<int> gap = verticalGaps(*this, reach + 1);
  const std::vector<int> half_width = diskHalfWidths(radius, reach);
  // Per row, each column contributes the span its nearest set cell (by row gap) reaches; the
  // spans are summed with a difference array, so the cost is O(cells) whatever the radius.
  std::vector<int> cover(static_cast<size_t>(width_) + 1);
  for (int y = 0; y < height_; ++y) {
    std::fill(cover.begin(), cover.end(), 0);
    const int* row_gap = gap.data() + static_cast<size_t>(y) * static_cast<size_t>(width_);
    for (int x = 0; x < width_; ++x) {
      if (row_gap[x] > reach) continue;
      const int k = half_width[static_cast<size_t>(row_gap[x])];
      if (k < 0) continue;
      ++cover[static_cast<size_t>(std::max(0, x - k))];
      --cover[static_cast<size_t>(std::min(width_, x + k + 1))];
    }
    int running = 0;
    for (int x = 0; x < width_; ++x) {
      running += cover[static_cast<size_t>(x)];
      if (running > 0) out.set(x, y);
    }
  }
  return out;
}

Regions connectedRegions(const Mask& mask, bool eight_connected) {
  Regions regions;
  regions.labels.assign(static_cast<size_t>(mask.size()), 0);
  std::vector<int> stack;
  for (int start = 0; start < mask.size(); ++start) {
    if (!mask.at(start) || regions.labels[static_cast<size_t>(start)] != 0) continue;
    ++regions.count;
    regions.sizes.push_back(
        floodFill(mask, start, regions.count, eight_connected, regions.labels, stack));
  }
  return regions;
}

Mask regionMask(const Regions& regions, int label, int width, int height) {
  Mask out(width, height, false);
  if (regions.labels.size() != static_cast<size_t>(out.size())) {
    throw std::invalid_argument("regionMask: " + std::to_string(regions.labels.size()) +
                                " labels for a " + std::to_string(width) + "x" +
                                std::to_string(height) + " mask");
  }
  for (int i = 0; i < out.size(); ++i) {
    if (regions.labels[static_cast<size_t>(i)] == label && label != 0) out.setAt(i);
  }
  return out;
}

}  // namespace cellguard::geometry
