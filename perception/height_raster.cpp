#include "perception/height_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "perception/mixed_pixels.hpp"
#include "perception/row_locate.hpp"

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
  reach_lo_.assign(rays.size(), 1);
  reach_hi_.assign(rays.size(), 0);
  for (size_t i = 0; i < rays.size(); ++i) {
    const Reach r = reachOf(rays[i]);
    reach_lo_[i] = static_cast<std::int16_t>(r.lo);
    reach_hi_[i] = static_cast<std::int16_t>(r.hi);
  }
  inbox_.assign(static_cast<size_t>(camera.width()) + 8, 0);
  mixed_.assign(static_cast<size_t>(camera.width()), 0);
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
  row_near_body_.assign(static_cast<size_t>(camera.width()), 0);
  setBackground({});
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

void Rasteriser::setBackground(const std::vector<float>& heights) {
  surface_pixel_.resize(static_cast<size_t>(grid_.size()));
  for (int c = 0; c < grid_.size(); ++c) {
    const size_t i = static_cast<size_t>(c);
    surface_pixel_[i] = surfacePixel(c, i < heights.size() ? heights[i] : table_height_);
  }
}

void Rasteriser::updateBackground(const std::vector<int>& cells,
                                  const std::vector<float>& heights) {
  for (size_t k = 0; k < cells.size() && k < heights.size(); ++k) {
    const size_t c = static_cast<size_t>(cells[k]);
    surface_pixel_[c] = surfacePixel(cells[k], heights[k]);
  }
}

// The per-point work shared by both entry points; everything it touches stays in registers or
// in the cell arrays.
struct Rasteriser::Pass {
  Pass(const Rasteriser& r, const SelfFilter& f, HeightRaster& out)
      : filter(f),
        table_cell(r.table_cell_.data()),
        best(out.height.data()),
        source(out.source.data()),
        hidden(out.hidden.data()),
        robot_pixel(r.robot_pixel_.data()),
        robot_list(r.robot_list_) {
    const auto& cfg = r.grid_.config();
    ox = static_cast<float>(cfg.origin_x);
    oy = static_cast<float>(cfg.origin_y);
    inv = static_cast<float>(1.0 / cfg.cell_size);
    w = static_cast<float>(r.grid_.width());
    h = static_cast<float>(r.grid_.height());
    width = r.grid_.width();
    z_min = r.z_min_;
    z_max = r.z_max_;
    lo = f.boundsLo();
    hi = f.boundsHi();
    const Eigen::Vector3f o = r.camera_.origin().cast<float>();
    locate = {o.x(),
              o.y(),
              o.z(),
              ox,
              oy,
              inv,
              w,
              h,
              width,
              z_min,
              z_max,
              {lo.x(), lo.y(), lo.z()},
              {hi.x(), hi.y(), hi.z()}};
  }

