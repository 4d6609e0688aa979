#include "perception/row_locate.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace cellguard::perception {

namespace {

void locateScalar(const RowLocateParams& k, const std::uint16_t* d, const float* rx,
                  const float* ry, const float* rz, const std::uint8_t* keep,
                  const std::uint8_t* mixed, int first, int last, int* cells, float* heights,
                  std::int32_t* near_body) {
  const float w_top = std::nextafter(k.w, 0.0f), h_top = std::nextafter(k.h, 0.0f);
  for (int u = first; u <= last; ++u) {
    const float s = static_cast<float>(d[u]) * 0.001f;
    const float px = k.cx + s * rx[u], py = k.cy + s * ry[u], pz = k.cz + s * rz[u];
    const float gx = (px - k.ox) * k.inv_cell, gy = (py - k.oy) * k.inv_cell;
    const bool kept = keep[u] && !mixed[u] && gx >= 0.0f && gx < k.w && gy >= 0.0f && gy < k.h &&
                      pz >= k.z_min && pz <= k.z_max;
    // Clamped before the conversion, which is undefined for floats outside int's range.
    const int cell = static_cast<int>(std::clamp(gy, 0.0f, h_top)) * k.width +
                     static_cast<int>(std::clamp(gx, 0.0f, w_top));
    cells[u] = kept ? cell : -1;
    heights[u] = pz;
    near_body[u] = (px >= k.lo[0] && px <= k.hi[0] && py >= k.lo[1] && py <= k.hi[1] &&
                    pz >= k.lo[2] && pz <= k.hi[2])
                       ? -1
                       : 0;
  }
}

#if defined(__GNUC__)
// Eight pixels at a time in GCC's portable vectors. Built for AVX2 (one 8-lane register per
// vector) and for the baseline (two SSE2 registers on x86-64), chosen when the program loads.
// Neither build contracts a multiply and an add (-ffp-contract=off, and AVX2 alone has no FMA).
// The helpers below pass 8-lane vectors by value; they are internal to this file and inlined,
// so the note that AVX changes how such vectors are passed between functions does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"
using F8 = float __attribute__((vector_size(32)));
using I8 = std::int32_t __attribute__((vector_size(32)));
using U16x8 = std::uint16_t __attribute__((vector_size(16)));
using U8x8 = std::uint8_t __attribute__((vector_size(8)));

template <typename V, typename T>
inline V load(const T* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <typename V>
inline void store(V v, void* p) {
  std::memcpy(p, &v, sizeof v);
}

inline F8 splat(float x) { return F8{} + x; }

inline I8 within(F8 x, float lo, float hi) { return (x >= splat(lo)) & (x <= splat(hi)); }

// The kernel, inlined into one function per instruction set below.
inline __attribute__((always_inline)) int locateVector(
    const RowLocateParams& k, const std::uint16_t* d, const float* rx, const float* ry,
    const float* rz, const std::uint8_t* keep, const std::uint8_t* mixed, int first, int last,
    int* cells, float* heights, std::int32_t* near_body) {
  const F8 zero{}, w_top = splat(std::nextafter(k.w, 0.0f));
  const F8 h_top = splat(std::nextafter(k.h, 0.0f)), width = splat(static_cast<float>(k.width));
  int u = first;
  for (; u + 7 <= last; u += 8) {
    const F8 s = __builtin_convertvector(load<U16x8>(d + u), F8) * splat(0.001f);
    const F8 px = splat(k.cx) + s * load<F8>(rx + u);
    const F8 py = splat(k.cy) + s * load<F8>(ry + u);
    const F8 pz = splat(k.cz) + s * load<F8>(rz + u);
    const F8 gx = (px - splat(k.ox)) * splat(k.inv_cell);
    const F8 gy = (py - splat(k.oy)) * splat(k.inv_cell);
    const I8 flags_on = __builtin_convertvector(load<U8x8>(keep + u), I8) != 0;
    const I8 mixed_on = __builtin_convertvector(load<U8x8>(mixed + u), I8) != 0;
    const I8 kept = (gx >= zero) & (gx < splat(k.w)) & (gy >= zero) & (gy < splat(k.h)) &
                    within(pz, k.z_min, k.z_max) & flags_on & ~mixed_on;
    // Clamped before the conversions; iy · width + ix in floats is exact below 2^24 cells.
    const F8 cx = gx < zero ? zero : (gx > w_top ? w_top : gx);
    const F8 cy = gy < zero ? zero : (gy > h_top ? h_top : gy);
    const F8 ix = __builtin_convertvector(__builtin_convertvector(cx, I8), F8);
    const F8 iy = __builtin_convertvector(__builtin_convertvector(cy, I8), F8);
    const I8 cell = __builtin_convertvector(iy * width + ix, I8);
    store((cell & kept) | ~kept, cells + u);
    store(pz, heights + u);
    store(
        within(px, k.lo[0], k.hi[0]) & within(py, k.lo[1], k.hi[1]) & within(pz, k.lo[2], k.hi[2]),
        near_body + u);
  }
  return u;
}

int locateBaseline(const RowLocateParams& k, const std::uint16_t* d, const float* rx,
                   const float* ry, const float* rz, const std::uint8_t* keep,
                   const std::uint8_t* mixed, int first, int last, int* cells, float* heights,
                   std::int32_t* near_body) {
  return locateVector(k, d, rx, ry, rz, keep, mixed, first, last, cells, heights, near_body);
}

#if defined(__x86_64__)
#define CELLGUARD_HAVE_AVX2_LOCATE 1
__attribute__((target("avx2"))) int locateAvx2(const RowLocateParams& k, const std::uint16_t* d,
                                               const float* rx, const float* ry, const float* rz,
                                               const std::uint8_t* keep, const std::uint8_t* mixed,
                                               int first, int last, int* cells, float* heights,
                                               std::int32_t* near_body) {
  return locateVector(k, d, rx, ry, rz, keep, mixed, first, last, cells, heights, near_body);
}
#endif
#endif

bool useAvx2() {
#if defined(CELLGUARD_HAVE_AVX2_LOCATE)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
#else
  return false;
#endif
}

}  // namespace

void locateRow(const RowLocateParams& k, const std::uint16_t* depth, const float* ray_x,
               const float* ray_y, const float* ray_z, const std::uint8_t* keep,
               const std::uint8_t* mixed, int first, int last, int* cells, float* heights,
               std::int32_t* near_body, LocateUnit unit) {
#if defined(__GNUC__)
  if (unit == LocateUnit::kBest && useAvx2()) {
#if defined(CELLGUARD_HAVE_AVX2_LOCATE)
    first = locateAvx2(k, depth, ray_x, ray_y, ray_z, keep, mixed, first, last, cells, heights,
                       near_body);
#endif
  } else if (unit != LocateUnit::kScalar) {
    first = locateBaseline(k, depth, ray_x, ray_y, ray_z, keep, mixed, first, last, cells, heights,
                           near_body);
  }
#endif
  locateScalar(k, depth, ray_x, ray_y, ray_z, keep, mixed, first, last, cells, heights, near_body);
}

bool locateUsesAvx2() { return useAvx2(); }

}  // namespace cellguard::perception
