#include "calib/camera_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace cellguard::calib {
namespace {

constexpr float kNone = std::numeric_limits<float>::quiet_NaN();

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

// Sub-cell position of a minimum from its two neighbours (parabola), within ±0.5 cell.
double parabolaVertex(double left, double mid, double right) {
  const double curvature = left - 2 * mid + right;
  if (!(curvature > 0)) return 0;
  return std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
}

std::string fmtShift(const Eigen::Vector2d& v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "x %+.1f, y %+.1f mm", v.x() * 1e3, v.y() * 1e3);
  return buf;
}

}  // namespace

struct CameraAgreement::Camera {
  explicit Camera(const geometry::CameraConfig& config)
      : pinhole(config),
        table_depth(static_cast<size_t>(config.intrinsics.width) *
                        static_cast<size_t>(config.intrinsics.height),
                    0) {}
  geometry::PinholeCamera pinhole;
  std::vector<uint16_t> table_depth;  // per pixel the newest reading clear of the robot
  std::vector<RobotCells> sets;       // per frame set its robot cells (empty: no frame)
  std::vector<bool> seen;             // per frame set: the camera delivered a frame
  int frames = 0;
  long robot_cells = 0;
};

CameraAgreement::CameraAgreement(const std::vector<geometry::CameraConfig>& cameras,
                                 const geometry::WorkspaceGrid& grid,
                                 const CameraAgreementOptions& options)
    : grid_(grid), options_(options) {
  if (cameras.size() < 2) throw std::invalid_argument("CameraAgreement: needs at least 2 cameras");
  // The base stands on the table: table points next to it are not robot points.
  if (!std::isfinite(options_.robot.min_z))
    options_.robot.min_z = options_.table.table_height + 0.02;
  cameras_.reserve(cameras.size());
  for (const auto& c : cameras) cameras_.emplace_back(c);
}

CameraAgreement::~CameraAgreement() = default;

CameraAgreement::RobotCells CameraAgreement::robotCells(const Camera& c,
                                                        const std::vector<uint16_t>& depth,
                                                        const geometry::RobotBody& body) const {
  const RobotSurfacePoints near =
      robotSurfacePoints(depth, c.pinhole.config(), body, options_.robot);
  // Highest point per cell, as the monitor's raster keeps it.
  std::vector<std::pair<int, float>> cells;
  for (const auto& p : near.points) {
    const auto cell = grid_.cellOf(p.x(), p.y());
    if (cell) cells.emplace_back(grid_.index(*cell), static_cast<float>(p.z()));
  }
  std::sort(cells.begin(), cells.end());
  RobotCells out;
  for (const auto& [index, z] : cells) {
    if (!out.empty() && out.back().first == index)
      out.back().second = std::max(out.back().second, z);
    else
      out.emplace_back(index, z);
  }
  return out;
}

void CameraAgreement::add(const std::vector<std::vector<uint16_t>>& depth,
                          const std::vector<geometry::RobotBody>& bodies) {
  if (depth.size() != cameras_.size() || bodies.size() != cameras_.size())
    throw std::invalid_argument("CameraAgreement::add: one frame and one body per camera");
  for (size_t k = 0; k < cameras_.size(); ++k) {
    Camera& c = cameras_[k];
    c.seen.push_back(!depth[k].empty());
    c.sets.emplace_back();
    if (depth[k].empty()) continue;
    if (depth[k].size() != c.table_depth.size())
      throw std::invalid_argument("CameraAgreement::add: depth size does not match the camera");
    const geometry::RobotBody& body = bodies[k];
    const auto& rays = c.pinhole.robotRays();
    const TableCheckOptions& t = options_.table;
    for (size_t i = 0; i < depth[k].size(); ++i) {
      if (depth[k][i] == 0) continue;
      const Eigen::Vector3d p = c.pinhole.origin() + 1e-3 * depth[k][i] * rays[i].cast<double>();
      // Only points in checkTable's band can matter; the others need no body test.
      const bool candidate = std::abs(p.z() - t.table_height) <= t.search_band;
      if (candidate && body.signedDistance(p) <= options_.table_clearance) continue;
      c.table_depth[i] = depth[k][i];
    }
    c.sets.back() = robotCells(c, depth[k], body);
    c.frames += 1;
    c.robot_cells += static_cast<long>(c.sets.back().size());
  }
}

