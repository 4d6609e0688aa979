// Step 1's mixed-pixel filter (flagMixedPixels) on small hand-made depth images. The Deprojector
// options that use it are in deprojection_test.cpp.

#include "perception/mixed_pixels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace cellguard::perception {
namespace {

using Image = std::vector<std::uint16_t>;
using Flags = std::vector<std::uint8_t>;

/// Flags of every row of a width × height image.
Flags flagAll(const Image& depth, int width, int height, std::uint16_t gap_mm) {
  Flags all(static_cast<size_t>(width) * static_cast<size_t>(height), 0);
  for (int v = 0; v < height; ++v) {
    flagMixedPixels(depth.data(), width, height, v, gap_mm,
                    all.data() + static_cast<size_t>(v) * static_cast<size_t>(width));
  }
  return all;
}

/// The rule as documented, written the slow way: a nonzero pixel is mixed when its row window
/// (u-2..u+2) or its column window (v-2..v+2), clipped to the image and ignoring 0s, holds a
/// depth more than gap nearer and one more than gap farther.
Flags reference(const Image& depth, int width, int height, int gap_mm) {
  Flags out(depth.size(), 0);
  auto at = [&](int u, int v) {
    return static_cast<int>(depth[static_cast<size_t>(v * width + u)]);
  };
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const int d = at(u, v);
      if (d == 0 || gap_mm == 0) continue;
      bool mixed = false;
      for (const bool row : {true, false}) {
        int lo = 1 << 20, hi = 0;
        for (int k = -2; k <= 2; ++k) {
          const int x = row ? u + k : u, y = row ? v : v + k;
          if (x < 0 || y < 0 || x >= width || y >= height) continue;
          const int e = at(x, y);
          if (e == 0) continue;
          lo = std::min(lo, e);
          hi = std::max(hi, e);
        }
        mixed |= d - lo > gap_mm && hi - d > gap_mm;
      }
      out[static_cast<size_t>(v * width + u)] = mixed ? 1 : 0;
    }
  }
  return out;
}

/// The (u, v) of every flagged pixel, for readable failure messages.
std::vector<std::pair<int, int>> flagged(const Flags& flags, int width) {
  std::vector<std::pair<int, int>> out;
  for (size_t i = 0; i < flags.size(); ++i) {
    if (flags[i]) out.emplace_back(static_cast<int>(i) % width, static_cast<int>(i) / width);
  }
  return out;
}

using Pixels = std::vector<std::pair<int, int>>;

constexpr int kW = 16;
constexpr int kH = 9;

// A row edge fg 2000 | 2150 2300 | bg 2400 (every row alike): exactly the two in-between pixels
// of every row are mixed; the last fg and first bg pixel at the edge are not.
TEST(MixedPixels, FlagsExactlyTheInBetweenPixelsOfARowEdge) {
  Image d(kW * kH, 2400);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < 6; ++u) d[static_cast<size_t>(v * kW + u)] = 2000;
    d[static_cast<size_t>(v * kW + 6)] = 2150;
    d[static_cast<size_t>(v * kW + 7)] = 2300;
  }
  Pixels want;
  for (int v = 0; v < kH; ++v) want.insert(want.end(), {{6, v}, {7, v}});
  EXPECT_EQ(flagged(flagAll(d, kW, kH, 20), kW), want);
  // One in-between pixel only.
  for (int v = 0; v < kH; ++v) d[static_cast<size_t>(v * kW + 7)] = 2400;
  want.clear();
  for (int v = 0; v < kH; ++v) want.push_back({6, v});
  EXPECT_EQ(flagged(flagAll(d, kW, kH, 20), kW), want);
}

// The same edge along a column (fg rows 0-2, in-between rows 3 and 4, bg rows 5-8).
TEST(MixedPixels, FlagsExactlyTheInBetweenPixelsOfAColumnEdge) {
  Image d(kW * kH, 2400);
  for (int u = 0; u < kW; ++u) {
    for (int v = 0; v < 3; ++v) d[static_cast<size_t>(v * kW + u)] = 2000;
    d[static_cast<size_t>(3 * kW + u)] = 2150;
    d[static_cast<size_t>(4 * kW + u)] = 2300;
  }
  Pixels want;
  for (const int v : {3, 4})
    for (int u = 0; u < kW; ++u) want.push_back({u, v});
  EXPECT_EQ(flagged(flagAll(d, kW, kH, 20), kW), want);
}

