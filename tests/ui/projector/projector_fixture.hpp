#pragma once

// A known projector and a known UI state for the projected UI's tests.

#include <Eigen/Geometry>
#include <cmath>
#include <optional>

#include "app/ui/projector/projector_calibration.hpp"
#include "app/ui/ui_frame.hpp"

namespace cellguard::ui::projector::testing {

/// A 1280 × 800 projector 2.2 m above the table near the operator's side, looking down and
/// tilted (about 0.15 rad and 0.1 rad) and turned 0.3 rad about the vertical, so that the
/// homography has perspective and rotation; its homography computed from the pose.
inline calib::ProjectorResult syntheticProjector(double table_height = 0.0) {
  calib::ProjectorResult r;
  r.intrinsics.width = 1280;
  r.intrinsics.height = 800;
  r.intrinsics.fx = 1100;
  r.intrinsics.fy = 1100;
  r.intrinsics.cx = 652;
  r.intrinsics.cy = 395;
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(M_PI + 0.15, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  r.T_robot_projector.linear() = rot;
  r.T_robot_projector.translation() = Eigen::Vector3d(0.05, -0.25, table_height + 2.2);
  r.H_projector_table = tableHomography(r.intrinsics, r.T_robot_projector, table_height);
  r.table_plane = Eigen::Vector4d(0, 0, 1, -table_height);
  return r;
}

/// A 1920 × 1080 projector 2.7 m above the engine_assembly cell's table (centre (0, 0.40),
/// 2.4 × 1.9 m), tilted 0.05 rad: it lights the whole table top, buttons included.
inline calib::ProjectorResult engineProjector() {
  calib::ProjectorResult r;
  r.intrinsics.width = 1920;
  r.intrinsics.height = 1080;
  r.intrinsics.fx = 1400;
  r.intrinsics.fy = 1400;
  r.intrinsics.cx = 960;
  r.intrinsics.cy = 540;
  r.T_robot_projector.linear() =
      Eigen::AngleAxisd(M_PI + 0.05, Eigen::Vector3d::UnitX()).toRotationMatrix();
  r.T_robot_projector.translation() = Eigen::Vector3d(0.0, 0.40 - 2.7 * std::tan(0.05), 2.7);
  r.H_projector_table = tableHomography(r.intrinsics, r.T_robot_projector, 0.0);
  return r;
}

/// The table point (z = table_height) that projector pixel (u, v) lights: the pixel's ray
/// (no distortion) cut with the table plane. nullopt when the ray misses it.
inline std::optional<Eigen::Vector2d> tableOfPixel(const calib::ProjectorResult& c, double u,
                                                   double v, double table_height = 0.0) {
  const auto& k = c.intrinsics;
  const Eigen::Vector3d ray_p((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
  const Eigen::Vector3d o = c.T_robot_projector.translation();
  const Eigen::Vector3d d = c.T_robot_projector.linear() * ray_p;
  if (std::abs(d.z()) < 1e-12) return std::nullopt;
  const double t = (table_height - o.z()) / d.z();
  if (t <= 0) return std::nullopt;
  return Eigen::Vector2d((o + t * d).x(), (o + t * d).y());
}

/// Cells [x0, x1) × [y0, y1) of `grid`.
struct CellBox {
  int x0, x1, y0, y1;
  /// Distance [m] from a table point to the box's squares' union (0 inside), and whether inside.
  double distance(const geometry::GridConfig& g, const Eigen::Vector2d& p) const {
    const double bx0 = g.origin_x + x0 * g.cell_size, bx1 = g.origin_x + x1 * g.cell_size;
    const double by0 = g.origin_y + y0 * g.cell_size, by1 = g.origin_y + y1 * g.cell_size;
    const double dx = std::max({bx0 - p.x(), 0.0, p.x() - bx1});
    const double dy = std::max({by0 - p.y(), 0.0, p.y() - by1});
    return std::hypot(dx, dy);
  }
  bool contains(const geometry::GridConfig& g, const Eigen::Vector2d& p) const {
    const double bx0 = g.origin_x + x0 * g.cell_size, bx1 = g.origin_x + x1 * g.cell_size;
    const double by0 = g.origin_y + y0 * g.cell_size, by1 = g.origin_y + y1 * g.cell_size;
    return p.x() > bx0 && p.x() < bx1 && p.y() > by0 && p.y() < by1;
  }
  void mark(const geometry::GridConfig& g, std::vector<std::uint8_t>& mask) const {
    for (int iy = y0; iy < y1; ++iy)
      for (int ix = x0; ix < x1; ++ix) mask[size_t(iy) * size_t(g.width) + size_t(ix)] = 1;
  }
};

/// A HALT snapshot on a 1.6 m grid of 1 cm: Z_d a box of 70 × 50 cells, Z_r a box inside it, a
/// confirm region (pressed), and one button of each look.
inline UiFrame knownFrame(const CellBox& danger = {40, 110, 50, 100},
                          const CellBox& robot = {60, 90, 65, 85}) {
  UiFrame f;
  f.frame = 42;
  f.state = perception::SafetyState::kHalt;
  f.reasons = {"intrusion"};
  f.grid = geometry::GridConfig{-0.8, -0.8, 0.01, 160, 160};
  const size_t n = 160 * 160;
  f.danger.assign(n, 0);
  f.robot.assign(n, 0);
  danger.mark(f.grid, f.danger);
  robot.mark(f.grid, f.robot);
  RegionView region;
  for (int iy = 20; iy < 30; ++iy)
    for (int ix = 120; ix < 135; ++ix) region.cells.push_back(iy * 160 + ix);
  region.pressed = true;
  f.confirm.push_back(region);
  const ButtonLook looks[] = {ButtonLook::kIdle, ButtonLook::kTouched, ButtonLook::kHeld,
                              ButtonLook::kObstructed, ButtonLook::kFired};
  const char* names[] = {"ENABLE", "GO", "CONFIRM", "BOX", "STOP"};
  for (int i = 0; i < 5; ++i) {
    ButtonView b;
    b.name = names[i];
    b.look = looks[i];
    b.coverage = 0.5;
    b.x = -0.5 + 0.22 * i;
    b.y = 0.55;
    b.radius = 0.05;
    f.buttons.push_back(b);
  }
  return f;
}

}  // namespace cellguard::ui::projector::testing
