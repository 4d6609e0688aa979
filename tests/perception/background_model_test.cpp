// The OctoMap background: build, render, .bt round trip, column updates.

#include "perception/background_model.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "geometry/identity.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard::perception {
namespace {

const std::string kIdentity = "workspace=0123456789abcdef camera=fedcba9876543210";

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

geometry::GridConfig smallGrid() {
  geometry::GridConfig g;
  g.origin_x = -0.3;
  g.origin_y = -0.2;
  g.cell_size = 0.01;
  g.width = 40;
  g.height = 30;
  return g;
}

std::vector<float> scene(const geometry::WorkspaceGrid& grid) {
  std::vector<float> h(static_cast<size_t>(grid.size()), 0.0f);
  for (int c = 0; c < grid.size(); ++c) {
    const auto cell = grid.cellAt(c);
    if (cell.ix >= 10 && cell.ix < 20 && cell.iy >= 5 && cell.iy < 15)
      h[static_cast<size_t>(c)] = 0.123f;
  }
  h[7] = kNaN;
  return h;
}

void expectNear(const std::vector<float>& a, const std::vector<float>& b, float tol) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(b[i])) {
      EXPECT_TRUE(std::isnan(a[i])) << i;
    } else {
      EXPECT_NEAR(a[i], b[i], tol) << i;
    }
  }
}

TEST(BackgroundModel, RendersTheHighestOccupiedVoxelPerColumnWithinHalfACell) {
  const geometry::WorkspaceGrid grid(smallGrid());
  const auto heights = scene(grid);
  const BackgroundModel model = BackgroundModel::fromHeights(grid, 0.0, 1.0, heights);
  expectNear(model.heights(), heights, 0.005f + 1e-6f);
  expectNear(model.renderAll(), model.heights(), 0.0f);
}

TEST(BackgroundModel, SavesAndLoadsBtFiles) {
  const geometry::WorkspaceGrid grid(smallGrid());
  const BackgroundModel model = BackgroundModel::fromHeights(grid, 0.0, 1.0, scene(grid));
  const auto path = test::scratchFile("background.bt");
  model.save(path, kIdentity);
  EXPECT_EQ(BackgroundModel::savedIdentity(path), kIdentity);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  const BackgroundModel loaded = BackgroundModel::load(path, grid, 0.0, 1.0, kIdentity);
  expectNear(loaded.heights(), model.heights(), 0.0f);
  geometry::GridConfig coarse = smallGrid();
  coarse.cell_size = 0.02;
  EXPECT_THROW(BackgroundModel::load(path, geometry::WorkspaceGrid(coarse), 0.0, 1.0, kIdentity),
               std::runtime_error);
  std::ofstream(path) << "not an octree";
  EXPECT_THROW(BackgroundModel::load(path, grid, 0.0, 1.0, kIdentity), std::runtime_error);
  std::filesystem::remove(path);
}

