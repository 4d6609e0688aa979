// Steps 4 and 5: change marking and grid Euclidean clustering, cross-checked against PCL.

#include "perception/change_detection.hpp"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace cellguard::perception {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(MarkChanges, ThresholdAndUnknownCells) {
  const std::vector<float> model{0.0f, 0.0f, 0.0f, kNaN, kNaN, 0.5f};
  const std::vector<float> now{0.039f, 0.041f, kNaN, 0.2f, kNaN, 0.45f};
  std::vector<std::uint8_t> changed;
  EXPECT_EQ(markChanges(model, now, 0.04f, changed), 3);
  EXPECT_EQ(changed, (std::vector<std::uint8_t>{0, 1, 0, 1, 0, 1}));
}

TEST(MarkChanges, NeverObservedCellsOnlyChangeUpwards) {
  // Cells 0-2 were never seen while learning: their table height is an upper bound, so the floor
  // past the table's edge (-0.75) or a mixed pixel below it is no change, a hand above it is.
  const std::vector<float> model{0.005f, 0.005f, 0.005f, 0.005f};
  const std::vector<float> now{-0.75f, -0.2f, 0.06f, -0.75f};
  const std::vector<std::uint8_t> observed{0, 0, 0, 1};
  std::vector<std::uint8_t> changed;
  EXPECT_EQ(markChanges(model, now, 0.04f, changed, &observed), 2);
  EXPECT_EQ(changed, (std::vector<std::uint8_t>{0, 0, 1, 1}));
}

// A scene on a 60x60 grid of 1 cm: a raised "hand" blob next to the table-level changes, a gap
// of two cells, isolated specks (a share `specks` of the cells). Returns the point per cell and
// the changed mask.
struct GridScene {
  int w = 60, h = 60;
  std::vector<std::uint8_t> changed;
  std::vector<Eigen::Vector3f> points;
};

GridScene randomScene(unsigned seed, float specks = 0.03f) {
  GridScene s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(0.0f, 0.01f), u(0.0f, 1.0f);
  s.changed.assign(static_cast<size_t>(s.w * s.h), 0);
  s.points.assign(s.changed.size(), Eigen::Vector3f::Zero());
  for (int y = 0; y < s.h; ++y) {
    for (int x = 0; x < s.w; ++x) {
      const size_t c = static_cast<size_t>(y * s.w + x);
      float z = 0.0f;
      bool on = false;
      if (x >= 5 && x < 20 && y >= 5 && y < 20) on = true, z = 0.30f + 0.01f * u(rng);  // hand
      if (x >= 20 && x < 30 && y >= 5 && y < 20) on = true, z = 0.05f;  // box beside it
      if (x >= 32 && x < 40 && y >= 5 && y < 20) on = true, z = 0.05f;  // 2-cell gap
      if (u(rng) < specks) on = true, z = u(rng) * 0.5f;                // specks
      s.changed[c] = on ? 1 : 0;
      s.points[c] = {x * 0.01f + jitter(rng), y * 0.01f + jitter(rng), z};
    }
  }
  return s;
}

std::set<std::set<int>> ours(const GridScene& s, const ChangeDetectionConfig& cfg) {
  GridClusterer clusterer(s.w, s.h, 0.01, cfg);
  ChangeClusters out;
  clusterer.cluster(s.changed, s.points, out);
  std::set<std::set<int>> parts;
  for (int k = 0; k < out.count; ++k) {
    std::set<int> part(out.cells.begin() + out.start[static_cast<size_t>(k)],
                       out.cells.begin() + out.start[static_cast<size_t>(k) + 1]);
    EXPECT_EQ(static_cast<int>(part.size()), out.size(k));
    for (const int c : part) EXPECT_EQ(out.label[static_cast<size_t>(c)], k);
    parts.insert(part);
  }
  return parts;
}

