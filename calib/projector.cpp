#include "calib/projector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/board_pose.hpp"
#include "calib/calib_error.hpp"
#include "calib/cv_convert.hpp"

namespace cellguard::calib {
namespace {

// Whole projector pixels per square.
double squarePx(const ProjectorPattern& p) { return std::max(1.0, std::round(p.square_px)); }

// The first inner corner, on a pixel boundary (a half-integer in OpenCV's convention, where
// pixel centres are integers), so that the drawn squares' edges lie exactly at the corners.
Eigen::Vector2d firstCorner(const ProjectorPattern& p) {
  Eigen::Vector2d c = p.first_corner_px;
  if (c.x() < 0 || c.y() < 0) {
    const double sq = squarePx(p);
    c = {(p.width - (p.cols - 1) * sq) / 2, (p.height - (p.rows - 1) * sq) / 2};
  }
  return {std::floor(c.x()) + 0.5, std::floor(c.y()) + 0.5};
}

// Projected corners, intersected with the printed board's plane, in the board frame (z = 0)
// and in the camera frame.
void liftToPlane(const ProjectorView& v, const geometry::Intrinsics& cam, const BoardSpec& board,
                 std::vector<Eigen::Vector3d>& in_board, std::vector<Eigen::Vector3d>& in_camera,
                 Eigen::Isometry3d& T_camera_board) {
  T_camera_board = solveTargetPose(boardPoints(board), v.board_pixels, cam).T_camera_target;
  const Eigen::Vector3d n = T_camera_board.linear().col(2);
  const Eigen::Vector3d o = T_camera_board.translation();
  for (const auto& px : v.pattern_pixels) {
    const Eigen::Vector3d ray = pixelRay(cam, px);
    const Eigen::Vector3d p = ray * (n.dot(o) / n.dot(ray));
    Eigen::Vector3d b = T_camera_board.inverse() * p;
    b.z() = 0;
    in_board.push_back(b);
    in_camera.push_back(p);
  }
}

void checkViews(const std::vector<ProjectorView>& views, const ProjectorOptions& o) {
  if (views.size() < 3)
    throw CalibrationError("projector calibration needs at least 3 board placements, got " +
                           std::to_string(views.size()));
  const size_t nb = static_cast<size_t>(o.board.cols * o.board.rows);
  const size_t np = static_cast<size_t>(o.pattern.cols * o.pattern.rows);
  for (const auto& v : views) {
    if (v.board_pixels.size() != nb)
      throw CalibrationError(v.name + ": printed board not found (" +
                             std::to_string(v.board_pixels.size()) + " of " + std::to_string(nb) +
                             " corners)");
    if (v.pattern_pixels.size() != np)
      throw CalibrationError(v.name + ": projected pattern not found (" +
                             std::to_string(v.pattern_pixels.size()) + " of " + std::to_string(np) +
                             " corners)");
    if (!v.projector_pixels.empty() && v.projector_pixels.size() != v.pattern_pixels.size())
      throw CalibrationError(v.name + ": " + std::to_string(v.projector_pixels.size()) +
                             " projector corners for " + std::to_string(v.pattern_pixels.size()) +
                             " seen");
  }
  if (o.table_view >= views.size()) throw CalibrationError("table_view is not one of the views");
}

Eigen::Matrix3d tableHomography(const geometry::Intrinsics& k, const Eigen::Isometry3d& T_pr,
                                const Eigen::Vector4d& plane) {
  // Table points (x, y, a x + b y + c) are linear in (x, y, 1): P = M [x y 1]^T.
  const double nz = plane.z();
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, 1, 0, -plane.x() / nz, -plane.y() / nz, -plane.w() / nz;
  Eigen::Matrix3d kk;
  kk << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1;
  Eigen::Matrix3d rt = T_pr.linear() * m;
  rt.col(2) += T_pr.translation();
  Eigen::Matrix3d h = kk * rt;
  return h / h(2, 2);
}

}  // namespace

std::vector<Eigen::Vector2d> patternCorners(const ProjectorPattern& p) {
  const Eigen::Vector2d first = firstCorner(p);
  std::vector<Eigen::Vector2d> out;
  const double sq = squarePx(p);
  for (int r = 0; r < p.rows; ++r)
    for (int c = 0; c < p.cols; ++c) out.push_back(first + sq * Eigen::Vector2d(c, r));
  return out;
}

cv::Mat drawPattern(const ProjectorPattern& p) {
  cv::Mat img(p.height, p.width, CV_8UC1, cv::Scalar(255));
  const Eigen::Vector2d first = firstCorner(p);
  const int sq = static_cast<int>(squarePx(p));
  for (int r = -1; r < p.rows; ++r)
    for (int c = -1; c < p.cols; ++c) {
      if (((r + c) & 1) != 0) continue;
      // The square's first pixel: its edge (a half-integer) plus half a pixel.
      const Eigen::Vector2d a = first + sq * Eigen::Vector2d(c, r);
      const cv::Rect square(static_cast<int>(std::lround(a.x() + 0.5)),
                            static_cast<int>(std::lround(a.y() + 0.5)), sq, sq);
      cv::rectangle(img, square, cv::Scalar(0), cv::FILLED);
    }
  return img;
}

Eigen::Vector2d tableToProjector(const Eigen::Matrix3d& H, const Eigen::Vector2d& xy) {
  return (H * xy.homogeneous()).hnormalized();
}

namespace {

// The pattern's corners in projector pixels, per placement.
using PatternPixels = std::vector<std::vector<Eigen::Vector2d>>;

// The lifted points of every placement and the board poses the result needs.
struct LiftedViews {
  std::vector<std::vector<cv::Point3f>> in_board;  ///< per view, board frame
  std::vector<Eigen::Vector3d> in_camera;          ///< all views, camera frame
  Eigen::Isometry3d T_cb_table;
};

LiftedViews liftAll(const std::vector<ProjectorView>& views, const geometry::Intrinsics& camera,
                    const ProjectorOptions& o) {
  LiftedViews l;
  for (size_t i = 0; i < views.size(); ++i) {
    std::vector<Eigen::Vector3d> in_board, in_camera;
    Eigen::Isometry3d T_cb;
    liftToPlane(views[i], camera, o.board, in_board, in_camera, T_cb);
    if (i == o.table_view) l.T_cb_table = T_cb;
    l.in_board.push_back(detail::toCv(in_board));
    l.in_camera.insert(l.in_camera.end(), in_camera.begin(), in_camera.end());
  }
  return l;
}

// All placements at once: their lifted points form one non-planar target in the camera frame
// that the projector sees from one pose. The first calibration (Zhang's method, planes) gives
// each placement its own pose, which leaves the focal length weakly fixed when the placements
// tip little; refining its intrinsics with one pose uses everything the placements share.
// OpenCV finds that pose's start itself from the intrinsics given.
Eigen::Isometry3d refineJointly(const LiftedViews& l, const PatternPixels& pcs,
                                const cv::Size& size, int flags, cv::Mat& K, cv::Mat& dist) {
  std::vector<Eigen::Vector2d> all_pattern;
  for (const auto& pc : pcs) all_pattern.insert(all_pattern.end(), pc.begin(), pc.end());
  const std::vector<std::vector<cv::Point3f>> object{detail::toCv(l.in_camera)};
  const std::vector<std::vector<cv::Point2f>> image{detail::toCv(all_pattern)};
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat k = K.clone(), d = dist.clone();
  cv::calibrateCamera(object, image, size, k, d, rvecs, tvecs,
                      flags | cv::CALIB_USE_INTRINSIC_GUESS);
  K = k, dist = d;
  return detail::toIsometry(rvecs[0], tvecs[0]);
}

void viewErrors(const LiftedViews& l, const PatternPixels& pcs,
                const Eigen::Isometry3d& T_projector_camera, ProjectorResult& r) {
  double sum = 0;
  long at = 0;
  for (const auto& pc : pcs) {
    const long n = static_cast<long>(pc.size());
    const std::vector<Eigen::Vector3d> pts(l.in_camera.begin() + at, l.in_camera.begin() + at + n);
    at += n;
    const double e = reprojectionRms(pts, pc, T_projector_camera, r.intrinsics);
    r.view_rms_px.push_back(e);
    sum += e * e;
  }
  r.rms_px = std::sqrt(sum / static_cast<double>(pcs.size()));
}

}  // namespace

ProjectorResult calibrateProjector(const std::vector<ProjectorView>& views,
                                   const geometry::Intrinsics& camera,
                                   const Eigen::Isometry3d& T_robot_camera,
                                   const ProjectorOptions& o) {
  checkViews(views, o);
  PatternPixels pcs;
  std::vector<std::vector<cv::Point2f>> pixels;
  for (const auto& v : views) {
    pcs.push_back(v.projector_pixels.empty() ? patternCorners(o.pattern) : v.projector_pixels);
    pixels.push_back(detail::toCv(pcs.back()));
  }
  const LiftedViews l = liftAll(views, camera, o);
  int flags = cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3;
  if (!o.distortion) flags |= cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2;
  cv::Mat K, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  const cv::Size size(o.pattern.width, o.pattern.height);
  cv::calibrateCamera(l.in_board, pixels, size, K, dist, rvecs, tvecs, flags);
  const Eigen::Isometry3d T_projector_camera = refineJointly(l, pcs, size, flags, K, dist);
  ProjectorResult r;
  r.intrinsics = detail::fromCv(K, dist, size);
  r.T_robot_projector = T_robot_camera * T_projector_camera.inverse();
  viewErrors(l, pcs, T_projector_camera, r);
  if (o.table_plane) {
    r.table_plane = *o.table_plane;
  } else {
    const Eigen::Isometry3d T_rb = T_robot_camera * l.T_cb_table;
    // The board's z axis points into the table; report the plane with its normal pointing up.
    Eigen::Vector3d n = T_rb.linear().col(2);
    if (n.z() < 0) n = -n;
    r.table_plane << n, -n.dot(T_rb.translation());
  }
  r.H_projector_table = tableHomography(r.intrinsics, r.T_robot_projector.inverse(), r.table_plane);
  return r;
}

}  // namespace cellguard::calib
