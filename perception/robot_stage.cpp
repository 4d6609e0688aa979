// The robot stage: the pose at the frame, the body, the zones and the footprints.

#include <algorithm>
#include <cmath>

#include "perception/monitor_stages.hpp"

namespace cellguard::perception {

namespace {

const geometry::ObjectConfig* findObject(const MonitorSetup& s, const std::string& name) {
  for (const auto& o : s.objects) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

// A joint that turned less than this between two frames has not moved [rad]: encoder noise.
constexpr double kStillJoint = 1e-4;

std::vector<Eigen::Vector3d> cameraCentres(const MonitorSetup& s) {
  std::vector<Eigen::Vector3d> eyes{s.camera.T_robot_camera.translation()};
  for (const geometry::CameraConfig& c : s.more_cameras) {
    eyes.push_back(c.T_robot_camera.translation());
  }
  return eyes;
}

}  // namespace

RobotStage::RobotStage(const MonitorSetup& setup, const geometry::WorkspaceGrid& grid)
    : setup_(setup),
      grid_(grid),
      model_(setup.robot),
      footprint_until_(static_cast<size_t>(grid.size()), 0.0),
      place_(static_cast<size_t>(grid.size()), Place::kNone),
      place_top_(static_cast<size_t>(grid.size()), NAN),
      footprint_cells_(grid.width(), grid.height()),
      waiting_(static_cast<size_t>(grid.size()), 0),
      own_zone_(static_cast<size_t>(grid.size()), 0),
      eyes_(cameraCentres(setup)) {}

std::optional<Reason> RobotStage::usable(const PoseAtFrame& pose, std::string& detail) const {
  const auto& fs = setup_.monitor.fail_safe;
  if (!pose.valid) {
    detail = "no valid joint reading";
    return Reason::kUnknownPose;
  }
  if (!pose.carried_object.empty() && !findObject(setup_, pose.carried_object)) {
    detail = "unknown object '" + pose.carried_object + "'";
    return Reason::kUnknownPose;
  }
  if (pose.skew > fs.max_joint_skew) {
    detail = "joint reading " + std::to_string(pose.skew) + " s from the frame";
    return Reason::kStaleJointState;
  }
  const double max_gap = fs.max_joint_gap * fs.joint_period;
  if (pose.gap > max_gap) {
    detail = "joint readings " + std::to_string(pose.gap) + " s apart around the frame (limit " +
             std::to_string(max_gap) + " s)";
    return Reason::kStaleJointState;
  }
  return std::nullopt;
}

std::optional<Reason> RobotStage::poseAt(double t, std::string& detail) {
  pose_ = joints_.at(t);
  return usable(pose_, detail);
}

std::optional<Reason> RobotStage::bodyAt(double t, geometry::RobotBody& body,
                                         std::string& detail) const {
  const PoseAtFrame pose = joints_.at(t);
  if (const std::optional<Reason> why = usable(pose, detail)) return why;
  const geometry::ObjectConfig* object =
      pose.carried_object.empty() ? nullptr : findObject(setup_, pose.carried_object);
  body = model_.bodyAt(pose.q, object);
  return std::nullopt;
}

void RobotStage::update(double t, SelfFilter& filter) {
  const geometry::ObjectConfig* object =
      pose_.carried_object.empty() ? nullptr : findObject(setup_, pose_.carried_object);
  body_ = model_.bodyAt(pose_.q, object);
  moved_last_frame_ = false;
  if (last_q_) {
    for (size_t j = 0; j < pose_.q.size(); ++j) {
      moved_last_frame_ |= std::abs(pose_.q[j] - (*last_q_)[j]) > kStillJoint;
    }
  }
  last_q_ = pose_.q;
  // Where an object was picked up or set down stays in Z_r, so that the model takes the surface
  // it leaves or the object itself, instead of reading them as changes in Z_d.
  const bool picked = object && carried_.empty(), released = !object && !carried_.empty();
  if (moved_last_frame_ || picked || released) last_action_ = t;
  updateSpeed(t);
  if ((picked || released) && (picked ? body_.object : carried_box_)) {
    geometry::RobotBody box;
    box.object = picked ? body_.object : carried_box_;
    addFootprint(
        geometry::objectMask(grid_, box, setup_.zones.robot_margin, setup_.zones.disk_segments), t);
    addPlace(*box.object, picked);
  }
  carried_ = pose_.carried_object;
  carried_box_ = body_.object;
  geometry::computeZones(grid_, body_, setup_.zones, zones_);
  updateFootprints(t);
  filter.setBody(body_, zones_.robot);
}

void RobotStage::updateSpeed(double t) {
  std::vector<Eigen::Vector3d> points = body_.controlPoints();
  for (const Eigen::Vector3d& p : body_.objectControlPoints()) points.push_back(p);
  body_speed_ = 0.0;
  if (points.size() == last_points_.size() && t > last_t_) {
    for (size_t i = 0; i < points.size(); ++i) {
      body_speed_ = std::max(body_speed_, (points[i] - last_points_[i]).norm() / (t - last_t_));
    }
  }
  last_points_ = std::move(points);
  last_t_ = t;
}

void RobotStage::addFootprint(const geometry::Mask& area, double t) {
  const double until = t + setup_.monitor.confirm.release_settle;
  for (int c = 0; c < area.size(); ++c) {
    if (!area.at(c)) continue;
    double& u = footprint_until_[static_cast<size_t>(c)];
    if (u <= 0.0) footprint_list_.push_back(c);
    u = std::max(u, until);
  }
}

void RobotStage::updateFootprints(double t) {
  // A footprint cell lasts until release_settle after the robot's own Z_r last covered it: the
  // robot has left it and the model has had time to take what it left there. Cells the robot
  // never leaves (around its base) stay, which changes nothing: they are in Z_r anyway.
  // footprint_cells_ holds last frame's list: the cells of the list are all it has to clear.
  // The zones change at the footprint cells alone, so they are visited through the list, not
  // as whole-grid mask operations.
  const double settle = setup_.monitor.confirm.release_settle;
  for (const int c : footprint_list_) footprint_cells_.setAt(c, false);
  const int w = grid_.width();
  geometry::CellBox box{w, grid_.height(), 0, 0};
  size_t kept = 0;
  for (const int c : footprint_list_) {
    const size_t i = static_cast<size_t>(c);
    double& until = footprint_until_[i];
    own_zone_[i] = zones_.robot.at(c) || inArmsShadow(c) ? 1 : 0;
    // A cell the resting arm hid waits for the camera to see what is there.
    if (own_zone_[i] || waiting_[i]) until = t + settle;
    if (until <= t) {
      until = 0.0;
      place_[i] = Place::kNone;
      continue;
    }
    footprint_list_[kept++] = c;
    footprint_cells_.setAt(c);
    zones_.robot.setAt(c);
    zones_.danger.setAt(c, false);
    zones_.human.setAt(c, false);
    const int x = c % w, y = c / w;
    box = {std::min(box.x0, x), std::min(box.y0, y), std::max(box.x1, x + 1),
           std::max(box.y1, y + 1)};
  }
  footprint_list_.resize(kept);
  if (kept > 0) zones_.bounds.extend(box);
}

bool RobotStage::inArmsShadow(int cell) const {
  const Place p = place_[static_cast<size_t>(cell)];
  if (p != Place::kReleased && p != Place::kPicked) return false;
  // Set down: the object's top; picked up: the surface under it, no higher than the table.
  const double z =
      p == Place::kReleased ? place_top_[static_cast<size_t>(cell)] : setup_.table_height;
  // Several cameras: shaded for any of them, whose view of the place then still changes.
  for (const Eigen::Vector3d& eye : eyes_) {
    if (inShadowFrom(eye, cell, z)) return true;
  }
  return false;
}

bool RobotStage::inShadowFrom(const Eigen::Vector3d& eye, int cell, double z) const {
  if (eye.z() <= z) return false;
  // The links as the camera's centre C, a point light, casts them: each capsule end e above the
  // plane lands at C + (e - C)·s with s = (z - C.z) / (e.z - C.z), its radius scaled by s.
  const Eigen::Vector2d q = grid_.center(grid_.cellAt(cell));
  const double slack = 0.75 * grid_.cellSize();  // a cell is shaded where any part of it is
  auto land = [&](const Eigen::Vector3d& e, double& scale) {
    scale = (z - eye.z()) / (e.z() - eye.z());
    return Eigen::Vector2d(eye.x() + (e.x() - eye.x()) * scale,
                           eye.y() + (e.y() - eye.y()) * scale);
  };
  for (const geometry::Capsule& link : body_.links) {
    if (std::max(link.a.z(), link.b.z()) + link.radius <= z) continue;
    double sa = 0.0, sb = 0.0;
    const Eigen::Vector2d a = land(link.a, sa), b = land(link.b, sb);
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    if ((q - (a + u * ab)).norm() <= link.radius * std::max(sa, sb) + slack) return true;
  }
  return false;
}

void RobotStage::addPlace(const geometry::OrientedBox& box, bool picked) {
  geometry::RobotBody only;
  only.object = box;
  // The box's own cells, one cell of rasterisation slack around them.
  const geometry::Mask cells =
      geometry::objectMask(grid_, only, grid_.cellSize(), setup_.zones.disk_segments);
  double top = -INFINITY;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1 ? 1 : -1) * box.half_extents.x(),
                                 (i & 2 ? 1 : -1) * box.half_extents.y(),
                                 (i & 4 ? 1 : -1) * box.half_extents.z());
    top = std::max(top, (box.pose * corner).z());
  }
  for (int c = 0; c < cells.size(); ++c) {
    if (cells.at(c) && footprint_until_[static_cast<size_t>(c)] > 0.0) {
      place_[static_cast<size_t>(c)] = picked ? Place::kPicked : Place::kReleased;
      place_top_[static_cast<size_t>(c)] = static_cast<float>(top);
      // As the arm's shadow leaves the place a sliver at a time (too thin to be a cluster, so
      // never taken as the robot's doing), each cell waits until the camera has read one height
      // there, as the cells the resting arm hid do (Monitor::Impl::settleFootprints).
      waiting_[static_cast<size_t>(c)] = 1;
    }
  }
}

