// The mask queries that scan in blocks (any, count, ==, intersects, bounds) against cell-by-cell
// references, on random masks whose sizes straddle the 64-cell blocks, with non-canonical bytes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>

#include "geometry/mask.hpp"

namespace cellguard::geometry {
namespace {

// A random mask; set cells hold random nonzero bytes, not only 1.
Mask randomBytes(int w, int h, double density, std::mt19937& rng) {
  std::bernoulli_distribution bit(density);
  std::uniform_int_distribution<int> value(1, 255);
  Mask m(w, h);
  for (auto& v : m.data()) v = bit(rng) ? static_cast<std::uint8_t>(value(rng)) : 0;
  return m;
}

CellBox referenceBounds(const Mask& m) {
  int x0 = m.width(), y0 = m.height(), x1 = 0, y1 = 0;
  for (int y = 0; y < m.height(); ++y) {
    for (int x = 0; x < m.width(); ++x) {
      if (!m.get(x, y)) continue;
      x0 = std::min(x0, x);
      y0 = std::min(y0, y);
      x1 = std::max(x1, x + 1);
      y1 = std::max(y1, y + 1);
    }
  }
  return x1 == 0 ? CellBox{} : CellBox{x0, y0, x1, y1};
}

void expectSameBox(const CellBox& a, const CellBox& b, int trial) {
  ASSERT_EQ(a.empty(), b.empty()) << trial;
  if (a.empty()) return;
  EXPECT_EQ(a.x0, b.x0) << trial;
  EXPECT_EQ(a.y0, b.y0) << trial;
  EXPECT_EQ(a.x1, b.x1) << trial;
  EXPECT_EQ(a.y1, b.y1) << trial;
}

TEST(MaskBlocks, QueriesMatchCellByCellReferences) {
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> side(1, 140);
  for (int trial = 0; trial < 300; ++trial) {
    const int w = side(rng), h = 1 + trial % 7;
    // From empty through a single cell to dense, so that hits land in every block position.
    const double density = trial % 4 == 0   ? 0.0
                           : trial % 4 == 1 ? 0.002
                           : trial % 4 == 2 ? 0.05
                                            : 0.6;
    const Mask a = randomBytes(w, h, density, rng);
    Mask b = randomBytes(w, h, density, rng);
    if (trial % 5 == 0) b = a;
    if (trial % 5 == 1) {
      for (auto& v : b.data()) v = v ? 0 : 3;  // its own complement, set cells holding 3
    }
    bool any = false, intersects = false, equal = true;
    int count = 0;
    for (int i = 0; i < a.size(); ++i) {
      any |= a.at(i);
      count += a.at(i) ? 1 : 0;
      intersects |= a.at(i) && b.at(i);
      equal &= a.at(i) == b.at(i);
    }
    EXPECT_EQ(a.any(), any) << trial;
    EXPECT_EQ(a.count(), count) << trial;
    EXPECT_EQ(a.intersects(b), intersects) << trial;
    EXPECT_EQ(a == b, equal) << trial;
    expectSameBox(a.bounds(), referenceBounds(a), trial);
  }
}

TEST(MaskBlocks, BinaryOperationsMatchCellByCellReferences) {
  std::mt19937 rng(77);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 1 + trial * 7 % 131, h = 1 + trial % 5;
    const Mask a = randomBytes(w, h, 0.4, rng);
    const Mask b = randomBytes(w, h, 0.4, rng);
    const Mask u = a | b, n = a & b, d = a - b, c = ~a;
    for (int i = 0; i < a.size(); ++i) {
      ASSERT_EQ(u.at(i), a.at(i) || b.at(i)) << trial;
      ASSERT_EQ(n.at(i), a.at(i) && b.at(i)) << trial;
      ASSERT_EQ(d.at(i), a.at(i) && !b.at(i)) << trial;
      ASSERT_EQ(c.at(i), !a.at(i)) << trial;
    }
  }
}

TEST(CellBox, ExtendIsTheSmallestBoxHoldingBoth) {
  CellBox box;
  EXPECT_TRUE(box.empty());
  box.extend({});
  EXPECT_TRUE(box.empty());
  box.extend({2, 3, 5, 4});
  expectSameBox(box, {2, 3, 5, 4}, 0);
  box.extend({7, 1, 7, 9});  // empty: adds nothing
  expectSameBox(box, {2, 3, 5, 4}, 1);
  box.extend({0, 6, 1, 8});
  expectSameBox(box, {0, 3, 5, 8}, 2);
}

}  // namespace
}  // namespace cellguard::geometry
