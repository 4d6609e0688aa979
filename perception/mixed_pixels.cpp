#include "perception/mixed_pixels.hpp"

#include <algorithm>
#include <cstring>

#include "perception/vector_clones.hpp"

namespace cellguard::perception {

namespace {

// Order-keeping 16-bit keys for the minimum over non-zero depths: key(d) = d - 32769 for
// 1 <= d <= 32767, and key(0) = 32767 (above every key of a depth), so the minimum key over a
// window is the nearest depth's key, or key(0) when the window holds no depth. Differences of two
// depths' keys are differences of the depths. Two vector ops (SSE2 has no unsigned 16-bit min).
inline std::int16_t key(std::uint16_t d) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(d - 1u) ^ 0x8000u);
}

// Minimum and maximum by value: std::min's reference semantics make GCC emit a compare and a
// blend for some of them instead of one min or max instruction.
inline std::int16_t lower(std::int16_t a, std::int16_t b) { return b < a ? b : a; }
inline std::int16_t upper(std::int16_t a, std::int16_t b) { return a < b ? b : a; }

// Signed, so that maxima are one SSE2 op; 32768 and more read negative, never the farthest.
inline std::int16_t raw(std::uint16_t d) { return static_cast<std::int16_t>(d); }

// Pixel u's flag from the nearest (as a key) and farthest depth of each window.
inline std::uint8_t flag(std::uint16_t d, std::int16_t h_near, std::int16_t h_far,
                         std::int16_t v_near, std::int16_t v_far, std::int16_t gap) {
  const std::int16_t k = key(d), depth = raw(d);
  const int h = (static_cast<std::int16_t>(k - h_near) > gap) &
                (static_cast<std::int16_t>(h_far - depth) > gap);
  const int v = (static_cast<std::int16_t>(k - v_near) > gap) &
                (static_cast<std::int16_t>(v_far - depth) > gap);
  return static_cast<std::uint8_t>((h | v) & (d != 0));
}

// Pixel u the slow way, with its row window clipped to [0, width).
std::uint8_t flagClipped(const std::uint16_t* const* rows, int width, int u, std::int16_t gap) {
  const std::uint16_t* r = rows[2];
  std::int16_t h_near = key(r[u]), h_far = raw(r[u]);
  for (int k = std::max(0, u - 2); k <= std::min(width - 1, u + 2); ++k) {
    h_near = std::min(h_near, key(r[k]));
    h_far = std::max(h_far, raw(r[k]));
  }
  std::int16_t v_near = key(r[u]), v_far = raw(r[u]);
  for (int k = 0; k < 5; ++k) {
    v_near = std::min(v_near, key(rows[k][u]));
    v_far = std::max(v_far, raw(rows[k][u]));
  }
  return flag(r[u], h_near, h_far, v_near, v_far, gap);
}

}  // namespace

void flagMixedPixels(const std::uint16_t* depth, int width, int height, int v, std::uint16_t gap_mm,
                     std::uint8_t* flags) {
  flagMixedPixels(depth, width, height, v, gap_mm, 0, width - 1, flags);
}

// Built twice, for AVX2 (sixteen 16-bit lanes) and for the baseline x86-64 (SSE2, eight), and
// chosen when the program loads; integer operations only, so both give the same flags.
CELLGUARD_VECTOR_CLONES
void flagMixedPixels(const std::uint16_t* depth, int width, int height, int v, std::uint16_t gap_mm,
                     int first, int last, std::uint8_t* flags) {
  if (width < 1) return;
  std::memset(flags, 0, static_cast<size_t>(width));
  first = std::max(first, 0);
  last = std::min(last, width - 1);
  if (gap_mm == 0 || last < first) return;
  const std::int16_t gap = static_cast<std::int16_t>(std::min<int>(gap_mm, 32767));
  // Rows v-2 .. v+2; a row outside the image is replaced by row v, which changes no minimum or
  // maximum (the window is clipped).
  const std::uint16_t* rows[5];
  for (int k = 0; k < 5; ++k) {
    const int r = v + k - 2;
    rows[k] =
        depth + static_cast<size_t>(r >= 0 && r < height ? r : v) * static_cast<size_t>(width);
  }
  const std::uint16_t *r0 = rows[0], *r1 = rows[1], *r = rows[2], *r3 = rows[3], *r4 = rows[4];
  // One pass, everything in registers and no branches, so that it vectorises (16-bit lanes).
  const int inner_first = std::max(first, 2), inner_last = std::min(last, width - 3);
  for (int u = inner_first; u <= inner_last; ++u) {
    const std::int16_t h_near = lower(lower(lower(key(r[u - 2]), key(r[u - 1])), key(r[u])),
                                      lower(key(r[u + 1]), key(r[u + 2])));
    const std::int16_t h_far = upper(upper(upper(raw(r[u - 2]), raw(r[u - 1])), raw(r[u])),
                                     upper(raw(r[u + 1]), raw(r[u + 2])));
    const std::int16_t v_near =
        lower(lower(lower(key(r0[u]), key(r1[u])), key(r[u])), lower(key(r3[u]), key(r4[u])));
    const std::int16_t v_far =
        upper(upper(upper(raw(r0[u]), raw(r1[u])), raw(r[u])), upper(raw(r3[u]), raw(r4[u])));
    flags[u] = flag(r[u], h_near, h_far, v_near, v_far, gap);
  }
  for (int u = first; u <= std::min(last, inner_first - 1); ++u) {
    flags[u] = flagClipped(rows, width, u, gap);
  }
  for (int u = std::max(first, inner_last + 1); u <= last; ++u) {
    flags[u] = flagClipped(rows, width, u, gap);
  }
}

}  // namespace cellguard::perception