void RobotStage::addRestFootprint(const geometry::Mask& area, double t) {
  addFootprint(area, t);
  for (int c = 0; c < area.size(); ++c) {
    if (!area.at(c)) continue;
    place_[static_cast<size_t>(c)] = Place::kRest;
    waiting_[static_cast<size_t>(c)] = 1;
  }
}

bool RobotStage::explains(int cell, float height, float model_height, bool observed) const {
  const float tau = static_cast<float>(setup_.detection.change_threshold);
  const float top = place_top_[static_cast<size_t>(cell)];
  switch (place_[static_cast<size_t>(cell)]) {
    case Place::kRest:
      return !observed;  // first seen, as the resting arm leaves
    case Place::kPicked:
      return height < model_height || height <= top + tau;  // the surface left, the object going
    case Place::kReleased:
      return std::abs(height - top) <= tau;  // the object's top
    case Place::kNone:
      break;
  }
  return false;
}

bool RobotStage::zoneAtGridEdge() const {
  const int w = grid_.width(), h = grid_.height();
  const geometry::CellBox& b = zones_.bounds;
  if (b.empty() || (b.x0 > 0 && b.y0 > 0 && b.x1 < w && b.y1 < h)) return false;
  auto inZone = [&](int x, int y) {
    const int c = y * w + x;
    return zones_.robot.at(c) || zones_.danger.at(c);
  };
  for (int x = 0; x < w; ++x) {
    if (inZone(x, 0) || inZone(x, h - 1)) return true;
  }
  for (int y = 0; y < h; ++y) {
    if (inZone(0, y) || inZone(w - 1, y)) return true;
  }
  return false;
}

}  // namespace cellguard::perception
