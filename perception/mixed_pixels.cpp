#include "perception/mixed_pixels.hpp"

#include <algorithm>
#include <cstring>

namespace cellguard::perception {

namespace {

constexpr int kMaxWidth = 4096;
constexpr std::int16_t kNone = 32767;  // "no depth" for a running minimum

// Written as plain loops over int16 lanes so that the compiler vectorises them (SSE2 has signed
// 16-bit min and max); depths stay far below 32768 mm.
inline std::int16_t low(std::uint16_t d) { return d == 0 ? kNone : static_cast<std::int16_t>(d); }

}  // namespace

void flagMixedPixels(const std::uint16_t* depth, int width, int height, int v, std::uint16_t gap_mm,
                     std::uint8_t* flags) {
  std::memset(flags, 0, static_cast<size_t>(width));
  if (gap_mm == 0 || width > kMaxWidth || width < 1) return;
  const std::uint16_t* row = depth + static_cast<size_t>(v) * static_cast<size_t>(width);
  const std::int16_t gap = static_cast<std::int16_t>(std::min<int>(gap_mm, kNone));
  // Column window: rows v-2 .. v+2, clipped.
  alignas(32) std::int16_t vlo[kMaxWidth], vhi[kMaxWidth];
  for (int u = 0; u < width; ++u) {
    vlo[u] = low(row[u]);
    vhi[u] = static_cast<std::int16_t>(row[u]);
  }
  for (int r = std::max(0, v - 2); r <= std::min(height - 1, v + 2); ++r) {
    if (r == v) continue;
    const std::uint16_t* other = depth + static_cast<size_t>(r) * static_cast<size_t>(width);
    for (int u = 0; u < width; ++u) {
      vlo[u] = std::min(vlo[u], low(other[u]));
      vhi[u] = std::max(vhi[u], static_cast<std::int16_t>(other[u]));
    }
  }
  // Row window: fixed offsets inside, clipped at the two ends.
  alignas(32) std::int16_t hlo[kMaxWidth], hhi[kMaxWidth];
  for (int u = 2; u + 2 < width; ++u) {
    hlo[u] = std::min(std::min(std::min(low(row[u - 2]), low(row[u - 1])), low(row[u])),
                      std::min(low(row[u + 1]), low(row[u + 2])));
    hhi[u] = static_cast<std::int16_t>(std::max(std::max(std::max(row[u - 2], row[u - 1]), row[u]),
                                                std::max(row[u + 1], row[u + 2])));
  }
  for (const int u : {0, 1, width - 2, width - 1}) {
    if (u < 0 || u >= width || (u >= 2 && u + 2 < width)) continue;
    hlo[u] = kNone;
    hhi[u] = 0;
    for (int k = std::max(0, u - 2); k <= std::min(width - 1, u + 2); ++k) {
      hlo[u] = std::min(hlo[u], low(row[k]));
      hhi[u] = std::max(hhi[u], static_cast<std::int16_t>(row[k]));
    }
  }
  // 16-bit lanes and no short-circuits, so that this loop vectorises too (no overflow: all
  // values lie in [0, 32767]).
  for (int u = 0; u < width; ++u) {
    const std::int16_t d = static_cast<std::int16_t>(row[u]);
    const std::int16_t a = static_cast<std::int16_t>(d - hlo[u]);
    const std::int16_t b = static_cast<std::int16_t>(hhi[u] - d);
    const std::int16_t c = static_cast<std::int16_t>(d - vlo[u]);
    const std::int16_t e = static_cast<std::int16_t>(vhi[u] - d);
    const int between = ((a > gap) & (b > gap)) | ((c > gap) & (e > gap));
    flags[u] = static_cast<std::uint8_t>(between & (d != 0));
  }
}

}  // namespace cellguard::perception
