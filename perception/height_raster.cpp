// The Rasteriser's per-frame pass (height_raster.hpp), steps 1-3 in one pass over the pixels.
// Its set-up is in height_raster_setup.cpp.

#include "perception/height_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "perception/cell_key.hpp"
#include "perception/mixed_pixels.hpp"
#include "perception/row_locate.hpp"
#include "perception/vector_clones.hpp"

namespace cellguard::perception {

namespace {
// The tag on a pixel's cell (cells are below 2^24) when its point lies in the robot body's box.
constexpr unsigned kNearBody = 1u << 30;
}  // namespace

// The per-point work shared by both entry points (rasterise and rasterisePoints); everything it
// touches stays in registers or in the cell arrays.
struct Rasteriser::Pass {
  Pass(const Rasteriser& r, const SelfFilter& f, HeightRaster& out)
      : filter(f),
        table_cell(r.table_cell_.data()),
        key(r.key_.data()),
        hidden(out.hidden.data()),
        robot_pixel(r.robot_pixel_.data()),
        robot_list(r.robot_list_) {
    const auto& cfg = r.grid_.config();
    const Eigen::Vector3f o = r.camera_.origin().cast<float>();
    const Eigen::Vector3f& lo = f.boundsLo();
    const Eigen::Vector3f& hi = f.boundsHi();
    k = {o.x(),
         o.y(),
         o.z(),
         static_cast<float>(cfg.origin_x),
         static_cast<float>(cfg.origin_y),
         static_cast<float>(1.0 / cfg.cell_size),
         static_cast<float>(r.grid_.width()),
         static_cast<float>(r.grid_.height()),
         r.grid_.width(),
         r.z_min_,
         r.z_max_,
         {lo.x(), lo.y(), lo.z()},
         {hi.x(), hi.y(), hi.z()}};
  }

  // Keeps point p of pixel i unless it lies outside the kept box or is the robot; returns its
  // cell, or -1 when it was not kept. The same tests as locateRow, one point at a time.
  int add(int i, const Eigen::Vector3f& p) {
    bool near_body = false;
    const int cell = locatePoint(k, p.x(), p.y(), p.z(), near_body);
    if (cell < 0) return -1;
    if (near_body && filter.isRobotWithinBounds(cell, p)) {
      robotPoint(i, cell);
      return -1;
    }
    keep(cell, p.z(), i);
    return cell;
  }

  // Out of line: the robot covers a small part of the image, and the hot loop stays small.
  __attribute__((noinline)) void robotPoint(int i, int cell) {
    ++robot;
    robot_pixel[i] = 1;
    robot_list.push_back(i);
    hidden[cell] = 1;
    const int shadow = table_cell[i];
    if (shadow >= 0) hidden[shadow] = 1;
  }

  // The highest point per cell, and of two at one height the lower pixel index (the first in
  // the image's order): one branch-free max of keys (which of two noisy neighbours is higher is
  // a coin toss for the predictor).
  void keep(int cell, float z, int i) { keep(cell, cellKey(z, i)); }
  void keep(int cell, std::uint64_t cell_key) { key[cell] = std::max(key[cell], cell_key); }

  // A point in the robot body's bounding box: the robot's, or kept.
  __attribute__((noinline)) void nearBody(int i, int cell, std::uint64_t cell_key,
                                          const Eigen::Vector3f& p) {
    if (filter.isRobotWithinBounds(cell, p)) {
      robotPoint(i, cell);
    } else {
      keep(cell, cell_key);
    }
  }