// "More than gap" is strict on both sides: 20 mm from the fg with gap 20 is not mixed, 21 is.
TEST(MixedPixels, TheGapIsStrict) {
  Image d(kW * kH, 2400);
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < 6; ++u) d[static_cast<size_t>(v * kW + u)] = 2000;
  for (int v = 0; v < kH; ++v) d[static_cast<size_t>(v * kW + 6)] = 2020;
  EXPECT_TRUE(flagged(flagAll(d, kW, kH, 20), kW).empty());
  for (int v = 0; v < kH; ++v) d[static_cast<size_t>(v * kW + 6)] = 2021;
  EXPECT_EQ(flagged(flagAll(d, kW, kH, 20), kW).size(), static_cast<size_t>(kH));
  for (int v = 0; v < kH; ++v) d[static_cast<size_t>(v * kW + 6)] = 2380;  // 20 from the bg
  EXPECT_TRUE(flagged(flagAll(d, kW, kH, 20), kW).empty());
}

// A thin near object (a 1- and a 2-pixel wide finger at 1500 on a 2400 table, along a row and
// along a column) is the nearest surface: never flagged, and neither is the table beside it.
TEST(MixedPixels, ThinNearObjectsAreNeverFlagged) {
  Image d(kW * kH, 2400);
  for (int v = 0; v < kH; ++v) d[static_cast<size_t>(v * kW + 3)] = 1500;  // 1 px column
  for (int v = 0; v < kH; ++v) {
    d[static_cast<size_t>(v * kW + 9)] = 1500;  // 2 px column
    d[static_cast<size_t>(v * kW + 10)] = 1500;
  }
  for (int u = 0; u < kW; ++u) d[static_cast<size_t>(6 * kW + u)] = 1500;  // 1 px row
  EXPECT_TRUE(flagged(flagAll(d, kW, kH, 20), kW).empty());
  // An isolated single near pixel too.
  Image dot(kW * kH, 2400);
  dot[static_cast<size_t>(4 * kW + 7)] = 1500;
  EXPECT_TRUE(flagged(flagAll(dot, kW, kH, 20), kW).empty());
}

// Smooth surfaces never lose pixels: ±3 mm noise on a flat table and on a plane sloping 4 mm per
// pixel (16 mm across the 5-pixel window), fixed seed.
TEST(MixedPixels, SmoothNoisySurfacesAreNeverFlagged) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> noise(-3, 3);
  constexpr int w = 64, h = 48;
  Image flat(w * h), slope(w * h);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      flat[static_cast<size_t>(v * w + u)] = static_cast<std::uint16_t>(2400 + noise(rng));
      slope[static_cast<size_t>(v * w + u)] = static_cast<std::uint16_t>(2000 + 4 * u + noise(rng));
    }
  }
  EXPECT_TRUE(flagged(flagAll(flat, w, h, 20), w).empty());
  EXPECT_TRUE(flagged(flagAll(slope, w, h, 20), w).empty());
}

// 0 = no depth: never flagged itself (even between fg and bg), and ignored as a neighbour (a
// 2200 pixel next to 0s and 2400s is the nearest surface there, not "between 0 and 2400").
TEST(MixedPixels, ZeroDepthIsNeverFlaggedAndIgnoredAsANeighbour) {
  Image d(kW * kH, 2400);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < 6; ++u) d[static_cast<size_t>(v * kW + u)] = 2000;
    d[static_cast<size_t>(v * kW + 6)] = 0;  // a dropout where a mixed pixel would be
  }
  EXPECT_TRUE(flagged(flagAll(d, kW, kH, 20), kW).empty());

  Image e(kW * kH, 2400);
  for (int v = 0; v < kH; ++v) {
    e[static_cast<size_t>(v * kW + 4)] = 0;
    e[static_cast<size_t>(v * kW + 5)] = 0;
    e[static_cast<size_t>(v * kW + 6)] = 2200;
  }
  EXPECT_TRUE(flagged(flagAll(e, kW, kH, 20), kW).empty());

  Image dead(kW * kH, 0);  // a dead image
  EXPECT_TRUE(flagged(flagAll(dead, kW, kH, 20), kW).empty());
}

