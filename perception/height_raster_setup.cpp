// The Rasteriser's set-up (height_raster.hpp): per-pixel rays' reach into the kept box, row
// spans, table cells, and the background's surface pixels. The per-frame pass is in
// height_raster.cpp.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "perception/height_raster.hpp"

namespace cellguard::perception {

namespace {

std::uint16_t millimetres(double metres) {
  return static_cast<std::uint16_t>(std::lround(std::clamp(metres * 1000.0, 0.0, 65535.0)));
}

// Per image row, the first and last pixel whose ray crosses the grid's column at a height in
// [z_min, z_max]; {0, -1} for a row that never does.
RowSpans workspaceSpans(const geometry::WorkspaceGrid& grid, const geometry::PinholeCamera& camera,
                        double z_min, double z_max) {
  const auto& rays = camera.robotRays();
  const Eigen::Vector3d& o = camera.origin();
  std::vector<std::pair<int, int>> spans(static_cast<size_t>(camera.height()), {0, -1});
  const auto& g = grid.config();
  const double x0 = g.origin_x, x1 = g.origin_x + g.width * g.cell_size;
  const double y0 = g.origin_y, y1 = g.origin_y + g.height * g.cell_size;
  for (int v = 0; v < camera.height(); ++v) {
    auto& span = spans[static_cast<size_t>(v)];
    for (int u = 0; u < camera.width(); ++u) {
      const Eigen::Vector3d r = rays[static_cast<size_t>(v * camera.width() + u)].cast<double>();
      if (std::abs(r.z()) < 1e-12) continue;
      // The ray's xy is linear in height: its part between z_min and z_max spans this box.
      const double ta = (z_min - o.z()) / r.z(), tb = (z_max - o.z()) / r.z();
      const Eigen::Vector3d a = o + ta * r, b = o + tb * r;
      if ((ta <= 0.0 && tb <= 0.0) || std::max(a.x(), b.x()) < x0 || std::min(a.x(), b.x()) > x1 ||
          std::max(a.y(), b.y()) < y0 || std::min(a.y(), b.y()) > y1) {
        continue;
      }
      if (span.second < span.first) span.first = u;
      span.second = u;
    }
  }
  return spans;
}

}  // namespace

Rasteriser::Rasteriser(const geometry::WorkspaceGrid& grid, const geometry::PinholeCamera& camera,
                       double table_height, double max_height, double mixed_pixel_gap)
    : grid_(grid),
      camera_(camera),
      table_height_(static_cast<float>(table_height)),
      z_min_(static_cast<float>(table_height - kBelowTableMargin)),
      z_max_(static_cast<float>(table_height + max_height)),
      under_(static_cast<float>(table_height - kUnderSurfaceDepth)),
      gap_mm_(millimetres(mixed_pixel_gap)),
      min_mm_(millimetres(camera.config().min_range)),
      max_mm_(millimetres(camera.config().max_range)) {
  // The cell file refuses this too; a setup built in code must not slip past.
  if (camera.config().max_range > 32.767) {
    throw std::invalid_argument("rasteriser: camera max_range " +
                                std::to_string(camera.config().max_range) +
                                " m exceeds 32.767 m (depths are compared as 16-bit mm)");
  }
  // locateRow computes cell indices in floats.
  if (grid.size() >= (1 << 24)) {
    throw std::invalid_argument("rasteriser: the grid has " + std::to_string(grid.size()) +
                                " cells; at most 2^24 - 1 are supported");
  }
  const auto& rays = camera.robotRays();
  const Eigen::Vector3d& o = camera.origin();
  table_cell_.assign(rays.size(), -1);
  image_width_ = camera.width();
  row_span_ = workspaceSpans(grid_, camera, z_min_, z_max_);
  for (size_t i = 0; i < rays.size(); ++i) {
    const double rz = rays[i].z();
    if (std::abs(rz) < 1e-12) continue;
    const double t = (table_height - o.z()) / rz;
    if (!(t > 0.0)) continue;
    const auto cell = grid_.cellOf(o.x() + t * rays[i].x(), o.y() + t * rays[i].y());
    if (cell) table_cell_[i] = grid_.index(*cell);
  }
  robot_pixel_.assign(rays.size(), 0);
  key_.assign(static_cast<size_t>(grid_.size()), 0);
  reach_lo_.assign(rays.size(), 1);
  reach_hi_.assign(rays.size(), 0);
  for (size_t i = 0; i < rays.size(); ++i) {
    const Reach r = reachOf(rays[i]);
    reach_lo_[i] = static_cast<std::int16_t>(r.lo);
    reach_hi_[i] = static_cast<std::int16_t>(r.hi);
  }
  inbox_.assign(static_cast<size_t>(camera.width()) + 8, 0);
  mixed_.assign(static_cast<size_t>(camera.width()), 0);
  row_candidate_.assign(static_cast<size_t>(camera.width()), 0);
  ray_x_.reserve(rays.size());
  ray_y_.reserve(rays.size());
  ray_z_.reserve(rays.size());
  for (const Eigen::Vector3f& r : rays) {
    ray_x_.push_back(r.x());
    ray_y_.push_back(r.y());
    ray_z_.push_back(r.z());
  }
  row_cell_.assign(static_cast<size_t>(camera.width()), -1);
  row_z_.assign(static_cast<size_t>(camera.width()), 0.0f);
  row_key_.assign(static_cast<size_t>(camera.width()), 0);
  row_near_body_.assign(static_cast<size_t>(camera.width()), 0);
  setBackground({});  // the table plane; no measured surface yet, so every point is kept
}

Rasteriser::Reach Rasteriser::reachOf(const Eigen::Vector3f& ray) const {
  // The box grown by eps, far more than float rounding in the full path's box test.
  constexpr double kEps = 1e-5;  // [m]
  const auto& g = grid_.config();
  const double box[3][2] = {{g.origin_x - kEps, g.origin_x + g.width * g.cell_size + kEps},
                            {g.origin_y - kEps, g.origin_y + g.height * g.cell_size + kEps},
                            {z_min_ - kEps, z_max_ + kEps}};
  const Eigen::Vector3f o = camera_.origin().cast<float>();
  double t0 = 0.0, t1 = 65535e-3;  // [m] along the ray
  for (int k = 0; k < 3; ++k) {
    const double a = box[k][0] - o[k], b = box[k][1] - o[k];
    if (std::abs(ray[k]) < 1e-9) {
      if (a > 0.0 || b < 0.0) return {};
      continue;
    }
    const double ta = a / ray[k], tb = b / ray[k];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  const double lo = std::max<double>(std::floor(t0 * 1e3), std::max<int>(min_mm_, 1));
  // At most 32767: rasteriseRow compares depths as int16 (a 32 m range is no depth camera's).
  const double hi = std::min<double>({std::ceil(t1 * 1e3), static_cast<double>(max_mm_), 32767.0});
  if (!(hi >= lo)) return {};
  return {static_cast<std::uint16_t>(lo), static_cast<std::uint16_t>(hi)};
}

int Rasteriser::surfacePixel(int cell, float height) const {
  const Eigen::Vector2d xy = grid_.center(grid_.cellAt(cell));
  const float z = std::isnan(height) ? table_height_ : height;
  const auto uv = camera_.project({xy.x(), xy.y(), z});
  if (!uv) return -1;
  const long u = std::lround(uv->x()), v = std::lround(uv->y());
  if (u < 0 || v < 0 || u >= camera_.width() || v >= camera_.height()) return -1;
  return static_cast<int>(v * camera_.width() + u);
}

void Rasteriser::setBackground(const std::vector<float>& heights,
                               const std::vector<std::uint8_t>& observed) {
  const size_t n = static_cast<size_t>(grid_.size());
  surface_pixel_.assign(n, -1);
  top_.assign(n, 0);
  judged_.assign(n, 0);
  surface_head_.assign(static_cast<size_t>(camera_.width()) * camera_.height(), -1);
  surface_next_.assign(n, -1);
  for (size_t i = 0; i < n; ++i) {
    const float h = i < heights.size() ? heights[i] : table_height_;
    const bool measured = i < heights.size() && (observed.empty() || observed[i]);
    top_[i] = measured && h >= under_ ? 1 : 0;  // NaN compares false
    setSurface(static_cast<int>(i), surfacePixel(static_cast<int>(i), h),
               heights.empty() || observed.empty() || observed[i]);
  }
}

void Rasteriser::updateBackground(const std::vector<int>& cells,
                                  const std::vector<float>& heights) {
  for (size_t k = 0; k < cells.size() && k < heights.size(); ++k) {
    const size_t c = static_cast<size_t>(cells[k]);
    top_[c] = heights[k] >= under_ ? 1 : 0;
    setSurface(cells[k], surfacePixel(cells[k], heights[k]), true);
  }
}

void Rasteriser::setSurface(int cell, int pixel, bool judged) {
  const size_t c = static_cast<size_t>(cell);
  if (judged_[c] && surface_pixel_[c] >= 0) {  // unlink from the old pixel's list
    int* link = &surface_head_[static_cast<size_t>(surface_pixel_[c])];
    while (*link != cell) link = &surface_next_[static_cast<size_t>(*link)];
    *link = surface_next_[c];
    surface_next_[c] = -1;
  }
  surface_pixel_[c] = pixel;
  judged_[c] = judged ? 1 : 0;
  if (judged && pixel >= 0) {
    int& head = surface_head_[static_cast<size_t>(pixel)];
    surface_next_[c] = head;
    head = cell;
  }
}

}  // namespace cellguard::perception