  const SelfFilter& filter;
  const int* table_cell;
  std::uint64_t* key;  // Rasteriser::key_, all 0 between passes
  std::uint8_t* hidden;
  std::uint8_t* robot_pixel;
  std::vector<int>& robot_list;
  RowLocateParams k;  // the camera origin, the grid, the kept box and the body's box
  int robot = 0;
};

void Rasteriser::begin(HeightRaster& out) const {
  const size_t cells = static_cast<size_t>(grid_.size());
  out.height.resize(cells);
  out.source.resize(cells);
  out.hidden.assign(cells, 0);
  out.occluded.resize(cells);
  robot_list_.clear();
}

void Rasteriser::finish(int robot, const DepthFrame* frame, const std::uint8_t* judge_occluded,
                        HeightRaster& out) const {
  out.known_cells = unpackCells(judge_occluded, out);
  markRobotHidden(out);
  judgeOccluded(frame, out);
  out.robot_points = robot;
  // Cleared pixel by pixel: the robot covers a small part of the image.
  for (const int i : robot_list_) robot_pixel_[static_cast<size_t>(i)] = 0;
}

namespace {

// unpackCells' two steps over one block of cells, each a loop the compiler vectorises (built
// for AVX2 and for the baseline, chosen when the program loads; integer and compare operations
// only, so both give the same results). Restrict: the arrays are distinct.
CELLGUARD_VECTOR_CLONES
void unpackKeys(std::uint64_t* __restrict key, float* __restrict height, int* __restrict source,
                std::size_t n) {
  for (std::size_t c = 0; c < n; ++c) {
    const std::uint64_t k = key[c];
    key[c] = 0;
    height[c] = keyHeight(k);  // NaN when no point was kept
    source[c] = keyPixel(k);   // -1 then
  }
}

// Drops the highest points seen far below a measured surface (under `under`, in a cell with
// top = 1); marks the unseen cells to judge for occluded (judged = 1 and wanted != 0). Returns
// the number of seen cells.
CELLGUARD_VECTOR_CLONES
int markSeen(float* __restrict height, int* __restrict source, std::uint8_t* __restrict hidden,
             std::uint8_t* __restrict unseen, const std::uint8_t* __restrict top,
             const std::uint8_t* __restrict judged, const std::uint8_t* __restrict wanted,
             float under, std::size_t n) {
  int known = 0;
  for (std::size_t c = 0; c < n; ++c) {
    const float z = height[c];
    const int under_surface = top[c] & (z < under);  // NaN compares false
    const int seen = (z == z) & (under_surface ^ 1);
    height[c] = under_surface ? std::numeric_limits<float>::quiet_NaN() : z;
    source[c] |= -under_surface;
    hidden[c] &= static_cast<std::uint8_t>(seen ^ 1);
    unseen[c] = static_cast<std::uint8_t>((seen ^ 1) & judged[c] & (wanted[c] != 0));
    known += seen;
  }
  return known;
}

// The keep loop's inputs for pixels [first, last] of the row starting at pixel `row`: each
// pixel's key, and its cell tagged with kNearBody when the point lies in the robot body's box
// (a dropped pixel's -1 stays -1). One loop the compiler vectorises, so the scalar keep loop
// does one compare per pixel.
CELLGUARD_VECTOR_CLONES
void tagRow(const float* __restrict z, const std::int32_t* __restrict near_body, int row, int first,
            int last, int* __restrict cells, std::uint64_t* __restrict keys) {
  for (int u = first; u <= last; ++u) {
    keys[u] = cellKey(z[u], row + u);
    cells[u] |= near_body[u] & static_cast<int>(kNearBody);
  }
}

}  // namespace

int Rasteriser::unpackCells(const std::uint8_t* judge_occluded, HeightRaster& out) const {
  // In blocks that stay in the L1 cache between the two steps.
  constexpr std::size_t kBlock = 1024;
  // Without a mask every judged cell is wanted: judged_ itself serves as the mask.
  const std::uint8_t* wanted = judge_occluded ? judge_occluded : judged_.data();
  int known = 0;
  for (std::size_t c = 0, n = out.height.size(); c < n; c += kBlock) {
    const std::size_t m = std::min(kBlock, n - c);
    unpackKeys(key_.data() + c, out.height.data() + c, out.source.data() + c, m);
    // out.occluded holds the unseen marks for judgeOccluded, which replaces them.
    known += markSeen(out.height.data() + c, out.source.data() + c, out.hidden.data() + c,
                      out.occluded.data() + c, top_.data() + c, judged_.data() + c, wanted + c,
                      under_, m);
  }
  return known;
}

void Rasteriser::markRobotHidden(HeightRaster& out) const {
  // From the robot's pixels (a small part of the image) to the judged cells whose background
  // surface each one images: those with no point of their own are robot-hidden.
  const float* height = out.height.data();
  std::uint8_t* hidden = out.hidden.data();
  for (const int i : robot_list_) {
    for (int c = surface_head_[static_cast<size_t>(i)]; c >= 0;
         c = surface_next_[static_cast<size_t>(c)]) {
      if (std::isnan(height[c])) hidden[c] = 1;
    }
  }
}

void Rasteriser::judgeOccluded(const DepthFrame* frame, HeightRaster& out) const {
  // The marked cells only (unseen, judged, wanted: from unpackCells), each by the pixel that
  // would image its background surface: a depth reading there that is not the robot means
  // something else is in front.
  std::uint8_t* occluded = out.occluded.data();
  if (!frame) {
    std::fill(out.occluded.begin(), out.occluded.end(), 0);
    return;
  }
  const std::uint16_t* depth = frame->depth_mm.data();
  const int* surface = surface_pixel_.data();
  const std::uint8_t* robot_pixel = robot_pixel_.data();
  const std::uint16_t min_mm = min_mm_, max_mm = max_mm_;
  for (size_t c = 0, n = out.occluded.size(); c < n; ++c) {
    // Eight cells at a time past the unmarked ones.
    std::uint64_t word = 0;
    if (c % 8 == 0 && c + 8 <= n && (std::memcpy(&word, occluded + c, 8), word == 0)) {
      c += 7;
      continue;
    }
    if (!occluded[c]) continue;
    const int pixel = surface[c];
    const std::uint16_t d = pixel >= 0 && !robot_pixel[pixel] ? depth[pixel] : 0;
    occluded[c] = d != 0 && d >= min_mm && d <= max_mm;
  }
}

void Rasteriser::fillPoints(const DepthFrame& frame, const std::vector<std::uint8_t>& cells,
                            HeightRaster& out) const {
  fillPoints(frame, cells, out, 0, cells.size());
}

void Rasteriser::fillPoints(const DepthFrame& frame, const std::vector<std::uint8_t>& cells,
                            HeightRaster& out, std::size_t begin, std::size_t end,
                            int camera) const {
  out.point.resize(out.height.size());
  const std::uint16_t* depth = frame.depth_mm.data();
  const std::uint8_t* wanted = cells.data();
  const size_t n = std::min({end, cells.size(), out.source.size()});
  for (size_t c = begin; c < n; ++c) {
    // Eight cells at a time past the unwanted ones (most of the grid).
    std::uint64_t word = 0;
    if (c % 8 == 0 && c + 8 <= n && (std::memcpy(&word, wanted + c, 8), word == 0)) {
      c += 7;
      continue;
    }
    const int i = out.source[c];
    if (!wanted[c] || i < 0) continue;
    if (camera >= 0 && out.camera[c] != camera) continue;
    out.point[c] = pointOf(i, depth[i]);
  }
}

void Rasteriser::rasterise(const DepthFrame& frame, const SelfFilter& filter, HeightRaster& out,
                           const geometry::Mask* judge_occluded) const {
  if (judge_occluded &&
      (judge_occluded->width() != grid_.width() || judge_occluded->height() != grid_.height())) {
    throw std::invalid_argument(
        "rasteriser: the mask of cells to judge is " + std::to_string(judge_occluded->width()) +
        " x " + std::to_string(judge_occluded->height()) + " cells, the grid " +
        std::to_string(grid_.width()) + " x " + std::to_string(grid_.height()));
  }
  begin(out);
  Pass pass(*this, filter, out);
  const std::uint16_t* depth = frame.depth_mm.data();
  for (size_t v = 0; v < row_span_.size(); ++v) {
    rasteriseRow(static_cast<int>(v), depth, pass);
  }
  finish(pass.robot, &frame, judge_occluded ? judge_occluded->data().data() : nullptr, out);
}

void Rasteriser::rasteriseRow(int v, const std::uint16_t* depth, Pass& pass) const {
  const auto [span_first, span_last] = row_span_[static_cast<size_t>(v)];
  if (span_last < span_first) return;
  const int row = v * image_width_;
  const std::uint16_t* d = depth + row;
  const std::int16_t* lo = reach_lo_.data() + row;
  const std::int16_t* hi = reach_hi_.data() + row;
  std::uint8_t* in = inbox_.data();
  // Vectorises: signed 16-bit compares (a depth of 32768 mm or more reads negative and fails, as
  // it should: the reach lies within the camera's valid range, which drops invalid depths too).
  for (int u = span_first; u <= span_last; ++u) {
    const auto x = static_cast<std::int16_t>(d[u]);
    in[u] = static_cast<std::uint8_t>((x >= lo[u]) & (x <= hi[u]));
  }
  // Most of the span sees the floor around the table: only [first, last] can be kept.
  int first = span_first, last = span_last;
  // Eight flags at a time over the runs of floor pixels (they are 0 or 1 bytes).
  std::uint64_t word = 0;
  while (first + 7 <= last && (std::memcpy(&word, in + first, 8), word == 0)) first += 8;
  while (first <= last && !in[first]) ++first;
  while (last - 7 >= first && (std::memcpy(&word, in + last - 7, 8), word == 0)) last -= 8;
  while (last >= first && !in[last]) --last;
  if (last < first) return;
  if (gap_mm_ > 0) {
    flagMixedPixels(depth, image_width_, camera_.height(), v, gap_mm_, first, last, mixed_.data());
  }
  // One lane-wide flag per pixel for locateRow (this loop vectorises; byte flags would not load
  // well into its lanes).
  const std::uint8_t* mixed = mixed_.data();
  std::int32_t* candidate = row_candidate_.data();
  for (int u = first; u <= last; ++u)
    candidate[u] = -static_cast<std::int32_t>(in[u] & ~mixed[u] & 1);
  const float* rx = ray_x_.data() + row;
  const float* ry = ray_y_.data() + row;
  const float* rz = ray_z_.data() + row;
  locateRow(pass.k, d, rx, ry, rz, candidate, first, last, row_cell_.data(), row_z_.data(),
            row_near_body_.data());
  int* cells = row_cell_.data();
  std::uint64_t* keys = row_key_.data();
  tagRow(row_z_.data(), row_near_body_.data(), row, first, last, cells, keys);
  // A local copy: stores into the cell arrays could alias the members of a Pass in memory, so
  // the compiler would reload every constant once per pixel.
  Pass local = pass;
  for (int u = first; u <= last; ++u) {
    const int cell = cells[u];
    if (static_cast<unsigned>(cell) < kNearBody) {
      local.keep(cell, keys[u]);
    } else if (cell >= 0) {
      local.nearBody(row + u, cell & ~kNearBody, keys[u], pointOf(row + u, d[u]));
    }
  }
  pass.robot = local.robot;
}

Eigen::Vector3f Rasteriser::pointOf(int pixel, std::uint16_t depth_mm) const {
  const float s = static_cast<float>(depth_mm) * 0.001f;
  const Eigen::Vector3f o = camera_.origin().cast<float>();
  const size_t i = static_cast<size_t>(pixel);
  return {o.x() + s * ray_x_[i], o.y() + s * ray_y_[i], o.z() + s * ray_z_[i]};
}

void Rasteriser::rasterisePoints(const float* xyz, std::size_t stride, const SelfFilter& filter,
                                 HeightRaster& out, const DepthFrame* frame) const {
  begin(out);
  Pass pass(*this, filter, out);
  for (size_t v = 0; v < row_span_.size(); ++v) {
    const int row = static_cast<int>(v) * image_width_;
    for (int i = row + row_span_[v].first; i <= row + row_span_[v].second; ++i) {
      const float* p = xyz + static_cast<size_t>(i) * stride;
      pass.add(i, Eigen::Vector3f(p[0], p[1], p[2]));
    }
  }
  finish(pass.robot, frame, nullptr, out);
}

}  // namespace cellguard::perception
