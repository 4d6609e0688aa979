#include "calib/robot_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "calib/least_squares.hpp"

namespace cellguard::calib {
namespace {

double quantile(std::vector<double> v, double q) {
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

// Translation t minimising sum of signedDistance(p + t)^2 over the near points.
Eigen::Vector3d fitOffset(const std::vector<Eigen::Vector3d>& points,
                          const geometry::RobotBody& body) {
  if (points.size() < 3) return Eigen::Vector3d::Zero();
  const ResidualFunction f = [&](const Eigen::VectorXd& t, Eigen::VectorXd& r) {
    r.resize(static_cast<long>(points.size()));
    for (size_t i = 0; i < points.size(); ++i)
      r[static_cast<long>(i)] = body.signedDistance(points[i] + t.head<3>());
  };
  LeastSquaresOptions o;
  o.max_iterations = 20;
  o.diff_step = 1e-5;
  const Eigen::VectorXd t = levenbergMarquardt(f, Eigen::VectorXd::Zero(3), o).x;
  return t.head<3>();
}

std::string summarise(const RobotCheckResult& r, const RobotCheckOptions& o) {
  char line[256];
  std::snprintf(line, sizeof line,
                "robot surface: %d points within %.0f mm of the model, |distance| median %.1f mm "
                "(limit %.1f), p95 %.1f mm, mean signed %+.1f mm, best-fit offset %.1f mm (limit "
                "%.1f): %s",
                r.points, o.near_distance * 1e3, r.median_m * 1e3, o.max_median * 1e3,
                r.p95_m * 1e3, r.mean_signed_m * 1e3, r.offset.norm() * 1e3, o.max_offset * 1e3,
                r.pass                    ? "PASS"
                : r.points < o.min_points ? "FAIL (too few points: is the robot in view?)"
                                          : "FAIL");
  return line;
}

}  // namespace

RobotSurfacePoints robotSurfacePoints(const std::vector<uint16_t>& depth_mm,
                                      const geometry::CameraConfig& camera,
                                      const geometry::RobotBody& body,
                                      const RobotCheckOptions& options) {
  const auto& k = camera.intrinsics;
  if (depth_mm.size() != static_cast<size_t>(k.width) * static_cast<size_t>(k.height))
    throw std::invalid_argument("robot check: depth size does not match the camera");
  const geometry::PinholeCamera cam(camera);
  const auto& rays = cam.robotRays();
  const int stride = std::max(1, options.stride);
  RobotSurfacePoints out;
  for (int v = 0; v < k.height; v += stride)
    for (int u = 0; u < k.width; u += stride) {
      const size_t i =
          static_cast<size_t>(v) * static_cast<size_t>(k.width) + static_cast<size_t>(u);
      if (depth_mm[i] == 0) continue;
      const Eigen::Vector3d p = cam.origin() + rays[i].cast<double>() * (depth_mm[i] * 1e-3);
      if (p.z() < options.min_z) continue;
      const double d = body.signedDistance(p);
      if (std::abs(d) > options.near_distance) continue;
      out.points.push_back(p);
      out.distance.push_back(d);
    }
  return out;
}

RobotCheckResult checkRobotSurface(const std::vector<uint16_t>& depth_mm,
                                   const geometry::CameraConfig& camera,
                                   const geometry::RobotBody& body,
                                   const RobotCheckOptions& options) {
  const RobotSurfacePoints near = robotSurfacePoints(depth_mm, camera, body, options);
  std::vector<double> abs_d;
  double sum = 0;
  for (const double d : near.distance) {
    abs_d.push_back(std::abs(d));
    sum += d;
  }
  RobotCheckResult r;
  r.points = static_cast<int>(abs_d.size());
  if (!abs_d.empty()) {
    r.median_m = quantile(abs_d, 0.5);
    r.p95_m = quantile(abs_d, 0.95);
    r.mean_signed_m = sum / static_cast<double>(abs_d.size());
  }
  r.offset = fitOffset(near.points, body);
  r.pass = r.points >= options.min_points && r.median_m <= options.max_median &&
           r.offset.norm() <= options.max_offset;
  r.summary = summarise(r, options);
  return r;
}

}  // namespace cellguard::calib