std::set<std::set<int>> pcls(const GridScene& s, const ChangeDetectionConfig& cfg) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<int> cell_of;
  for (size_t c = 0; c < s.changed.size(); ++c) {
    if (!s.changed[c]) continue;
    cloud->push_back({s.points[c].x(), s.points[c].y(), s.points[c].z()});
    cell_of.push_back(static_cast<int>(c));
  }
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ece;
  ece.setClusterTolerance(cfg.cluster_tolerance);
  ece.setMinClusterSize(cfg.min_cluster_size);
  ece.setMaxClusterSize(1 << 30);
  ece.setSearchMethod(tree);
  ece.setInputCloud(cloud);
  std::vector<pcl::PointIndices> found;
  ece.extract(found);
  std::set<std::set<int>> parts;
  for (const auto& idx : found) {
    std::set<int> part;
    for (const int i : idx.indices) part.insert(cell_of[static_cast<size_t>(i)]);
    parts.insert(part);
  }
  return parts;
}

TEST(GridClusterer, SamePartitionAsPclEuclideanClusterExtraction) {
  // Many specks: more components than the clusterer tests boxes for, so every cell gets the
  // window pass. Few or none: only the cells near another component's box get it.
  for (const float specks : {0.03f, 0.002f, 0.0f}) {
    for (const double tol : {0.008, 0.015, 0.04}) {
      for (unsigned seed = 1; seed <= 5; ++seed) {
        ChangeDetectionConfig cfg;
        cfg.cluster_tolerance = tol;
        cfg.min_cluster_size = 15;
        const GridScene s = randomScene(seed, specks);
        const auto a = ours(s, cfg);
        EXPECT_EQ(a, pcls(s, cfg))
            << "tolerance " << tol << " seed " << seed << " specks " << specks;
        if (tol >= 0.015) {
          EXPECT_GE(a.size(), 2u);
        }
      }
    }
  }
}

TEST(GridClusterer, HandAboveTableIsNotMergedAndSpecksAreDropped) {
  ChangeDetectionConfig cfg;  // 4 cm, 15 cells
  const GridScene s = randomScene(3);
  GridClusterer clusterer(s.w, s.h, 0.01, cfg);
  EXPECT_EQ(clusterer.window(), 5);
  ChangeClusters out;
  clusterer.cluster(s.changed, s.points, out);
  const int hand = out.label[static_cast<size_t>(10 * s.w + 10)];
  const int box = out.label[static_cast<size_t>(10 * s.w + 25)];
  const int far = out.label[static_cast<size_t>(10 * s.w + 35)];
  ASSERT_GE(hand, 0);
  ASSERT_GE(box, 0);
  EXPECT_NE(hand, box);  // 25 cm apart in height although the cells touch
  EXPECT_EQ(box, far);   // a 2 cm gap is within the 4 cm tolerance
  int labelled = 0, changed = 0;
  for (size_t c = 0; c < s.changed.size(); ++c) {
    labelled += out.label[c] >= 0 ? 1 : 0;
    changed += s.changed[c];
  }
  EXPECT_LT(labelled, changed);  // specks are gone
}

// ---- keepWideChanges: the thin-change filter (a k × k opening) ----

using Mask8 = std::vector<std::uint8_t>;

/// A w × h mask from rows of '#' (set) and '.' (clear).
Mask8 maskFrom(const std::vector<std::string>& rows) {
  Mask8 m;
  for (const auto& r : rows)
    for (const char ch : r) m.push_back(ch == '#' ? 1 : 0);
  return m;
}

std::string show(const Mask8& m, int w) {
  std::string s;
  for (size_t i = 0; i < m.size(); ++i) {
    s += m[i] ? '#' : '.';
    if ((static_cast<int>(i) + 1) % w == 0) s += '\n';
  }
  return s;
}

/// The opening written out: a cell stays when some k × k square lying inside the grid holds it
/// and is wholly set.
Mask8 openingByHand(const Mask8& in, int w, int h, int k) {
  Mask8 out(in.size(), 0);
  for (int y0 = 0; y0 + k <= h; ++y0) {
    for (int x0 = 0; x0 + k <= w; ++x0) {
      bool full = true;
      for (int y = y0; y < y0 + k && full; ++y)
        for (int x = x0; x < x0 + k && full; ++x) full = in[static_cast<size_t>(y * w + x)] != 0;
      if (!full) continue;
      for (int y = y0; y < y0 + k; ++y)
        for (int x = x0; x < x0 + k; ++x) out[static_cast<size_t>(y * w + x)] = 1;
    }
  }
  return out;
}

