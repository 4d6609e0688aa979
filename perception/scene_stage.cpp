// Steps 4-5 (ChangeStage) and the scene checks of step 7 (SceneStage): unseen danger, blind
// cells, a moved camera. The cell loops here are written for speed; what they find is handed
// to the decision (perception/decision.cpp) as plain facts.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "perception/camera_stage.hpp"
#include "perception/monitor_stages.hpp"
#include "perception/unseen_flood.hpp"

namespace cellguard::perception {

ChangeStage::ChangeStage(const MonitorSetup& s, const geometry::WorkspaceGrid& g)
    : tau(static_cast<float>(s.detection.change_threshold)),
      wide_square(static_cast<int>(std::lround(s.detection.min_change_width / s.grid.cell_size))),
      grid(g),
      clusterer(g.width(), g.height(), g.cellSize(), s.detection) {}

namespace {

// The rows [first, second) of a width-wide row-major mask that hold every set cell ({0, 0} for
// none): the zero runs before the first and after the last set cell, eight cells at a time.
std::pair<int, int> setRows(const std::vector<std::uint8_t>& mask, int width) {
  const std::uint8_t* m = mask.data();
  size_t first = 0, last = mask.size();
  std::uint64_t word = 0;
  while (first + 8 <= last && (std::memcpy(&word, m + first, 8), word == 0)) first += 8;
  while (first < last && !m[first]) ++first;
  if (first == last) return {0, 0};
  while (last > first + 8 && (std::memcpy(&word, m + last - 8, 8), word == 0)) last -= 8;
  while (!m[last - 1]) --last;
  const size_t w = static_cast<size_t>(width);
  return {static_cast<int>(first / w), static_cast<int>((last - 1) / w + 1)};
}

// Zeroes the rows [rows.first, rows.second) of a width-wide row-major mask.
void clearRows(std::vector<std::uint8_t>& mask, int width, std::pair<int, int> rows) {
  const size_t w = static_cast<size_t>(width);
  if (rows.second <= rows.first) return;
  std::memset(mask.data() + static_cast<size_t>(rows.first) * w, 0,
              static_cast<size_t>(rows.second - rows.first) * w);
}

}  // namespace

int ChangeStage::compare(const BackgroundModel& model, const HeightRaster& current) {
  markChanges(model.heights(), current.height, tau, changed, &model.observed());
  // The thin-change filter looks only at the rows between the first and the last change: a
  // hand or an arm covers a few of the grid's rows, and the rest of wide_changes stays 0.
  const int w = grid.width();
  const std::pair<int, int> rows = setRows(changed, w);
  if (wide_changes.size() != changed.size()) {
    wide_changes.assign(changed.size(), 0);
  } else {
    clearRows(wide_changes, w, wide_rows);
  }
  const size_t begin = static_cast<size_t>(rows.first) * static_cast<size_t>(w);
  const size_t end = static_cast<size_t>(rows.second) * static_cast<size_t>(w);
  std::memcpy(wide_changes.data() + begin, changed.data() + begin, end - begin);
  wide_count = keepWideChanges(wide_changes, w, grid.height(), wide_square,
                               {0, rows.first, w, rows.second}, scratch, &wide_rows);
  return wide_count;
}

void ChangeStage::cluster(const CameraStage& cameras, HeightRaster& current) {
  const size_t w = static_cast<size_t>(grid.width());
  cameras.fillPoints(wide_changes, current, static_cast<size_t>(wide_rows.first) * w,
                     static_cast<size_t>(wide_rows.second) * w);
  clusterer.cluster(wide_changes, current.point, clusters, wide_rows);
}

SceneStage::SceneStage(const MonitorSetup& s, const geometry::WorkspaceGrid& g)
    : setup_(s),
      grid_(g),
      blind_share_(s.monitor.fail_safe.invalid_frames),
      camera_moved_(s.monitor.fail_safe.camera_moved_frames),
      unseen_danger_(static_cast<size_t>(g.size()), 0),
      blind_(static_cast<size_t>(g.size()), 0),
      visited_(static_cast<size_t>(g.size()), 0),
      wide_blind_(static_cast<size_t>(g.size()), 0) {}

void SceneStage::clear() {
  for (const int c : unseen_cells_) unseen_danger_[static_cast<size_t>(c)] = 0;
  for (const int c : blind_cells_) blind_[static_cast<size_t>(c)] = 0;
  unseen_cells_.clear();
  blind_cells_.clear();
  stack_.clear();
}

void SceneStage::scan(const geometry::Zones& zones, const BackgroundModel& model,
                      const HeightRaster& current, const std::vector<std::uint8_t>& wide,
                      int wide_count) {
  // Everything that looks at every cell: unseen-danger seeds, blind cells and the counts for
  // the scene checks. Z_d and Z_r lie within zones.bounds; outside it only the static counts
  // need a look, which are whole-grid totals (the raster's known cells, the kept changes) less
  // those of Z_r.
  clear();
  const std::uint8_t* danger = zones.danger.data().data();
  const std::uint8_t* robot = zones.robot.data().data();
  const std::uint8_t* observed = model.observed().data();
  const std::uint8_t* hidden = current.hidden.data();
  const std::uint8_t* occluded = current.occluded.data();
  const float* height = current.height.data();
  const std::uint8_t* wide_changed = wide.data();
  // Local sums: kept in registers (through counts_ they would be stored at every cell, as the
  // byte stores to the seeds could alias them), so that the counting loop vectorises.
  int danger_cells = 0, watchable = 0, blind_cells = 0, robot_known = 0, robot_changed = 0;
  const geometry::CellBox& box = zones.bounds;
  seed_row_.resize(static_cast<size_t>(std::max(0, box.x1 - box.x0)) + 8);
  known_row_.resize(seed_row_.size());
  // Restrict: the row scratch aliases none of the grid's arrays (else the compiler would need a
  // run-time alias check per array, more than it makes, and would not vectorise).
  std::uint8_t* __restrict seed = seed_row_.data();
  std::uint8_t* __restrict known_row = known_row_.data();
  for (int y = box.y0; y < box.y1; ++y) {
    const int begin = y * grid_.width() + box.x0, end = y * grid_.width() + box.x1;
    // The row's known flags first, as bytes: with the heights' floats among the byte masks the
    // loop below would not vectorise.
    for (int c = begin; c < end; ++c) {
      const size_t i = static_cast<size_t>(c);
      known_row[c - begin] = height[i] == height[i] ? 1 : 0;
    }
    // The counts, without branches (they vectorise), and the seeds of the unseen-danger flood:
    // the unseen cells of Z_d.
    for (int c = begin; c < end; ++c) {
      const size_t i = static_cast<size_t>(c);
      const int known = known_row[c - begin];
      const int in_danger = danger[i], in_robot = robot[i], seen_before = observed[i];
      danger_cells += in_danger;
      watchable += in_danger & seen_before;
      // Blind means no depth where the camera should see this cell's surface. A cell hidden by
      // the robot or by something else in front (its pixel reads a depth), or never seen while
      // learning (the floor in the table's shadow), says nothing about the sensor; an
      // intrusion there is caught where it is seen, or by the unseen-Z_d rule.
      const int excused = hidden[i] | occluded[i] | (seen_before ^ 1);
      blind_cells += in_danger & (known ^ 1) & (excused ^ 1);
      robot_known += in_robot & known;
      robot_changed += in_robot & wide_changed[i];
      seed[c - begin] = static_cast<std::uint8_t>(in_danger & (known ^ 1));
    }
    seedRow(zones, y, begin, end, current, observed);
  }
  CellCounts& n = counts_ = {};
  n.danger = danger_cells;
  n.watchable = watchable;
  n.blind = blind_cells;
  n.static_known = current.known_cells - robot_known;
  n.static_changed = wide_count - robot_changed;
  // Unseen cells joined to an unseen part of Z_d: a hand there may reach into Z_d unseen. The
  // flood runs through cells that are unseen now, not through those never seen (the floor in
  // the table's shadow), which would join every change along the table's edge to Z_d.
  floodUnseen(grid_.width(), grid_.height(), current.height.data(), model.observed().data(), stack_,
              unseen_danger_.data(), unseen_cells_, flood_runs_);
}

void SceneStage::seedRow(const geometry::Zones& zones, int y, int begin, int end,
                         const HeightRaster& current, const std::uint8_t* observed) {
  // Eight at a time past the cells that are no seed (most). Only seeds next to a cell outside
  // Z_d can spread the flood: every unseen cell of Z_d is a seed already.
  const std::uint8_t* seed = seed_row_.data();
  const std::uint8_t* hidden = current.hidden.data();
  const std::uint8_t* occluded = current.occluded.data();
  for (int c = begin; c < end; ++c) {
    std::uint64_t word = 0;
    if (c + 8 <= end && (std::memcpy(&word, seed + (c - begin), 8), word == 0)) {
      c += 7;
      continue;
    }
    if (!seed[c - begin]) continue;
    const size_t i = static_cast<size_t>(c);
    unseen_danger_[i] = 1;
    unseen_cells_.push_back(c);
    if (!(hidden[i] | occluded[i] | (observed[i] ^ 1))) {
      blind_[i] = 1;
      blind_cells_.push_back(c);
    }
    if (!insideDanger(zones, c - y * grid_.width(), y)) stack_.push_back(c);
  }
}

bool SceneStage::insideDanger(const geometry::Zones& zones, int x, int y) const {
  // The cell's row and column are given: a division per seed costs more than the test.
  const int w = grid_.width(), h = grid_.height();
  const std::uint8_t* danger = zones.danger.data().data();
  if (x > 0 && y > 0 && x + 1 < w && y + 1 < h) {  // all eight neighbours in the grid: no branch
    const std::uint8_t* up = danger + static_cast<size_t>(y - 1) * static_cast<size_t>(w) + x;
    const std::uint8_t* mid = up + w;
    const std::uint8_t* down = mid + w;
    int all = 1;
    for (int k = -1; k <= 1; ++k) all &= (up[k] != 0) & (mid[k] != 0) & (down[k] != 0);
    return all != 0;
  }
  for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1); ++ny) {
    const std::uint8_t* row = danger + static_cast<size_t>(ny) * static_cast<size_t>(w);
    for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx) {
      if (!row[nx]) return false;
    }
  }
  return true;
}

bool SceneStage::nearUnseenDanger(int cell) const {
  const int w = grid_.width(), h = grid_.height(), x = cell % w, y = cell / w;
  for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1); ++ny) {
    for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx) {
      if (unseen_danger_[static_cast<size_t>(ny * w + nx)]) return true;
    }
  }
  return false;
}

}  // namespace cellguard::perception