// Truncated mean |z_a(c) - z_b(c + shift)| over all sets, for every shift of ±max_shift_cells;
// the best, refined by a parabola per axis.
Eigen::Vector2d CameraAgreement::bestShift(int a, int b) const {
  const int r = std::max(0, options_.max_shift_cells);
  const int n = 2 * r + 1;
  const double cap = options_.robot.near_distance;
  std::vector<double> sum(static_cast<size_t>(n * n), 0.0);
  std::vector<long> count(static_cast<size_t>(n * n), 0);
  std::vector<float> map_b(static_cast<size_t>(grid_.size()), kNone);
  const auto& sa = cameras_[static_cast<size_t>(a)].sets;
  const auto& sb = cameras_[static_cast<size_t>(b)].sets;
  for (size_t s = 0; s < sa.size(); ++s) {
    for (const auto& [i, z] : sb[s]) map_b[static_cast<size_t>(i)] = z;
    for (const auto& [i, z] : sa[s]) {
      const geometry::Cell c = grid_.cellAt(i);
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const geometry::Cell o{c.ix + dx, c.iy + dy};
          if (!grid_.contains(o)) continue;
          const float zb = map_b[static_cast<size_t>(grid_.index(o))];
          if (std::isnan(zb)) continue;
          const size_t k = static_cast<size_t>((dy + r) * n + dx + r);
          sum[k] += std::min(cap, static_cast<double>(std::abs(z - zb)));
          count[k] += 1;
        }
    }
    for (const auto& [i, z] : sb[s]) map_b[static_cast<size_t>(i)] = kNone;
  }
  // A shift whose overlap is under half the unshifted one is not a fair comparison.
  const long min_count = std::max(1L, count[static_cast<size_t>(r * n + r)] / 2);
  std::vector<double> f(sum.size(), std::numeric_limits<double>::infinity());
  for (size_t k = 0; k < f.size(); ++k)
    if (count[k] >= min_count) f[k] = sum[k] / static_cast<double>(count[k]);
  const size_t best = static_cast<size_t>(std::min_element(f.begin(), f.end()) - f.begin());
  const int bx = static_cast<int>(best) % n, by = static_cast<int>(best) / n;
  const auto at = [&](int x, int y) { return f[static_cast<size_t>(y * n + x)]; };
  double fx = bx, fy = by;
  if (bx > 0 && bx < n - 1) fx += parabolaVertex(at(bx - 1, by), at(bx, by), at(bx + 1, by));
  if (by > 0 && by < n - 1) fy += parabolaVertex(at(bx, by - 1), at(bx, by), at(bx, by + 1));
  if (!std::isfinite(f[best])) return Eigen::Vector2d::Zero();
  return Eigen::Vector2d(fx - r, fy - r) * grid_.cellSize();
}

PairAgreement CameraAgreement::comparePair(int a, int b) const {
  PairAgreement p;
  p.a = a;
  p.b = b;
  std::vector<double> dz;
  std::vector<float> map_b(static_cast<size_t>(grid_.size()), kNone);
  const auto& sa = cameras_[static_cast<size_t>(a)].sets;
  const auto& sb = cameras_[static_cast<size_t>(b)].sets;
  for (size_t s = 0; s < sa.size(); ++s) {
    for (const auto& [i, z] : sb[s]) map_b[static_cast<size_t>(i)] = z;
    for (const auto& [i, z] : sa[s]) {
      const float zb = map_b[static_cast<size_t>(i)];
      if (!std::isnan(zb)) dz.push_back(std::abs(static_cast<double>(z - zb)));
    }
    for (const auto& [i, z] : sb[s]) map_b[static_cast<size_t>(i)] = kNone;
  }
  p.common_cells = static_cast<int>(dz.size());
  p.robot_median_m = quantile(dz, 0.5);
  p.robot_p95_m = quantile(dz, 0.95);
  if (p.common_cells > 0) p.robot_offset = bestShift(a, b);
  const bool enough = p.common_cells >= options_.min_common_cells;
  p.robot_pass = enough && p.robot_median_m <= options_.max_robot_median;
  p.offset_pass = enough && p.robot_offset.norm() <= options_.max_robot_offset;
  return p;
}

