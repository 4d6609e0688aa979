#include "perception/row_locate.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

#if defined(__SSE2__)
// Four bytes of flags as four 32-bit lanes, all ones where the byte is not 0.
inline __m128i byteFlags(const std::uint8_t* p) {
  std::int32_t word;
  std::memcpy(&word, p, sizeof word);
  const __m128i zero = _mm_setzero_si128();
  const __m128i bytes = _mm_cvtsi32_si128(word);
  const __m128i lanes = _mm_unpacklo_epi16(_mm_unpacklo_epi8(bytes, zero), zero);
  return _mm_xor_si128(_mm_cmpeq_epi32(lanes, zero), _mm_set1_epi32(-1));
}

inline __m128 within(__m128 x, float lo, float hi) {
  return _mm_and_ps(_mm_cmpge_ps(x, _mm_set1_ps(lo)), _mm_cmple_ps(x, _mm_set1_ps(hi)));
}

int locateSse2(const RowLocateParams& k, const std::uint16_t* d, const float* rx, const float* ry,
               const float* rz, const std::uint8_t* keep, const std::uint8_t* mixed, int first,
               int last, int* cells, float* heights, std::int32_t* near_body) {
  const __m128 mm = _mm_set1_ps(0.001f), zero = _mm_setzero_ps();
  const __m128 w = _mm_set1_ps(k.w), h = _mm_set1_ps(k.h);
  const __m128 w_top = _mm_set1_ps(std::nextafter(k.w, 0.0f));
  const __m128 h_top = _mm_set1_ps(std::nextafter(k.h, 0.0f));
  const __m128 width = _mm_set1_ps(static_cast<float>(k.width));
  const __m128i none = _mm_set1_epi32(-1);
  int u = first;
  for (; u + 3 <= last; u += 4) {
    const __m128i depth16 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(d + u));
    const __m128 s =
        _mm_mul_ps(_mm_cvtepi32_ps(_mm_unpacklo_epi16(depth16, _mm_setzero_si128())), mm);
    const __m128 px = _mm_add_ps(_mm_set1_ps(k.cx), _mm_mul_ps(s, _mm_loadu_ps(rx + u)));
    const __m128 py = _mm_add_ps(_mm_set1_ps(k.cy), _mm_mul_ps(s, _mm_loadu_ps(ry + u)));
    const __m128 pz = _mm_add_ps(_mm_set1_ps(k.cz), _mm_mul_ps(s, _mm_loadu_ps(rz + u)));
    const __m128 gx = _mm_mul_ps(_mm_sub_ps(px, _mm_set1_ps(k.ox)), _mm_set1_ps(k.inv_cell));
    const __m128 gy = _mm_mul_ps(_mm_sub_ps(py, _mm_set1_ps(k.oy)), _mm_set1_ps(k.inv_cell));
    const __m128 in_grid = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(gx, zero), _mm_cmplt_ps(gx, w)),
                                      _mm_and_ps(_mm_cmpge_ps(gy, zero), _mm_cmplt_ps(gy, h)));
    const __m128i kept =
        _mm_and_si128(_mm_castps_si128(_mm_and_ps(in_grid, within(pz, k.z_min, k.z_max))),
                      _mm_andnot_si128(byteFlags(mixed + u), byteFlags(keep + u)));
    // iy · width + ix in floats: exact, as both and the sum stay below 2^24.
    const __m128 ix = _mm_cvtepi32_ps(_mm_cvttps_epi32(_mm_min_ps(_mm_max_ps(gx, zero), w_top)));
    const __m128 iy = _mm_cvtepi32_ps(_mm_cvttps_epi32(_mm_min_ps(_mm_max_ps(gy, zero), h_top)));
    const __m128i cell = _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(iy, width), ix));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(cells + u),
                     _mm_or_si128(_mm_and_si128(kept, cell), _mm_andnot_si128(kept, none)));
    _mm_storeu_ps(heights + u, pz);
    const __m128 body =
        _mm_and_ps(_mm_and_ps(within(px, k.lo[0], k.hi[0]), within(py, k.lo[1], k.hi[1])),
                   within(pz, k.lo[2], k.hi[2]));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(near_body + u), _mm_castps_si128(body));
  }
  return u;
}
#endif

}  // namespace

void locateRow(const RowLocateParams& k, const std::uint16_t* depth, const float* ray_x,
               const float* ray_y, const float* ray_z, const std::uint8_t* keep,
               const std::uint8_t* mixed, int first, int last, int* cells, float* heights,
               std::int32_t* near_body) {
#if defined(__SSE2__)
  first = locateSse2(k, depth, ray_x, ray_y, ray_z, keep, mixed, first, last, cells, heights,
                     near_body);
#endif
  locateScalar(k, depth, ray_x, ray_y, ray_z, keep, mixed, first, last, cells, heights, near_body);
}

}  // namespace cellguard::perception