// Windows are clipped at the border, not wrapped: an in-between pixel at u = 0, 1, W-2, W-1 and
// v = 0, H-1 is found from the pixels on the image side; a near value at the end of the previous
// row does not count as a row neighbour of u = 0.
TEST(MixedPixels, ImageBordersAreClippedNotWrapped) {
  const int last = kW - 1;
  {
    Image d(kW * kH, 2400);
    const int v = 4;
    auto set = [&](int u, std::uint16_t z) { d[static_cast<size_t>(v * kW + u)] = z; };
    set(0, 2200), set(1, 2000);            // u = 0: window u 0..2 = 2200 2000 2400
    set(last, 2200), set(last - 1, 2000);  // u = W-1
    EXPECT_EQ(flagged(flagAll(d, kW, kH, 20), kW), (Pixels{{0, v}, {last, v}}));
  }
  {
    Image d(kW * kH, 2400);
    const int v = 4;
    auto set = [&](int u, std::uint16_t z) { d[static_cast<size_t>(v * kW + u)] = z; };
    set(0, 2000), set(1, 2200);            // u = 1: window u 0..3
    set(last, 2000), set(last - 1, 2200);  // u = W-2
    EXPECT_EQ(flagged(flagAll(d, kW, kH, 20), kW), (Pixels{{1, v}, {last - 1, v}}));
  }
  {
    Image d(kW * kH, 2400);
    const int u = 5;
    auto set = [&](int v, std::uint16_t z) { d[static_cast<size_t>(v * kW + u)] = z; };
    set(0, 2200), set(1, 2000);            // v = 0: window v 0..2
    set(kH - 1, 2200), set(kH - 2, 2000);  // v = H-1
    EXPECT_EQ(flagged(flagAll(d, kW, kH, 20), kW), (Pixels{{u, 0}, {u, kH - 1}}));
  }
  {
    // Row 3 ends with near pixels; row 4 starts with 2200 then table. Without wrapping, (0, 4)
    // has nothing nearer in its row window (0..2) or its column window.
    Image d(kW * kH, 2400);
    d[static_cast<size_t>(3 * kW + last)] = 2000;
    d[static_cast<size_t>(3 * kW + last - 1)] = 2000;
    d[static_cast<size_t>(4 * kW + 0)] = 2200;
    EXPECT_TRUE(flagged(flagAll(d, kW, kH, 20), kW).empty());
  }
  {
    // Images narrower than a window: 3 × 1 and 1 × 3.
    const Image row{2000, 2200, 2400};
    EXPECT_EQ(flagged(flagAll(row, 3, 1, 20), 3), (Pixels{{1, 0}}));
    EXPECT_EQ(flagged(flagAll(row, 1, 3, 20), 1), (Pixels{{0, 1}}));
  }
}

TEST(MixedPixels, GapZeroFlagsNothing) {
  Image d(kW * kH, 2400);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < 6; ++u) d[static_cast<size_t>(v * kW + u)] = 2000;
    d[static_cast<size_t>(v * kW + 6)] = 2200;
  }
  ASSERT_FALSE(flagged(flagAll(d, kW, kH, 20), kW).empty());
  EXPECT_TRUE(flagged(flagAll(d, kW, kH, 0), kW).empty());
  // The flags row is fully written (cleared) even then.
  Flags row(kW, 7);
  flagMixedPixels(d.data(), kW, kH, 2, 0, row.data());
  EXPECT_EQ(row, Flags(kW, 0));
}

