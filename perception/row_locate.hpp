#pragma once

#include <cstdint>

namespace cellguard::perception {

/// The constants of locateRow(): the camera origin, the grid and the kept box, all in the robot
/// frame [m], and the padded robot body's bounding box.
struct RowLocateParams {
  float cx = 0, cy = 0, cz = 0;        ///< camera origin [m]
  float ox = 0, oy = 0, inv_cell = 1;  ///< grid origin [m] and 1 / cell size [1/m]
  float w = 0, h = 0;                  ///< grid size [cells], as floats
  int width = 0;                       ///< grid width [cells]
  float z_min = 0, z_max = 0;          ///< kept heights [m]
  float lo[3] = {1, 1, 1};             ///< the body's box [m]; lo > hi for no body
  float hi[3] = {0, 0, 0};
};

/// One point's part of locateRow(): the cell of the robot-frame point p [m], or -1 when p lies
/// outside the grid's columns between z_min and z_max (or is NaN); `near_body` is set when p
/// lies in the body's box. The same float operations as locateRow, so the same answers.
inline int locatePoint(const RowLocateParams& k, float px, float py, float pz, bool& near_body) {
  near_body = px >= k.lo[0] && px <= k.hi[0] && py >= k.lo[1] && py <= k.hi[1] && pz >= k.lo[2] &&
              pz <= k.hi[2];
  const float gx = (px - k.ox) * k.inv_cell, gy = (py - k.oy) * k.inv_cell;
  if (!(gx >= 0.0f && gx < k.w && gy >= 0.0f && gy < k.h && pz >= k.z_min && pz <= k.z_max)) {
    return -1;
  }
  return static_cast<int>(gy) * k.width + static_cast<int>(gx);
}

/// Which code locateRow() runs: the best the CPU offers (AVX2 on x86-64 CPUs that have it),
/// the baseline vector build (SSE2 on x86-64), or one pixel at a time. All give the same results;
/// tests run each.
enum class LocateUnit { kBest, kBaseline, kScalar };

/// Part of steps 1-3: for the pixels u in [first, last] of one image row, the point
/// p = c + (depth[u] / 1000) · ray[u] and where it falls. cells[u] is p's grid cell, or -1 when
/// candidate[u] is 0 (the caller's own reasons to drop the pixel: depth out of reach, mixed) or
/// p lies outside the grid's columns between z_min and z_max; heights[u] = p.z;
/// near_body[u] = -1 when p lies in the body's box, else 0. The float operations are those of
/// Deprojector and Rasteriser::Pass, in the same order, so the results are theirs bit for bit;
/// several pixels at a time with GCC's vectors. The grid must have fewer than 2^24 cells
/// (Rasteriser checks this).
void locateRow(const RowLocateParams& k, const std::uint16_t* depth, const float* ray_x,
               const float* ray_y, const float* ray_z, const std::int32_t* candidate, int first,
               int last, int* cells, float* heights, std::int32_t* near_body,
               LocateUnit unit = LocateUnit::kBest);

/// True when LocateUnit::kBest runs the AVX2 build on this CPU.
bool locateUsesAvx2();

}  // namespace cellguard::perception