AgreementReport CameraAgreement::report() const {
  AgreementReport r;
  const Eigen::Vector2d centre = (options_.table.workspace_min + options_.table.workspace_max) / 2;
  char line[400];
  for (const auto& c : cameras_) {
    CameraPlane plane;
    plane.camera = c.pinhole.config().name;
    plane.frames = c.frames;
    plane.robot_cells = c.frames > 0 ? static_cast<double>(c.robot_cells) / c.frames : 0;
    plane.table = checkTable(c.table_depth, c.pinhole.config(), options_.table);
    plane.found = plane.table.inliers >= std::max(3, options_.table.min_inliers);
    plane.normal = plane.table.plane.head<3>();
    plane.height_m = options_.table.table_height + plane.table.height_offset_m;
    if (plane.found)
      std::snprintf(line, sizeof line,
                    "camera %s: %d frames; table z %+.1f mm at (%.2f, %.2f) m, tilt %.2f deg, "
                    "%d points, plane rms %.1f mm; robot in %.0f cells per frame\n",
                    plane.camera.c_str(), plane.frames, plane.height_m * 1e3, centre.x(),
                    centre.y(), plane.table.tilt_deg, plane.table.inliers,
                    plane.table.inlier_rms_m * 1e3, plane.robot_cells);
    else
      std::snprintf(line, sizeof line, "camera %s: %d frames; no table plane: %s\n",
                    plane.camera.c_str(), plane.frames, plane.table.summary.c_str());
    r.text += line;
    r.cameras.push_back(plane);
  }
  r.pass = true;
  for (int a = 0; a < static_cast<int>(cameras_.size()); ++a)
    for (int b = a + 1; b < static_cast<int>(cameras_.size()); ++b) {
      PairAgreement p = comparePair(a, b);
      const CameraPlane& pa = r.cameras[static_cast<size_t>(a)];
      const CameraPlane& pb = r.cameras[static_cast<size_t>(b)];
      const bool planes = pa.found && pb.found;
      p.height_diff_m = planes ? pa.height_m - pb.height_m : 0;
      p.angle_deg =
          planes ? std::acos(std::clamp(pa.normal.dot(pb.normal), -1.0, 1.0)) * 180 / M_PI : 0;
      p.height_pass = planes && std::abs(p.height_diff_m) <= options_.table.max_height_error;
      p.tilt_pass = planes && p.angle_deg <= options_.table.max_tilt_deg;
      p.pass = p.height_pass && p.tilt_pass && p.robot_pass && p.offset_pass;
      r.pass = r.pass && p.pass;
      r.text += pairTable(p, pa.camera, pb.camera, options_);
      r.pairs.push_back(p);
    }
  r.text += r.pass ? "PASS: the cameras agree\n" : "FAIL: the cameras disagree (see FAIL above)\n";
  return r;
}

std::string pairTable(const PairAgreement& p, const std::string& name_a, const std::string& name_b,
                      const CameraAgreementOptions& o) {
  const auto verdict = [](bool pass) { return pass ? "PASS" : "FAIL"; };
  char height_limit[32];  // "±" is two bytes: %13s fills 12 columns
  std::snprintf(height_limit, sizeof height_limit, "±%.1f mm", o.table.max_height_error * 1e3);
  char buf[1600];
  std::snprintf(
      buf, sizeof buf,
      "pair %s / %s: %s\n"
      "  %-44s %14s %12s\n"
      "  %-44s %+11.1f mm %13s  %s\n"
      "  %-44s %10.2f deg %8.2f deg  %s\n"
      "  %-44s %11.1f mm %9.1f mm  %s\n"
      "  %-44s %11.1f mm %12s\n"
      "  %-44s %11.1f mm %9.1f mm  %s\n",
      name_a.c_str(), name_b.c_str(), verdict(p.pass), "figure", "value", "limit",
      "table height difference (a - b, at centre)", p.height_diff_m * 1e3, height_limit,
      verdict(p.height_pass), "angle between the table normals", p.angle_deg, o.table.max_tilt_deg,
      verdict(p.tilt_pass),
      ("robot heights |dz| median (" + std::to_string(p.common_cells) + " cells)").c_str(),
      p.robot_median_m * 1e3, o.max_robot_median * 1e3, verdict(p.robot_pass),
      "robot heights |dz| p95", p.robot_p95_m * 1e3, "",
      ("robot offset b - a (" + fmtShift(p.robot_offset) + ")").c_str(),
      p.robot_offset.norm() * 1e3, o.max_robot_offset * 1e3, verdict(p.offset_pass));
  return buf;
}

}  // namespace cellguard::calib
