// Part of steps 1-3: locateRow, in each of its builds, against the contract written out here.

#include "perception/row_locate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace cellguard::perception {
namespace {

// One image row of random rays and depths, seen from a camera 2 m over a 1.2 × 0.9 m grid of
// 1 cm cells: depths from 0 to 4 m put points below, inside and above the kept box and off the
// grid on every side, and the body's box holds part of them.
struct Row {
  RowLocateParams k;
  std::vector<std::uint16_t> depth;
  std::vector<float> rx, ry, rz;
  std::vector<std::int32_t> candidate;  // -1 or 0
};

Row randomRow(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> lateral(-0.5f, 0.5f);
  std::uniform_int_distribution<int> mm(0, 4000), coin(0, 9);
  Row r;
  r.k.cx = 0.6f, r.k.cy = 0.45f, r.k.cz = 2.0f;
  r.k.ox = 0.0f, r.k.oy = 0.0f, r.k.inv_cell = 100.0f;
  r.k.w = 120.0f, r.k.h = 90.0f, r.k.width = 120;
  r.k.z_min = -0.05f, r.k.z_max = 1.0f;
  const float lo[3] = {0.2f, 0.1f, 0.0f}, hi[3] = {1.0f, 0.8f, 1.2f};
  for (int a = 0; a < 3; ++a) r.k.lo[a] = lo[a], r.k.hi[a] = hi[a];
  for (int u = 0; u < n; ++u) {
    r.depth.push_back(static_cast<std::uint16_t>(mm(rng)));
    r.rx.push_back(lateral(rng));
    r.ry.push_back(lateral(rng));
    r.rz.push_back(-1.0f);
    r.candidate.push_back(coin(rng) < 8 ? -1 : 0);
  }
  return r;
}

// The contract, pixel by pixel.
struct Expected {
  int cell;
  float height;
  std::int32_t near_body;
};

Expected expected(const Row& r, int u) {
  const RowLocateParams& k = r.k;
  const float s = static_cast<float>(r.depth[static_cast<size_t>(u)]) * 0.001f;
  const float p[3] = {k.cx + s * r.rx[static_cast<size_t>(u)],
                      k.cy + s * r.ry[static_cast<size_t>(u)],
                      k.cz + s * r.rz[static_cast<size_t>(u)]};
  const float gx = (p[0] - k.ox) * k.inv_cell, gy = (p[1] - k.oy) * k.inv_cell;
  const bool kept = r.candidate[static_cast<size_t>(u)] != 0 && gx >= 0.0f && gx < k.w &&
                    gy >= 0.0f && gy < k.h && p[2] >= k.z_min && p[2] <= k.z_max;
  bool body = true;
  for (int a = 0; a < 3; ++a) body = body && p[a] >= k.lo[a] && p[a] <= k.hi[a];
  return {kept ? static_cast<int>(gy) * k.width + static_cast<int>(gx) : -1, p[2], body ? -1 : 0};
}

TEST(LocateRow, EveryBuildMeetsTheContractBitForBit) {
  const int n = 517;  // not a multiple of 8: every build's last pixels go one at a time
  int kept = 0, dropped = 0, near = 0;
  for (const LocateUnit unit : {LocateUnit::kBest, LocateUnit::kBaseline, LocateUnit::kScalar}) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
      const Row r = randomRow(seed, n);
      // A range that starts and ends off the vector width, as a row's pixels in reach do.
      const int first = static_cast<int>(seed % 7), last = n - 1 - static_cast<int>(seed % 5);
      std::vector<int> cells(static_cast<size_t>(n), 12345);
      std::vector<float> heights(static_cast<size_t>(n), 0.0f);
      std::vector<std::int32_t> near_body(static_cast<size_t>(n), 7);
      locateRow(r.k, r.depth.data(), r.rx.data(), r.ry.data(), r.rz.data(), r.candidate.data(),
                first, last, cells.data(), heights.data(), near_body.data(), unit);
      for (int u = 0; u < n; ++u) {
        const size_t i = static_cast<size_t>(u);
        const std::string where = "unit " + std::to_string(static_cast<int>(unit)) + " seed " +
                                  std::to_string(seed) + " pixel " + std::to_string(u);
        if (u < first || u > last) {  // outside the range nothing is written
          ASSERT_EQ(cells[i], 12345) << where;
          ASSERT_EQ(near_body[i], 7) << where;
          continue;
        }
        const Expected e = expected(r, u);
        ASSERT_EQ(cells[i], e.cell) << where;
        ASSERT_EQ(near_body[i], e.near_body) << where;
        ASSERT_EQ(std::memcmp(&heights[i], &e.height, sizeof(float)), 0) << where;
        kept += e.cell >= 0;
        dropped += e.cell < 0;
        near += e.near_body != 0;
      }
    }
  }
  // The rows hold every case in numbers.
  EXPECT_GT(kept, 3000);
  EXPECT_GT(dropped, 3000);
  EXPECT_GT(near, 1000);
}

}  // namespace
}  // namespace cellguard::perception
