#include "geometry/robot_hull.hpp"

#include <fcl/fcl.h>

#include <algorithm>
#include <limits>

namespace cellguard::geometry {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Points whose analytic distance is within this of the best one are re-checked with FCL, so that
// rounding in the pre-check cannot pick the wrong point.
constexpr double kCandidateSlack = 1e-9;

using ObjectPtr = std::unique_ptr<fcl::CollisionObjectd>;

ObjectPtr capsuleObject(const Capsule& c) {
  const Eigen::Vector3d axis = c.b - c.a;
  const double length = axis.norm();
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.translation() = 0.5 * (c.a + c.b);
  if (length <= 0.0) {
    return std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(c.radius), pose);
  }
  // FCL's capsule runs along its local z, centred on its origin, lz being the segment length.
  pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length)
                      .toRotationMatrix();
  return std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Capsuled>(c.radius, length),
                                                 pose);
}

ObjectPtr boxObject(const OrientedBox& box) {
  const Eigen::Vector3d side = 2.0 * box.half_extents;
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.linear() = box.pose.linear();
  pose.translation() = box.pose.translation();
  return std::make_unique<fcl::CollisionObjectd>(
      std::make_shared<fcl::Boxd>(side.x(), side.y(), side.z()), pose);
}

}  // namespace

struct RobotHull::Impl {
  RobotBody body;
  std::vector<ObjectPtr> objects;

  double fclDistance(const Eigen::Vector3d& center, double radius) const {
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translation() = center;
    fcl::CollisionObjectd probe(std::make_shared<fcl::Sphered>(radius), pose);
    double best = kInf;
    for (const auto& object : objects) {
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      fcl::distance(object.get(), &probe, request, result);
      // FCL reports penetration as a negative value (often -1): contact is distance 0.
      best = std::min(best, std::max(result.min_distance, 0.0));
    }
    return best;
  }
};

RobotHull::RobotHull(const RobotBody& body) : impl_(std::make_unique<Impl>()) {
  impl_->body = body;
  for (const auto& c : body.links) impl_->objects.push_back(capsuleObject(c));
  if (body.object) impl_->objects.push_back(boxObject(*body.object));
}

RobotHull::~RobotHull() = default;
RobotHull::RobotHull(RobotHull&&) noexcept = default;
RobotHull& RobotHull::operator=(RobotHull&&) noexcept = default;

double RobotHull::distance(const std::vector<Eigen::Vector3d>& points) const {
  if (!impl_ || points.empty() || impl_->objects.empty()) return kInf;
  // One analytic pass finds the nearest point; only the candidates go through FCL. The analytic
  // distance is 1-Lipschitz, so a run of points within R of its first point p0 lies at least
  // d(p0) - R from the body: runs that cannot beat the best so far are skipped whole (a change
  // cluster's cells come in runs of neighbours; a board over the table is 16,000 of them).
  constexpr size_t kRun = 16;
  std::vector<double> analytic(points.size(), kInf);
  std::vector<double> bound((points.size() + kRun - 1) / kRun);
  double best_analytic = kInf;
  for (size_t r = 0; r < bound.size(); ++r) {
    const size_t first = r * kRun, last = std::min(points.size(), first + kRun);
    double radius = 0.0;
    for (size_t i = first + 1; i < last; ++i) {
      radius = std::max(radius, (points[i] - points[first]).squaredNorm());
    }
    analytic[first] = impl_->body.signedDistance(points[first]);
    bound[r] = analytic[first] - std::sqrt(radius);
    best_analytic = std::min(best_analytic, analytic[first]);
  }
  for (size_t r = 0; r < bound.size(); ++r) {
    if (bound[r] > best_analytic + kCandidateSlack) continue;
    for (size_t i = r * kRun + 1; i < std::min(points.size(), (r + 1) * kRun); ++i) {
      analytic[i] = impl_->body.signedDistance(points[i]);
      best_analytic = std::min(best_analytic, analytic[i]);
    }
  }
  if (best_analytic <= 0.0) return 0.0;
  double best = kInf;
  for (size_t i = 0; i < points.size(); ++i) {
    if (analytic[i] <= best_analytic + kCandidateSlack) {
      best = std::min(best, impl_->fclDistance(points[i], 0.0));
    }
  }
  return best;
}

double RobotHull::distanceToSphere(const Eigen::Vector3d& center, double radius) const {
  if (!impl_ || impl_->objects.empty()) return kInf;
  return impl_->fclDistance(center, radius);
}

}  // namespace cellguard::geometry
