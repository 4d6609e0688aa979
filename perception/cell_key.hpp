#pragma once

// Private to perception/: the rasteriser's per-cell key, a cell's highest point so far and its
// pixel packed into one 64-bit word, so that keeping the highest point of a cell is one load, one
// unsigned max and one store per pixel (the hot loop of steps 1-3).

#include <cstdint>
#include <cstring>

namespace cellguard::perception {

/// The key of a point at height z [m] (finite) seen by pixel i >= 0. Keys order as (z, -i): the
/// greater key is the higher point, and of two at the same height the one of the lower pixel
/// index. The high word is z's bits made to order as unsigned integers (sign bit set: all bits
/// flipped; clear: the sign bit set); the low word is ~i. 0 is below every key: no point yet.
inline std::uint64_t cellKey(float z, int i) {
  std::uint32_t bits;
  std::memcpy(&bits, &z, sizeof bits);
  const std::uint32_t ordered = (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
  return (static_cast<std::uint64_t>(ordered) << 32) | ~static_cast<std::uint32_t>(i);
}

/// The height [m] of a key; NaN for the empty key 0.
inline float keyHeight(std::uint64_t key) {
  const auto ordered = static_cast<std::uint32_t>(key >> 32);
  const std::uint32_t bits = (ordered & 0x80000000u) ? (ordered & 0x7fffffffu) : ~ordered;
  float z;
  std::memcpy(&z, &bits, sizeof z);
  return z;
}

/// The pixel index of a key; -1 for the empty key 0.
inline int keyPixel(std::uint64_t key) {
  return static_cast<int>(~static_cast<std::uint32_t>(key));
}

}  // namespace cellguard::perception
