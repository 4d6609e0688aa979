#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <vector>

#include "geometry/grid.hpp"
#include "geometry/mask.hpp"
#include "geometry/robot_body.hpp"

namespace cellguard::perception {

/// Step 2: tells the robot's own points (links, gripper, carried object) from everything else.
/// A point is the robot when it lies inside the body grown by `padding` (see selfFilterPadding()).
/// Only points in cells of the robot zone whose column some body part can reach are tested, each
/// against just those parts: the body lies inside Z_r, so nothing else can be the robot.
/// One filter must not be used from two threads at once (it keeps a hint between calls).
class SelfFilter {
 public:
  /// `padding` [m] >= 0; it must not exceed the zone margin ω, or padded body parts would stick
  /// out of Z_r and their points would not be filtered (Monitor checks this).
  SelfFilter(const geometry::WorkspaceGrid& grid, double padding);

  /// Prepares the per-cell candidate lists for one body (robot frame) and its robot zone mask.
  /// At most 31 capsules are used; further ones are ignored (a UR body has 9).
  void setBody(const geometry::RobotBody& body, const geometry::Mask& robot_zone);

  /// True when point p [m, robot frame], which lies in grid cell `cell`, is the robot.
  bool isRobot(int cell, const Eigen::Vector3f& p) const {
    // The padded body's bounding box first: most points lie outside it, and this test needs no
    // memory (the per-cell lists are a 4-byte load per point).
    if ((p.array() < lo_.array()).any() || (p.array() > hi_.array()).any()) return false;
    return isRobotWithinBounds(cell, p);
  }

  /// isRobot() for a point already known to lie within [boundsLo(), boundsHi()].
  bool isRobotWithinBounds(int cell, const Eigen::Vector3f& p) const {
    const Column& column = candidates_[static_cast<size_t>(cell)];
    return column.parts != 0 && p.z() >= column.z_low && testParts(column.parts, p);
  }

  /// A box [m, robot frame] that holds the whole padded body (empty, lo > hi, for no body): no
  /// point outside it is the robot.
  const Eigen::Vector3f& boundsLo() const { return lo_; }
  const Eigen::Vector3f& boundsHi() const { return hi_; }

  double padding() const { return padding_; }

 private:
  struct Segment {
    Eigen::Vector3f a;
    Eigen::Vector3f d;  // b - a
    float inv_len2;     // 1 / |d|², 0 for a sphere
    float r2;           // (radius + padding)²
  };
  struct Box {
    Eigen::Matrix3f R_box_robot;
    Eigen::Vector3f t_box_robot;
    Eigen::Vector3f half;  // half extents + padding
  };
  static constexpr std::uint32_t kObjectBit = 1u << 31;

  bool testParts(std::uint32_t bits, const Eigen::Vector3f& p) const;
  bool inSegment(int k, const Eigen::Vector3f& p) const;
  void setBounds(const Eigen::AlignedBox3d& bounds);
  void markColumns(double x0, double y0, double x1, double y1, double z0, std::uint32_t bit,
                   const geometry::Mask& robot_zone);

  geometry::WorkspaceGrid grid_;
  double padding_;
  std::vector<Segment> segments_;
  Box box_{};
  // Per cell, the body parts whose padded footprint covers it (bit k: segments_[k]) and the
  // lowest z [m] any of them reaches there: a point below is not the robot.
  struct Column {
    std::uint32_t parts = 0;
    float z_low = std::numeric_limits<float>::infinity();
  };
  std::vector<Column> candidates_;
  geometry::CellBox marked_;                              // holds every cell with candidates
  Eigen::Vector3f lo_ = Eigen::Vector3f::Constant(1.0f);  // the padded body's bounding box [m];
  Eigen::Vector3f hi_ = Eigen::Vector3f::Zero();          // empty (lo > hi) for no body
  // The segment that held the last robot point, tried first (a hint only: every answer is
  // exact). It makes isRobot() unsafe to call from two threads at once on one filter.
  mutable int last_hit_ = 0;
};

}  // namespace cellguard::perception
