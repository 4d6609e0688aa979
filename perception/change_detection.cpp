#include "perception/change_detection.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "perception/vector_clones.hpp"

namespace cellguard::perception {

namespace {

// One loop per case, branch-free with quiet comparisons (a comparison that may trap on NaN
// keeps the compiler from if-converting), so that both vectorise; built for AVX2 and for the
// baseline, chosen when the program loads (the same float operations, so the same results).
// Restrict: the arrays are distinct.
template <bool kWithObserved>
CELLGUARD_VECTOR_CLONES int markChangesLoop(const float* __restrict model,
                                            const float* __restrict current, float tau,
                                            const std::uint8_t* __restrict observed,
                                            std::uint8_t* __restrict changed, size_t n) {
  int count = 0;
  for (size_t c = 0; c < n; ++c) {
    const float now = current[c];
    const float rise = now - model[c];
    // NaN in `now` fails both tests; NaN in the model with a valid `now` must count as a change.
    // A never-observed cell's model is an upper bound: only a rise of τ above it is a change.
    const bool moved = !std::isless(std::abs(rise), tau);
    const bool rose = !std::isless(rise, tau);
    const bool is_changed =
        !std::isunordered(now, now) & (kWithObserved && !observed[c] ? rose : moved);
    changed[c] = is_changed ? 1 : 0;
    count += is_changed ? 1 : 0;
  }
  return count;
}

}  // namespace

int markChanges(const std::vector<float>& model, const std::vector<float>& current, float tau,
                std::vector<std::uint8_t>& changed, const std::vector<std::uint8_t>* observed) {
  const size_t n = current.size();
  changed.resize(n);
  if (observed) {
    return markChangesLoop<true>(model.data(), current.data(), tau, observed->data(),
                                 changed.data(), n);
  }
  return markChangesLoop<false>(model.data(), current.data(), tau, nullptr, changed.data(), n);
}

namespace {

// The opening works on the mask packed to one bit per cell, `words` 64-bit words per row (cell x
// is bit x % 64 of word x / 64; bits past the row's end stay 0), so that each operation covers
// 64 cells. The words live in the caller's byte scratch, read and written through memcpy.
struct BitRows {
  std::uint8_t* bytes;
  int words;