  // Keeps point p of pixel i unless it lies outside the kept box or is the robot; returns its
  // cell, or -1 when it was not kept.
  int add(int i, const Eigen::Vector3f& p) {
    const float gx = (p.x() - ox) * inv, gy = (p.y() - oy) * inv;
    // NaN points fail every comparison and are skipped here.
    if (!(gx >= 0.0f && gx < w && gy >= 0.0f && gy < h && p.z() >= z_min && p.z() <= z_max)) {
      return -1;
    }
    const int cell = static_cast<int>(gy) * width + static_cast<int>(gx);
    // The body's box is tested here, on copies in registers: most points lie outside it.
    if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all() &&
        filter.isRobotWithinBounds(cell, p)) {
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

  void keep(int cell, float z, int i) {
    // Branch-free max: which of two noisy neighbours is higher is a coin toss for the predictor.
    // (The compiler turns a ternary back into a branch; masks and maxss it cannot.)
    const float old = best[cell];
    const int keep = -static_cast<int>(!(z > old));
    best[cell] = std::max(old, z);
    source[cell] = (source[cell] & keep) | (i & ~keep);
  }

  const SelfFilter& filter;
  const int* table_cell;
  float* best;
  int* source;
  std::uint8_t* hidden;
  std::uint8_t* robot_pixel;
  std::vector<int>& robot_list;
  float ox, oy, inv, w, h, z_min, z_max;
  Eigen::Vector3f lo, hi;
  int width;
  int robot = 0;
  RowLocateParams locate;
};

void Rasteriser::begin(HeightRaster& out) const {
  const size_t cells = static_cast<size_t>(grid_.size());
  out.height.assign(cells, -std::numeric_limits<float>::infinity());
  out.source.resize(cells);
  out.hidden.assign(cells, 0);
  out.occluded.assign(cells, 0);
  robot_list_.clear();
}

void Rasteriser::finish(int robot, const DepthFrame* frame, HeightRaster& out) const {
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  constexpr float kNone = -std::numeric_limits<float>::infinity();
  const std::uint16_t* depth = frame ? frame->depth_mm.data() : nullptr;
  // Plain pointers: stores through them could alias the vectors' own members.
  float* height = out.height.data();
  int* source = out.source.data();
  std::uint8_t* hidden = out.hidden.data();
  std::uint8_t* occluded = out.occluded.data();
  const int* surface = surface_pixel_.data();
  const std::uint8_t* robot_pixel = robot_pixel_.data();
  const std::uint16_t min_mm = min_mm_, max_mm = max_mm_;
  for (size_t c = 0, n = out.height.size(); c < n; ++c) {
    if (height[c] != kNone) {
      hidden[c] = 0;
      continue;
    }
    height[c] = kNaN;
    source[c] = -1;
    const int pixel = surface[c];
    if (pixel < 0) continue;
    if (robot_pixel[pixel]) {
      hidden[c] = 1;
    } else if (depth) {
      const std::uint16_t d = depth[pixel];
      occluded[c] = d != 0 && d >= min_mm && d <= max_mm;
    }
  }
  out.robot_points = robot;
  // Cleared pixel by pixel: the robot covers a small part of the image.
  for (const int i : robot_list_) robot_pixel_[static_cast<size_t>(i)] = 0;
}

void Rasteriser::fillPoints(const DepthFrame& frame, const std::vector<std::uint8_t>& cells,
                            HeightRaster& out) const {
  out.point.resize(out.height.size());
  const std::uint16_t* depth = frame.depth_mm.data();
  const std::uint8_t* wanted = cells.data();
  const size_t n = std::min(cells.size(), out.source.size());
  for (size_t c = 0; c < n; ++c) {
    // Eight cells at a time past the unwanted ones (most of the grid).
    std::uint64_t word = 0;
    if (c % 8 == 0 && c + 8 <= n && (std::memcpy(&word, wanted + c, 8), word == 0)) {
      c += 7;
      continue;
    }
    const int i = out.source[c];
    if (!wanted[c] || i < 0) continue;
    out.point[c] = pointOf(i, depth[i]);
  }
}

void Rasteriser::rasterise(const DepthFrame& frame, const SelfFilter& filter,
                           HeightRaster& out) const {
  begin(out);
  Pass pass(*this, filter, out);
  const std::uint16_t* depth = frame.depth_mm.data();
  for (size_t v = 0; v < row_span_.size(); ++v) {
    rasteriseRow(static_cast<int>(v), depth, pass);
  }
  finish(pass.robot, &frame, out);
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
  const float* rx = ray_x_.data() + row;
  const float* ry = ray_y_.data() + row;
  const float* rz = ray_z_.data() + row;
  locateRow(pass.locate, d, rx, ry, rz, in, mixed_.data(), first, last, row_cell_.data(),
            row_z_.data(), row_near_body_.data());
  // A local copy: stores into the cell arrays could alias the members of a Pass in memory, so
  // the compiler would reload every constant once per pixel.
  Pass local = pass;
  const int* cells = row_cell_.data();
  const float* z = row_z_.data();
  const std::int32_t* near_body = row_near_body_.data();
  for (int u = first; u <= last; ++u) {
    const int cell = cells[u];
    if (cell < 0) continue;
    if (near_body[u] && local.filter.isRobotWithinBounds(cell, pointOf(row + u, d[u]))) {
      local.robotPoint(row + u, cell);
      continue;
    }
    local.keep(cell, z[u], row + u);
  }
  pass.robot = local.robot;
}

Eigen::Vector3f Rasteriser::pointOf(int pixel, std::uint16_t depth_mm) const {
  const float s = static_cast<float>(depth_mm) * 0.001f;
  const Eigen::Vector3f o = camera_.origin().cast<float>();
  const size_t i = static_cast<size_t>(pixel);
  return {o.x() + s * ray_x_[i], o.y() + s * ray_y_[i], o.z() + s * ray_z_[i]};
}

void Rasteriser::rasterise(const Cloud& cloud, const SelfFilter& filter, HeightRaster& out,
                           const DepthFrame* frame) const {
  begin(out);
  Pass pass(*this, filter, out);
  const pcl::PointXYZ* pts = cloud.points.data();
  for (size_t v = 0; v < row_span_.size(); ++v) {
    const int row = static_cast<int>(v) * image_width_;
    for (int i = row + row_span_[v].first; i <= row + row_span_[v].second; ++i) {
      pass.add(i, Eigen::Vector3f(pts[i].x, pts[i].y, pts[i].z));
    }
  }
  finish(pass.robot, frame, out);
}

}  // namespace cellguard::perception
