#include "perception/self_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace cellguard::perception {

SelfFilter::SelfFilter(const geometry::WorkspaceGrid& grid, double padding)
    : grid_(grid), padding_(std::max(0.0, padding)), candidates_(static_cast<size_t>(grid.size())) {
  segments_.reserve(31);
}

bool SelfFilter::testParts(std::uint32_t bits, const Eigen::Vector3f& p) const {
  if (bits & kObjectBit) {
    const Eigen::Vector3f q = box_.R_box_robot * p + box_.t_box_robot;
    if (std::abs(q.x()) <= box_.half.x() && std::abs(q.y()) <= box_.half.y() &&
        std::abs(q.z()) <= box_.half.z()) {
      return true;
    }
  }
  bits &= ~kObjectBit;
  // Points come in image order, and neighbours mostly lie on the same link: the link that held
  // the last robot point is tried first. The answer is the same in any order.
  const std::uint32_t last = 1u << last_hit_;
  if ((bits & last) && inSegment(last_hit_, p)) return true;
  bits &= ~last;
  while (bits != 0) {
    const int k = __builtin_ctz(bits);
    bits &= bits - 1;
    if (inSegment(k, p)) {
      last_hit_ = k;
      return true;
    }
  }
  return false;
}

bool SelfFilter::inSegment(int k, const Eigen::Vector3f& p) const {
  const Segment& s = segments_[static_cast<size_t>(k)];
  const Eigen::Vector3f ap = p - s.a;
  const float t = std::clamp(ap.dot(s.d) * s.inv_len2, 0.0f, 1.0f);
  return (ap - t * s.d).squaredNorm() <= s.r2;
}

void SelfFilter::markColumns(double x0, double y0, double x1, double y1, double z0,
                             std::uint32_t bit, const geometry::Mask& robot_zone) {
  // Lowered by 1 mm, far more than the float rounding of the exact tests that follow.
  const float z_low = static_cast<float>(z0 - 1e-3);
  const Eigen::Vector2d lo = grid_.toGrid(x0, y0);
  const Eigen::Vector2d hi = grid_.toGrid(x1, y1);
  const int ix0 = std::max(0, static_cast<int>(std::floor(lo.x())));
  const int iy0 = std::max(0, static_cast<int>(std::floor(lo.y())));
  const int ix1 = std::min(grid_.width() - 1, static_cast<int>(std::floor(hi.x())));
  const int iy1 = std::min(grid_.height() - 1, static_cast<int>(std::floor(hi.y())));
  if (ix0 > ix1 || iy0 > iy1) return;
  marked_.extend({ix0, iy0, ix1 + 1, iy1 + 1});
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      const int cell = iy * grid_.width() + ix;
      if (!robot_zone.at(cell)) continue;
      Column& column = candidates_[static_cast<size_t>(cell)];
      column.parts |= bit;
      column.z_low = std::min(column.z_low, z_low);
    }
  }
}

void SelfFilter::setBody(const geometry::RobotBody& body, const geometry::Mask& robot_zone) {
  // Only the previous body's columns hold candidates.
  for (int iy = marked_.y0; iy < marked_.y1; ++iy) {
    const auto row = candidates_.begin() + static_cast<std::ptrdiff_t>(iy) * grid_.width();
    std::fill(row + marked_.x0, row + marked_.x1, Column{});
  }
  marked_ = {};
  segments_.clear();
  last_hit_ = 0;
  const double pad = padding_;
  Eigen::AlignedBox3d bounds;  // empty
  for (const geometry::Capsule& c : body.links) {
    if (segments_.size() >= 31) break;
    const Eigen::Vector3d d = c.b - c.a;
    const double len2 = d.squaredNorm();
    const double r = c.radius + pad;
    bounds.extend(c.a.cwiseMin(c.b) - Eigen::Vector3d::Constant(r));
    bounds.extend(c.a.cwiseMax(c.b) + Eigen::Vector3d::Constant(r));
    segments_.push_back({c.a.cast<float>(), d.cast<float>(),
                         len2 > 0.0 ? static_cast<float>(1.0 / len2) : 0.0f,
                         static_cast<float>(r * r)});
    const std::uint32_t bit = 1u << (segments_.size() - 1);
    markColumns(std::min(c.a.x(), c.b.x()) - r, std::min(c.a.y(), c.b.y()) - r,
                std::max(c.a.x(), c.b.x()) + r, std::max(c.a.y(), c.b.y()) + r,
                std::min(c.a.z(), c.b.z()) - r, bit, robot_zone);
  }
  setBounds(bounds);
  if (!body.object) return;
  const geometry::OrientedBox& box = *body.object;
  const Eigen::Isometry3d inv = box.pose.inverse();
  box_.R_box_robot = inv.linear().cast<float>();
  box_.t_box_robot = inv.translation().cast<float>();
  const Eigen::Vector3d half = box.half_extents + Eigen::Vector3d::Constant(pad);
  box_.half = half.cast<float>();
  // The box's xy footprint lies within its centre ± the rotated half extents' absolute sum.
  const Eigen::Vector3d reach = box.pose.linear().cwiseAbs() * half;
  const Eigen::Vector3d c = box.pose.translation();
  markColumns(c.x() - reach.x(), c.y() - reach.y(), c.x() + reach.x(), c.y() + reach.y(),
              c.z() - reach.z(), kObjectBit, robot_zone);
  bounds.extend(c - reach);
  bounds.extend(c + reach);
  setBounds(bounds);
}

void SelfFilter::setBounds(const Eigen::AlignedBox3d& bounds) {
  if (bounds.isEmpty()) {
    lo_ = Eigen::Vector3f::Constant(1.0f);
    hi_ = Eigen::Vector3f::Zero();
    return;
  }
  // Grown by 1 mm, far more than the float rounding of the exact tests that follow.
  lo_ = (bounds.min().array() - 1e-3).cast<float>();
  hi_ = (bounds.max().array() + 1e-3).cast<float>();
}

}  // namespace cellguard::perception
