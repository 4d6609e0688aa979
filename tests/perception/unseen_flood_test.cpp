// Part of step 7: the unseen-danger flood against a plain cell-by-cell flood.

#include "perception/unseen_flood.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace cellguard::perception {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The definition: every cell joined to a seed by a path of 8-neighbours that are unseen (NaN)
// and observed, one cell at a time.
std::vector<std::uint8_t> referenceFlood(int w, int h, const std::vector<float>& heights,
                                         const std::vector<std::uint8_t>& observed,
                                         std::vector<std::uint8_t> marked, std::vector<int> stack) {
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    const int x = c % w, y = c / w;
    for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1); ++ny) {
      for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx) {
        const size_t n = static_cast<size_t>(ny * w + nx);
        if (marked[n] || !std::isnan(heights[n]) || !observed[n]) continue;
        marked[n] = 1;
        stack.push_back(static_cast<int>(n));
      }
    }
  }
  return marked;
}

// Random 40 × 30 grids: unseen cells in blobs and lines (many joined only diagonally), some of
// them never observed, seeds anywhere (as the monitor's: marked, unseen cells).
TEST(UnseenFlood, MarksWhatTheCellByCellFloodMarks) {
  const int w = 40, h = 30;
  int grown = 0;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const float unseen_share = 0.2f + 0.5f * u(rng);
    std::vector<float> heights(static_cast<size_t>(w * h));
    std::vector<std::uint8_t> observed(heights.size()), marked(heights.size(), 0);
    std::vector<int> seeds;
    for (size_t i = 0; i < heights.size(); ++i) {
      heights[i] = u(rng) < unseen_share ? kNaN : 0.01f;
      observed[i] = u(rng) < 0.9f ? 1 : 0;
      if (std::isnan(heights[i]) && u(rng) < 0.01f) {
        marked[i] = 1;
        seeds.push_back(static_cast<int>(i));
      }
    }
    const std::vector<std::uint8_t> want = referenceFlood(w, h, heights, observed, marked, seeds);
    std::vector<int> cells, stack = seeds;
    std::vector<std::pair<int, int>> runs;
    floodUnseen(w, h, heights.data(), observed.data(), stack, marked.data(), cells, runs);
    ASSERT_EQ(marked, want) << "seed " << seed;
    EXPECT_TRUE(stack.empty());
    // marked_cells lists exactly the newly marked cells, once each.
    std::vector<int> sorted = cells;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) << seed;
    ASSERT_EQ(sorted.size() + seeds.size(),
              static_cast<size_t>(std::count(want.begin(), want.end(), 1)))
        << "seed " << seed;
    grown += static_cast<int>(cells.size());
  }
  EXPECT_GT(grown, 10000);
}

}  // namespace
}  // namespace cellguard::perception