int count(const Mask8& m) {
  int n = 0;
  for (const auto v : m) n += v;
  return n;
}

// Grids wider than one 64-cell word (squares straddling word boundaries), k from 2 to 5, and
// one k wider than a word.
TEST(KeepWideChangesWords, WideGridsGiveTheOpening) {
  std::mt19937 rng(99);
  std::vector<std::uint8_t> scratch;
  for (int trial = 0; trial < 40; ++trial) {
    const bool wide_k = trial == 39;
    const int w = wide_k ? 150 : std::uniform_int_distribution<int>(60, 230)(rng);
    const int h = wide_k ? 70 : std::uniform_int_distribution<int>(5, 40)(rng);
    const int k = wide_k ? 66 : 2 + trial % 4;
    std::bernoulli_distribution on(0.5 + 0.45 * (trial % 3) / 2.0);
    Mask8 in(static_cast<size_t>(w * h));
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const bool block = wide_k && x >= 20 && x < 140 && y >= 1 && y < 69;
        in[static_cast<size_t>(y * w + x)] = block || on(rng) ? 1 : 0;
      }
    }
    Mask8 m = in;
    const int left = keepWideChanges(m, w, h, k, scratch);
    const Mask8 expected = openingByHand(in, w, h, k);
    ASSERT_EQ(m, expected) << "trial " << trial << " " << w << "x" << h << " k " << k;
    EXPECT_EQ(left, count(expected)) << trial;
  }
}

// Lines one or two cells wide, horizontal, vertical or diagonal, of any length, are removed
// whole with k = 3 (the return value counts what is left: nothing).
TEST(KeepWideChanges, RemovesLinesOneAndTwoCellsWide) {
  const int w = 30, h = 20;
  std::vector<std::uint8_t> scratch;
  for (const int width : {1, 2}) {
    for (const int length : {1, 2, 5, 18}) {
      Mask8 m(static_cast<size_t>(w * h), 0);
      for (int i = 0; i < length; ++i) {
        for (int j = 0; j < width; ++j) {
          m[static_cast<size_t>((3 + j) * w + 4 + i)] = 1;                  // along x
          m[static_cast<size_t>((1 + i) * w + 25 + j)] = 1;                 // along y
          if (i < 12) m[static_cast<size_t>((7 + i) * w + 8 + i + j)] = 1;  // diagonal
        }
      }
      ASSERT_GT(count(m), 0);
      EXPECT_EQ(keepWideChanges(m, w, h, 3, scratch), 0) << width << " x " << length;
      EXPECT_EQ(count(m), 0) << show(m, w);
    }
  }
}

// A 3 × 3 block is kept whole; so is an L of two 3-wide bars (every cell lies in a 3 × 3 square).
TEST(KeepWideChanges, KeepsABlockAndAnLOfThreeWideBarsWhole) {
  const std::vector<std::string> rows{
      "..............",  //
      ".###..........",  //
      ".###...###....",  //
      ".###...###....",  //
      ".......###....",  //
      ".......#######",  //
      ".......#######",  //
      ".......#######",  //
      "..............",  //
  };
  Mask8 m = maskFrom(rows);
  const Mask8 before = m;
  std::vector<std::uint8_t> scratch;
  EXPECT_EQ(keepWideChanges(m, 14, 9, 3, scratch), count(before));
  EXPECT_EQ(m, before) << show(m, 14);
}