  std::uint64_t get(int row, int j) const {
    std::uint64_t v;
    std::memcpy(&v, bytes + 8 * (static_cast<size_t>(row) * words + j), sizeof v);
    return v;
  }
  void put(int row, int j, std::uint64_t v) {
    std::memcpy(bytes + 8 * (static_cast<size_t>(row) * words + j), &v, sizeof v);
  }
};

constexpr std::uint64_t kByteLsb = 0x0101010101010101ull;

// Eight cells (bytes, nonzero = set) to eight bits, the byte at the lowest address to bit 0.
std::uint64_t packEight(std::uint64_t v) {
  const std::uint64_t low7 = 0x7f7f7f7f7f7f7f7full;
  const std::uint64_t set = ((((v & low7) + low7) | v) >> 7) & kByteLsb;
  return (set * 0x0102040810204080ull) >> 56;
}

// The inverse: eight bits to eight 0/1 bytes.
struct Spread {
  std::uint64_t bytes[256];
  Spread() {
    for (unsigned b = 0; b < 256; ++b) {
      bytes[b] = 0;
      for (unsigned i = 0; i < 8; ++i)
        bytes[b] |= static_cast<std::uint64_t>((b >> i) & 1u) << (8 * i);
    }
  }
};

std::uint64_t fromBytes(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// The rows are `height` rows of `width` cells, `stride` cells apart in `mask`.
CELLGUARD_VECTOR_CLONES
void pack(const std::uint8_t* mask, int stride, int width, int height, BitRows& m) {
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = mask + static_cast<size_t>(y) * static_cast<size_t>(stride);
    for (int j = 0; j < m.words; ++j) {
      const int x0 = 64 * j, x1 = std::min(width, x0 + 64);
      std::uint64_t word = 0;
      int x = x0;
      for (; x + 8 <= x1; x += 8) word |= packEight(fromBytes(row + x)) << (x - x0);
      for (; x < x1; ++x) word |= static_cast<std::uint64_t>(row[x] != 0) << (x - x0);
      m.put(y, j, word);
    }
  }
}

// Writes the bits back as 0/1 bytes; returns the number of set cells. `kept_rows` (when given)
// receives the first and one past the last row with a set cell ({0, 0} for none).
CELLGUARD_VECTOR_CLONES
int unpack(const BitRows& m, int stride, int width, int height, std::uint8_t* mask,
           std::pair<int, int>* kept_rows) {
  static const Spread spread;
  int count = 0, first = -1, last = -1;
  for (int y = 0; y < height; ++y) {
    std::uint8_t* row = mask + static_cast<size_t>(y) * static_cast<size_t>(stride);
    int row_count = 0;
    for (int j = 0; j < m.words; ++j) {
      const std::uint64_t word = m.get(y, j);
      row_count += __builtin_popcountll(word);
      const int x0 = 64 * j, x1 = std::min(width, x0 + 64);
      for (int x = x0; x < x1; x += 8) {
        const std::uint64_t v = spread.bytes[(word >> (x - x0)) & 0xffu];
        std::memcpy(row + x, &v, static_cast<size_t>(std::min(8, x1 - x)));
      }
    }
    count += row_count;
    if (row_count > 0) {
      if (first < 0) first = y;
      last = y;
    }
  }
  if (kept_rows) *kept_rows = first < 0 ? std::pair<int, int>{0, 0} : std::pair{first, last + 1};
  return count;
}

// Bit x of the result is bit x + s of the row (s >= 0; past the row's end reads 0).
std::uint64_t bitsFrom(const BitRows& m, int row, int j, int s) {
  const int q = j + s / 64, r = s % 64;
  const std::uint64_t lo = q < m.words ? m.get(row, q) : 0;
  if (r == 0) return lo;
  const std::uint64_t hi = q + 1 < m.words ? m.get(row, q + 1) : 0;
  return (lo >> r) | (hi << (64 - r));
}

// Bit x of the result is bit x - s of the row (s >= 0; before x = 0 reads 0).
std::uint64_t bitsBefore(const BitRows& m, int row, int j, int s) {
  const int q = j - s / 64, r = s % 64;
  const std::uint64_t hi = q >= 0 ? m.get(row, q) : 0;
  if (r == 0) return hi;
  const std::uint64_t lo = q >= 1 ? m.get(row, q - 1) : 0;
  return (hi << r) | (lo >> (64 - r));
}

// Opening = erosion to the anchors (top-left cells) of the wholly set k × k squares, then
// dilation back to their cells. Each step runs in place, in the order in which every word is
// read before it is overwritten.
CELLGUARD_VECTOR_CLONES
void open(BitRows& m, int height, int k) {
  for (int y = 0; y < height; ++y) {
    for (int j = 0; j < m.words; ++j) {
      std::uint64_t v = m.get(y, j);
      for (int s = 1; s < k; ++s) v &= bitsFrom(m, y, j, s);
      m.put(y, j, v);
    }
  }
  for (int y = 0; y < height; ++y) {
    for (int j = 0; j < m.words; ++j) {
      std::uint64_t v = y + k <= height ? m.get(y, j) : 0;
      for (int s = 1; s < k && v != 0; ++s) v &= m.get(y + s, j);
      m.put(y, j, v);
    }
  }
  for (int y = 0; y < height; ++y) {
    for (int j = m.words - 1; j >= 0; --j) {
      std::uint64_t v = m.get(y, j);
      for (int s = 1; s < k; ++s) v |= bitsBefore(m, y, j, s);
      m.put(y, j, v);
    }
  }
  for (int y = height - 1; y >= 0; --y) {
    for (int j = 0; j < m.words; ++j) {
      std::uint64_t v = m.get(y, j);
      for (int s = 1; s < k && s <= y; ++s) v |= m.get(y - s, j);
      m.put(y, j, v);
    }
  }
}

}  // namespace

int keepWideChanges(std::vector<std::uint8_t>& changed, int width, int height, int k,
                    std::vector<std::uint8_t>& scratch) {
  return keepWideChanges(changed, width, height, k, {0, 0, width, height}, scratch);
}

int keepWideChanges(std::vector<std::uint8_t>& changed, int width, int height, int k,
                    const geometry::CellBox& box, std::vector<std::uint8_t>& scratch,
                    std::pair<int, int>* kept_rows) {
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  if (kept_rows) *kept_rows = {0, height};
  if (k <= 1 || changed.size() != n) {
    int count = 0;
    for (const std::uint8_t v : changed) count += v;
    return count;
  }
  // Clipped to the grid; every set cell lies in it, so every k × k square of set cells does,
  // and the opening of the box is the opening of the whole grid.
  const int x0 = std::max(0, box.x0), y0 = std::max(0, box.y0);
  const int bw = std::min(width, box.x1) - x0, bh = std::min(height, box.y1) - y0;
  if (bw <= 0 || bh <= 0) {
    if (kept_rows) *kept_rows = {0, 0};
    return 0;
  }
  std::uint8_t* corner = changed.data() + static_cast<size_t>(y0) * static_cast<size_t>(width) +
                         static_cast<size_t>(x0);
  if (bw < k || bh < k) {  // no k × k square fits
    for (int y = 0; y < bh; ++y) {
      std::memset(corner + static_cast<size_t>(y) * static_cast<size_t>(width), 0,
                  static_cast<size_t>(bw));
    }
    if (kept_rows) *kept_rows = {0, 0};
    return 0;
  }
  const int words = (bw + 63) / 64;
  scratch.resize(8 * static_cast<size_t>(words) * static_cast<size_t>(bh));
  BitRows m{scratch.data(), words};
  pack(corner, width, bw, bh, m);
  open(m, bh, k);
  const int count = unpack(m, width, bw, bh, corner, kept_rows);
  if (kept_rows && count > 0) *kept_rows = {kept_rows->first + y0, kept_rows->second + y0};
  return count;
}

}  // namespace cellguard::perception