// The vectorised implementation equals the rule written out (reference() above) on random
// scenes: steps between random surfaces, random in-between values, dropouts and noise; widths
// that are not multiples of a vector, fixed seed.
TEST(MixedPixels, MatchesTheRuleOnRandomImages) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = std::uniform_int_distribution<int>(1, 70)(rng);
    const int h = std::uniform_int_distribution<int>(1, 12)(rng);
    std::uniform_int_distribution<int> level(500, 4500), noise(-4, 4), pct(0, 99);
    std::vector<int> surfaces{level(rng), level(rng), level(rng)};
    Image d(static_cast<size_t>(w * h));
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const int p = pct(rng);
        int z = surfaces[static_cast<size_t>(((u + 3 * v) / 5) % 3)] + noise(rng);
        if (p < 10)
          z = 0;
        else if (p < 25)
          z = level(rng);  // in-between / flying values
        d[static_cast<size_t>(v * w + u)] = static_cast<std::uint16_t>(std::clamp(z, 0, 32000));
      }
    }
    for (const int gap : {0, 1, 20, 300}) {
      ASSERT_EQ(flagAll(d, w, h, static_cast<std::uint16_t>(gap)), reference(d, w, h, gap))
          << "trial " << trial << ", " << w << " x " << h << ", gap " << gap;
    }
  }
}

// A reading of 32768 mm or more (no camera's range) counts as no depth for the pixels around it:
// the flags of every other pixel are those of the same image with 0 there.
TEST(MixedPixels, HugeReadingsCountAsNoDepthForTheirNeighbours) {
  std::mt19937 rng(123);
  for (int trial = 0; trial < 30; ++trial) {
    const int w = std::uniform_int_distribution<int>(3, 50)(rng);
    const int h = std::uniform_int_distribution<int>(1, 9)(rng);
    std::uniform_int_distribution<int> level(500, 4500), pct(0, 99);
    Image zero(static_cast<size_t>(w * h)), huge;
    for (auto& x : zero) x = static_cast<std::uint16_t>(pct(rng) < 15 ? 0 : level(rng));
    huge = zero;
    std::vector<bool> replaced(zero.size(), false);
    for (size_t i = 0; i < huge.size(); ++i) {
      if (huge[i] != 0 || pct(rng) < 30) continue;
      huge[i] = static_cast<std::uint16_t>(pct(rng) < 50 ? 32768 : 65535);
      replaced[i] = true;
    }
    const Flags a = flagAll(zero, w, h, 20), b = flagAll(huge, w, h, 20);
    for (size_t i = 0; i < a.size(); ++i) {
      if (replaced[i]) continue;
      ASSERT_EQ(a[i], b[i]) << "trial " << trial << " pixel " << i;
    }
  }
}

// Judging only [first, last] of a row gives the full row's flags there (windows still reach
// outside the range) and 0 elsewhere.
TEST(MixedPixels, ARangeOfARowMatchesTheFullRow) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 60; ++trial) {
    const int w = std::uniform_int_distribution<int>(1, 40)(rng);
    const int h = std::uniform_int_distribution<int>(1, 8)(rng);
    std::uniform_int_distribution<int> level(0, 3000);
    Image d(static_cast<size_t>(w * h));
    for (auto& x : d) x = static_cast<std::uint16_t>(level(rng) < 300 ? 0 : level(rng));
    const Flags all = flagAll(d, w, h, 20);
    const int v = std::uniform_int_distribution<int>(0, h - 1)(rng);
    const int first = std::uniform_int_distribution<int>(-2, w)(rng);
    const int last = std::uniform_int_distribution<int>(first - 1, w + 2)(rng);
    Flags row(static_cast<size_t>(w), 7);
    flagMixedPixels(d.data(), w, h, v, 20, first, last, row.data());
    for (int u = 0; u < w; ++u) {
      const std::uint8_t want =
          u >= first && u <= last ? all[static_cast<size_t>(v * w + u)] : std::uint8_t{0};
      ASSERT_EQ(row[static_cast<size_t>(u)], want)
          << "trial " << trial << " u " << u << " range " << first << ".." << last;
    }
  }
}

}  // namespace
}  // namespace cellguard::perception
