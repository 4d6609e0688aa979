#include "perception/row_locate.hpp"

#include <cmath>
#include <cstring>

namespace cellguard::perception {

namespace {

void locateScalar(const RowLocateParams& k, const std::uint16_t* d, const float* rx,
                  const float* ry, const float* rz, const std::int32_t* candidate, int first,
                  int last, int* cells, float* heights, std::int32_t* near_body) {
  for (int u = first; u <= last; ++u) {
    const float s = static_cast<float>(d[u]) * 0.001f;
    const float px = k.cx + s * rx[u], py = k.cy + s * ry[u], pz = k.cz + s * rz[u];
    bool near = false;
    const int cell = locatePoint(k, px, py, pz, near);
    cells[u] = candidate[u] != 0 ? cell : -1;
    heights[u] = pz;
    near_body[u] = near ? -1 : 0;
  }
}

#if defined(__GNUC__)
// Several pixels at a time in GCC's portable vectors: eight for AVX2, four for the baseline
// (SSE2 on x86-64); the build is chosen at run time (useAvx2). Neither contracts a multiply and
// an add (-ffp-contract=off, and AVX2 alone has no FMA). The helpers below pass vectors by
// value; they are internal to this file and inlined, so GCC's note that AVX changes how such
// vectors are passed between functions does not apply (CMakeLists.txt turns it off here).

// N lanes: 8 for AVX2 (one register per vector), 4 for the baseline (one SSE2 register: wider
// vectors than the CPU's are split by the compiler, slowly).
template <int N>
struct Lanes {
  typedef float F __attribute__((vector_size(4 * N)));
  typedef std::int32_t I __attribute__((vector_size(4 * N)));
  typedef std::uint16_t U16 __attribute__((vector_size(2 * N)));
};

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

template <typename F>
inline F splat(float x) {
  return F{} + x;
}

// The kernel, N pixels per step, inlined into one function per instruction set below. The
// constants are splatted once, before the loop: read through `k` in the loop, they would be
// reloaded after every store (the stores could alias them).
template <int N>
inline __attribute__((always_inline)) int locateVector(const RowLocateParams& k,
                                                       const std::uint16_t* d, const float* rx,
                                                       const float* ry, const float* rz,
                                                       const std::int32_t* candidate, int first,
                                                       int last, int* cells, float* heights,
                                                       std::int32_t* near_body) {
  using F = typename Lanes<N>::F;
  using I = typename Lanes<N>::I;
  const F zero{}, w_top = splat<F>(std::nextafter(k.w, 0.0f));
  const F h_top = splat<F>(std::nextafter(k.h, 0.0f));
  const F width = splat<F>(static_cast<float>(k.width)), mm = splat<F>(0.001f);
  const F cx = splat<F>(k.cx), cy = splat<F>(k.cy), cz = splat<F>(k.cz);
  const F ox = splat<F>(k.ox), oy = splat<F>(k.oy), inv_cell = splat<F>(k.inv_cell);
  const F w = splat<F>(k.w), h = splat<F>(k.h), z_min = splat<F>(k.z_min);
  const F z_max = splat<F>(k.z_max);
  const F lo_x = splat<F>(k.lo[0]), lo_y = splat<F>(k.lo[1]), lo_z = splat<F>(k.lo[2]);
  const F hi_x = splat<F>(k.hi[0]), hi_y = splat<F>(k.hi[1]), hi_z = splat<F>(k.hi[2]);
  int u = first;
  for (; u + N - 1 <= last; u += N) {
    const F s = __builtin_convertvector(load<typename Lanes<N>::U16>(d + u), F) * mm;
    const F px = cx + s * load<F>(rx + u);
    const F py = cy + s * load<F>(ry + u);
    const F pz = cz + s * load<F>(rz + u);
    const F gx = (px - ox) * inv_cell;
    const F gy = (py - oy) * inv_cell;
    const I kept = (gx >= zero) & (gx < w) & (gy >= zero) & (gy < h) & (pz >= z_min) &
                   (pz <= z_max) & (load<I>(candidate + u) != 0);
    // Clamped before the conversions; iy · width + ix in floats is exact below 2^24 cells.
    const F clamped_x = gx < zero ? zero : (gx > w_top ? w_top : gx);
    const F clamped_y = gy < zero ? zero : (gy > h_top ? h_top : gy);
    const F ix = __builtin_convertvector(__builtin_convertvector(clamped_x, I), F);
    const F iy = __builtin_convertvector(__builtin_convertvector(clamped_y, I), F);
    const I cell = __builtin_convertvector(iy * width + ix, I);
    store((cell & kept) | ~kept, cells + u);
    store(pz, heights + u);
    store((px >= lo_x) & (px <= hi_x) & (py >= lo_y) & (py <= hi_y) & (pz >= lo_z) & (pz <= hi_z),
          near_body + u);
  }
  return u;
}

int locateBaseline(const RowLocateParams& k, const std::uint16_t* d, const float* rx,
                   const float* ry, const float* rz, const std::int32_t* candidate, int first,
                   int last, int* cells, float* heights, std::int32_t* near_body) {
  return locateVector<4>(k, d, rx, ry, rz, candidate, first, last, cells, heights, near_body);
}

#if defined(__x86_64__)
#define CELLGUARD_HAVE_AVX2_LOCATE 1
__attribute__((target("avx2"))) int locateAvx2(const RowLocateParams& k, const std::uint16_t* d,
                                               const float* rx, const float* ry, const float* rz,
                                               const std::int32_t* candidate, int first, int last,
                                               int* cells, float* heights,
                                               std::int32_t* near_body) {
  return locateVector<8>(k, d, rx, ry, rz, candidate, first, last, cells, heights, near_body);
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
               const float* ray_y, const float* ray_z, const std::int32_t* candidate, int first,
               int last, int* cells, float* heights, std::int32_t* near_body, LocateUnit unit) {
#if defined(__GNUC__)
  if (unit == LocateUnit::kBest && useAvx2()) {
#if defined(CELLGUARD_HAVE_AVX2_LOCATE)
    first = locateAvx2(k, depth, ray_x, ray_y, ray_z, candidate, first, last, cells, heights,
                       near_body);
#endif
  } else if (unit != LocateUnit::kScalar) {
    first = locateBaseline(k, depth, ray_x, ray_y, ray_z, candidate, first, last, cells, heights,
                           near_body);
  }
#endif
  locateScalar(k, depth, ray_x, ray_y, ray_z, candidate, first, last, cells, heights, near_body);
}

bool locateUsesAvx2() { return useAvx2(); }

}  // namespace cellguard::perception