// Tamper-evident: a background learnt for another camera or workspace, or one that carries no
// identity, is refused with the reason; the file stays an OctoMap file OctoMap itself reads.
TEST(BackgroundModel, ABackgroundOfAnotherCellOrCameraIsRefusedSayingWhy) {
  const geometry::WorkspaceGrid grid(smallGrid());
  const BackgroundModel model = BackgroundModel::fromHeights(grid, 0.0, 1.0, scene(grid));
  const auto path = test::scratchFile("background_identity.bt");
  geometry::CameraConfig camera;
  camera.T_robot_camera.translation() = Eigen::Vector3d(0, 0.1, 2.5);
  const std::string mine = geometry::backgroundIdentity(smallGrid(), 0.0, 1.0, camera);
  model.save(path, mine);
  const auto refused = [&](const std::string& identity) {
    try {
      BackgroundModel::load(path, grid, 0.0, 1.0, identity);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused(mine), "accepted");
  geometry::CameraConfig moved = camera;
  moved.T_robot_camera.translation().x() += 0.001;  // recalibrated by a millimetre
  EXPECT_NE(refused(geometry::backgroundIdentity(smallGrid(), 0.0, 1.0, moved))
                .find("another cell: the camera's calibration or name differ"),
            std::string::npos);
  EXPECT_NE(refused(geometry::backgroundIdentity(smallGrid(), 0.05, 1.0, camera))
                .find("the workspace grid or table differ"),
            std::string::npos);
  // OctoMap's own reader skips the identity line.
  octomap::OcTree tree(0.1);
  EXPECT_TRUE(tree.readBinary(path.string()));
  EXPECT_GT(tree.size(), 0u);
  // A .bt without the line (OctoMap's own writer) is refused too.
  ASSERT_TRUE(tree.writeBinary(path.string()));
  EXPECT_NE(refused(mine).find("carries no cell identity"), std::string::npos) << refused(mine);
  std::filesystem::remove(path);
}

TEST(BackgroundModel, AcceptRewritesOnlyTheGivenColumns) {
  const geometry::WorkspaceGrid grid(smallGrid());
  BackgroundModel model = BackgroundModel::fromHeights(grid, 0.0, 1.0, scene(grid));
  const long before = model.columnWrites();
  const std::vector<float> old = model.heights();
  const int box = grid.index({12, 8});  // top of the box at 0.123 → put down lower
  const int table = grid.index({30, 20});
  model.acceptColumns({box, table, 7}, {0.05f, 0.3f, 0.2f});
  EXPECT_EQ(model.columnWrites() - before, 3);
  EXPECT_NEAR(model.heights()[static_cast<size_t>(box)], 0.05f, 0.005f);  // old top freed
  EXPECT_NEAR(model.heights()[static_cast<size_t>(table)], 0.3f, 0.005f);
  EXPECT_NEAR(model.heights()[7], 0.2f, 0.005f);
  for (int c = 0; c < grid.size(); ++c) {
    if (c == box || c == table || c == 7) continue;
    const float a = model.heights()[static_cast<size_t>(c)], b = old[static_cast<size_t>(c)];
    EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << c;
  }
  // The incremental rendering equals a full rendering of the rewritten tree.
  expectNear(model.renderAll(), model.heights(), 0.0f);
  model.acceptColumns({table}, {kNaN});
  EXPECT_TRUE(std::isnan(model.heights()[static_cast<size_t>(table)]));
}

TEST(BackgroundBuilder, MedianOverFramesAndTableWhereRarelySeen) {
  BackgroundConfig cfg;
  cfg.frames = 5;
  cfg.min_valid_share = 0.6;
  BackgroundBuilder builder(3, cfg, 0.0);
  const float n = kNaN;
  const std::vector<std::vector<float>> frames{
      {0.10f, 0.5f, n}, {0.11f, 0.5f, n}, {0.90f, n, 0.4f}, {0.12f, n, n}, {0.10f, n, n}};
  for (const auto& f : frames) {
    EXPECT_FALSE(builder.complete());
    builder.add(f);
  }
  EXPECT_TRUE(builder.complete());
  const auto h = builder.heights();
  EXPECT_FLOAT_EQ(h[0], 0.11f);  // a flying pixel (0.9) does not move the median
  EXPECT_FLOAT_EQ(h[1], 0.0f);   // seen in 2 of 5 < 60 %: modelled as the table
  EXPECT_FLOAT_EQ(h[2], 0.0f);
  EXPECT_EQ(builder.observed(), (std::vector<std::uint8_t>{1, 0, 0}));
}

// A camera at the side sees the floor under the table's top (-0.75) in the frames where none of
// its points lands on the top in that cell. A cell that shows a surface at the table plane in
// at least a tenth of the frames has that surface: the readings far below it are views under it
// and count as unseen (the median, the spread and the observed share leave them out). A floor
// cell with one stray reading at the table plane among 20 keeps its floor.
TEST(BackgroundBuilder, ReadingsFarBelowASurfaceAtTheTablePlaneAreViewsUnderIt) {
  BackgroundConfig cfg;
  cfg.frames = 20;
  cfg.min_valid_share = 0.5;
  BackgroundBuilder builder(4, cfg, 0.0);
  for (int f = 0; f < cfg.frames; ++f) {
    const float under = -0.75f - 0.002f * static_cast<float>(f % 3);
    // cell 0: the top in 14 of 20 frames; cell 1: in 6 of 20; cell 2: the floor, one stray
    // reading at the table plane; cell 3: the table top, 3 mm of noise.
    const float top = 0.001f * static_cast<float>(f % 4);
    builder.add({f % 10 < 7 ? top : under, f % 10 < 3 ? top : under, f == 5 ? 0.0f : under, top});
  }
  const auto h = builder.heights();
  EXPECT_NEAR(h[0], 0.0f, 0.004f);
  EXPECT_NEAR(h[1], 0.0f, 0.004f);  // 6 of 20 < 50 %: modelled as the table, not the floor
  EXPECT_NEAR(h[2], -0.75f, 0.005f);
  EXPECT_NEAR(h[3], 0.0f, 0.004f);
  EXPECT_EQ(builder.observed(), (std::vector<std::uint8_t>{1, 0, 1, 1}));
  EXPECT_EQ(builder.unstable(0.04f), (std::vector<std::uint8_t>{0, 0, 0, 0}));
}

/// Cells of the box in scene() and a ring of table around it never seen while learning.
std::vector<std::uint8_t> observedMask(const geometry::WorkspaceGrid& grid) {
  std::vector<std::uint8_t> obs(static_cast<size_t>(grid.size()), 1);
  for (int c = 0; c < grid.size(); ++c) {
    const auto cell = grid.cellAt(c);
    if (cell.ix >= 8 && cell.ix < 14 && cell.iy >= 3 && cell.iy < 20)
      obs[static_cast<size_t>(c)] = 0;
  }
  obs[7] = 1;  // the empty column counts as observed
  return obs;
}

// fromHeights with a mask: heights as without one, observed() = the mask (an empty column reads
// observed), and the same from a full re-rendering of the tree.
TEST(BackgroundModel, FromHeightsKeepsTheObservedMask) {
  const geometry::WorkspaceGrid grid(smallGrid());
  const auto heights = scene(grid);
  const auto observed = observedMask(grid);
  const BackgroundModel model = BackgroundModel::fromHeights(grid, 0.0, 1.0, heights, observed);
  expectNear(model.heights(), heights, 0.005f + 1e-6f);
  EXPECT_EQ(model.observed(), observed);
  std::vector<std::uint8_t> rendered;
  expectNear(model.renderAll(&rendered), model.heights(), 0.0f);
  EXPECT_EQ(rendered, observed);
  // Without a mask every cell is observed.
  EXPECT_EQ(BackgroundModel::fromHeights(grid, 0.0, 1.0, heights).observed(),
            std::vector<std::uint8_t>(static_cast<size_t>(grid.size()), 1));
}

// The .bt file is the model of record: a model saved and loaded again keeps its heights and
// which cells were never seen (the assumed surfaces, stored at kAssumedOccupancy).
TEST(BackgroundModel, BtRoundTripKeepsHeightsAndObserved) {
  const geometry::WorkspaceGrid grid(smallGrid());
  const auto observed = observedMask(grid);
  const BackgroundModel model = BackgroundModel::fromHeights(grid, 0.0, 1.0, scene(grid), observed);
  ASSERT_EQ(model.observed(), observed);
  const auto path = test::scratchFile("background_observed.bt");
  model.save(path, kIdentity);
  const BackgroundModel loaded = BackgroundModel::load(path, grid, 0.0, 1.0, kIdentity);
  std::filesystem::remove(path);
  expectNear(loaded.heights(), model.heights(), 0.0f);
  int lost = 0;
  for (size_t c = 0; c < observed.size(); ++c) lost += loaded.observed()[c] != observed[c];
  EXPECT_EQ(lost, 0) << "cells whose observed flag the .bt round trip changed";
}

// The observed flag survives a .bt round trip for surfaces anywhere in the column: an assumed
// surface low down (the floor, 0.75 m below the table) or high up, and a measured surface in the
// lowest voxel of the column (z = table - kBelowTableMargin) stays measured.
TEST(BackgroundModel, BtRoundTripKeepsObservedForLowAndHighSurfaces) {
  const geometry::WorkspaceGrid grid(smallGrid());
  std::vector<float> heights(static_cast<size_t>(grid.size()), 0.0f);
  std::vector<std::uint8_t> observed(heights.size(), 1);
  const float bottom = static_cast<float>(-kBelowTableMargin + 0.005);
  const std::vector<std::pair<int, std::pair<float, std::uint8_t>>> columns{
      {grid.index({1, 1}), {-0.75f, 0}}, {grid.index({2, 1}), {0.8f, 0}},
      {grid.index({3, 1}), {bottom, 1}}, {grid.index({4, 1}), {-0.75f, 1}},
      {grid.index({5, 1}), {kNaN, 1}},   {grid.index({6, 1}), {0.0f, 0}},
  };
  for (const auto& [c, v] : columns) {
    heights[static_cast<size_t>(c)] = v.first;
    observed[static_cast<size_t>(c)] = v.second;
  }
  const BackgroundModel model = BackgroundModel::fromHeights(grid, 0.0, 1.0, heights, observed);
  EXPECT_EQ(model.observed(), observed);
  expectNear(model.heights(), heights, 0.005f + 1e-6f);
  const auto path = test::scratchFile("background_low_high.bt");
  model.save(path, kIdentity);
  const BackgroundModel loaded = BackgroundModel::load(path, grid, 0.0, 1.0, kIdentity);
  std::filesystem::remove(path);
  expectNear(loaded.heights(), model.heights(), 0.0f);
  for (const auto& [c, v] : columns)
    EXPECT_EQ(loaded.observed()[static_cast<size_t>(c)], v.second) << "height " << v.first;
  EXPECT_EQ(loaded.observed(), observed);
}

// acceptColumns flips the accepted cells to observed (whatever height they get, NaN included)
// and leaves every other flag alone.
TEST(BackgroundModel, AcceptMarksTheAcceptedCellsObserved) {
  const geometry::WorkspaceGrid grid(smallGrid());
  auto observed = observedMask(grid);
  BackgroundModel model = BackgroundModel::fromHeights(grid, 0.0, 1.0, scene(grid), observed);
  const int a = grid.index({9, 4}), b = grid.index({12, 10}), c = grid.index({13, 19});
  ASSERT_EQ(model.observed()[static_cast<size_t>(a)], 0);
  ASSERT_EQ(model.observed()[static_cast<size_t>(b)], 0);
  model.acceptColumns({a, b, c}, {0.063f, 0.0f, kNaN});
  observed[static_cast<size_t>(a)] = observed[static_cast<size_t>(b)] =
      observed[static_cast<size_t>(c)] = 1;
  EXPECT_EQ(model.observed(), observed);
  EXPECT_NEAR(model.heights()[static_cast<size_t>(a)], 0.063f, 0.005f);
  // The tree agrees: a full rendering gives the same flags.
  std::vector<std::uint8_t> rendered;
  model.renderAll(&rendered);
  EXPECT_EQ(rendered, observed);
}

TEST(BackgroundModel, FromHeightsRejectsWrongSizes) {
  const geometry::WorkspaceGrid grid(smallGrid());
  const auto heights = scene(grid);
  EXPECT_THROW(BackgroundModel::fromHeights(grid, 0.0, 1.0, heights,
                                            std::vector<std::uint8_t>(heights.size() - 1, 1)),
               std::invalid_argument);
  EXPECT_THROW(BackgroundModel::fromHeights(grid, 0.0, 1.0, heights,
                                            std::vector<std::uint8_t>(heights.size() + 1, 1)),
               std::invalid_argument);
  EXPECT_THROW(BackgroundModel::fromHeights(grid, 0.0, 1.0, std::vector<float>(3, 0.0f)),
               std::invalid_argument);
}

// robotHidden: 1 only for a cell seen in too few frames and robot-hidden in at least half of the
// frames it went unseen; 0 for an unseen cell the robot did not hide (out of view, dropout) and
// for an observed cell, even one the robot hid sometimes.
TEST(BackgroundBuilder, RobotHiddenMarksOnlyUnobservedCellsTheRobotHid) {
  BackgroundConfig cfg;
  cfg.frames = 6;
  cfg.min_valid_share = 0.5;  // 3 of 6 frames
  BackgroundBuilder builder(5, cfg, 0.0);
  const float n = kNaN;
  // cell 0: never seen, hidden in 5 of 6           → 1
  // cell 1: never seen, never hidden (dropout)      → 0
  // cell 2: seen 4 of 6, hidden in the other 2      → 0 (observed)
  // cell 3: seen 1 of 6, hidden in 3 of the 5 unseen → 1
  // cell 4: seen 1 of 6, hidden in 2 of the 5 unseen → 0 (not most)
  const std::vector<std::vector<float>> h{{n, n, 0.1f, 0.2f, 0.3f}, {n, n, 0.1f, n, n},
                                          {n, n, 0.1f, n, n},       {n, n, 0.1f, n, n},
                                          {n, n, n, n, n},          {n, n, n, n, n}};
  const std::vector<std::vector<std::uint8_t>> hid{{0, 0, 0, 0, 0}, {1, 0, 0, 1, 1},
                                                   {1, 0, 0, 1, 1}, {1, 0, 0, 1, 0},
                                                   {1, 0, 1, 0, 0}, {1, 0, 1, 0, 0}};
  for (size_t f = 0; f < h.size(); ++f) builder.add(h[f], hid[f]);
  ASSERT_TRUE(builder.complete());
  EXPECT_EQ(builder.observed(), (std::vector<std::uint8_t>{0, 0, 1, 0, 0}));
  EXPECT_EQ(builder.robotHidden(), (std::vector<std::uint8_t>{1, 0, 0, 1, 0}));
  // Without hidden flags nothing is robot-hidden.
  BackgroundBuilder plain(5, cfg, 0.0);
  for (const auto& f : h) plain.add(f);
  EXPECT_EQ(plain.robotHidden(), std::vector<std::uint8_t>(5, 0));
}

}  // namespace
}  // namespace cellguard::perception