// A blob with a one-cell-wide tail (and a two-cell-wide stub) keeps the blob and loses the
// tail and stub; the result is exactly the blob.
TEST(KeepWideChanges, ABlobKeepsItselfAndLosesItsThinTail) {
  const std::vector<std::string> in{
      "................",  //
      "..#####.........",  //
      "..#####.........",  //
      "..##############",  //
      "..#####.........",  //
      "..#####.........",  //
      "..#######.......",  //
      ".......##.......",  //
      "................",  //
  };
  const std::vector<std::string> want{
      "................",  //
      "..#####.........",  //
      "..#####.........",  //
      "..#####.........",  //
      "..#####.........",  //
      "..#####.........",  //
      "..#####.........",  //
      "................",  //
      "................",  //
  };
  Mask8 m = maskFrom(in);
  std::vector<std::uint8_t> scratch;
  EXPECT_EQ(keepWideChanges(m, 16, 9, 3, scratch), 30);  // 5 x 6
  EXPECT_EQ(m, maskFrom(want)) << show(m, 16);
}

// 3 × 3 blocks in the grid's corners are kept whole; squares may not reach outside the grid, so
// 2-cell-wide strips along a border (top right, left) are removed.
TEST(KeepWideChanges, BlocksTouchingTheGridBorderAreKept) {
  const std::vector<std::string> in{
      "###......###",  //
      "###......###",  //
      "###.........",  //
      "............",  //
      "....####....",  //
      "....####....",  //
      "....####....",  //
      "##.......###",  //
      "##.......###",  //
      "##.......###",  //
  };
  const std::vector<std::string> want{
      "###.........",  //
      "###.........",  //
      "###.........",  //
      "............",  //
      "....####....",  //
      "....####....",  //
      "....####....",  //
      ".........###",  //
      ".........###",  //
      ".........###",  //
  };
  Mask8 m = maskFrom(in);
  std::vector<std::uint8_t> scratch;
  EXPECT_EQ(keepWideChanges(m, 12, 10, 3, scratch), count(maskFrom(want)));
  EXPECT_EQ(m, maskFrom(want)) << show(m, 12);
  // A mask that is full everywhere stays full (every cell, border ones included).
  Mask8 full(12 * 10, 1);
  EXPECT_EQ(keepWideChanges(full, 12, 10, 3, scratch), 120);
}

// k <= 1 changes nothing and returns the count; so does a mask of the wrong size.
TEST(KeepWideChanges, KOfOneOrLessIsTheIdentity) {
  std::mt19937 rng(11);
  std::bernoulli_distribution on(0.3);
  Mask8 m(20 * 15);
  for (auto& v : m) v = on(rng) ? 1 : 0;
  const Mask8 before = m;
  std::vector<std::uint8_t> scratch;
  for (const int k : {1, 0, -2}) {
    EXPECT_EQ(keepWideChanges(m, 20, 15, k, scratch), count(before)) << k;
    EXPECT_EQ(m, before) << k;
  }
}

// On random masks (fixed seed; sparse to dense; k = 2, 3, 4; odd grid sizes) the result is a
// subset of the input, equals the opening written out, the return value is its cell count, and
// opening again changes nothing (idempotent). The scratch buffer is reused across sizes.
TEST(KeepWideChanges, RandomMasksGiveTheOpeningWhichIsASubset) {
  std::mt19937 rng(1234);
  std::vector<std::uint8_t> scratch;
  for (int trial = 0; trial < 60; ++trial) {
    const int w = std::uniform_int_distribution<int>(1, 37)(rng);
    const int h = std::uniform_int_distribution<int>(1, 29)(rng);
    const int k = 2 + trial % 3;
    std::bernoulli_distribution on(0.3 + 0.6 * (trial % 5) / 4.0);
    Mask8 in(static_cast<size_t>(w * h));
    for (auto& v : in) v = on(rng) ? 1 : 0;
    Mask8 m = in;
    const int left = keepWideChanges(m, w, h, k, scratch);
    for (size_t i = 0; i < m.size(); ++i) ASSERT_LE(m[i], in[i]) << "trial " << trial;
    EXPECT_EQ(left, count(m));
    ASSERT_EQ(m, openingByHand(in, w, h, k)) << "trial " << trial << " k " << k << "\n"
                                             << show(in, w) << "\n"
                                             << show(m, w);
    Mask8 again = m;
    EXPECT_EQ(keepWideChanges(again, w, h, k, scratch), left);
    EXPECT_EQ(again, m);
  }
}

}  // namespace
}  // namespace cellguard::perception
