#include "calib/hand_eye.hpp"

#include <algorithm>
#include <cstdio>
#include <opencv2/calib3d.hpp>

#include "calib/board_pose.hpp"
#include "calib/calib_error.hpp"
#include "calib/cv_convert.hpp"

namespace cellguard::calib {
namespace {

constexpr std::pair<const char*, HandEyeMethod> kMethods[] = {
    {"tsai", HandEyeMethod::kTsai},
    {"park", HandEyeMethod::kPark},
    {"horaud", HandEyeMethod::kHoraud},
    {"andreff", HandEyeMethod::kAndreff},
    {"daniilidis", HandEyeMethod::kDaniilidis}};

cv::HandEyeCalibrationMethod toCv(HandEyeMethod m) {
  switch (m) {
    case HandEyeMethod::kTsai:
      return cv::CALIB_HAND_EYE_TSAI;
    case HandEyeMethod::kPark:
      return cv::CALIB_HAND_EYE_PARK;
    case HandEyeMethod::kHoraud:
      return cv::CALIB_HAND_EYE_HORAUD;
    case HandEyeMethod::kAndreff:
      return cv::CALIB_HAND_EYE_ANDREFF;
    case HandEyeMethod::kDaniilidis:
      return cv::CALIB_HAND_EYE_DANIILIDIS;
  }
  return cv::CALIB_HAND_EYE_PARK;
}

// The eye-to-hand case is the eye-in-hand solver fed with base-to-gripper poses: then the
// "camera-to-gripper" answer is camera-to-base and the constant is target-to-gripper.
Eigen::Isometry3d robotMotion(const Eigen::Isometry3d& T_robot_gripper, HandEyeSetup setup) {
  return setup == HandEyeSetup::kEyeInHand ? T_robot_gripper : T_robot_gripper.inverse();
}

void splitRt(const Eigen::Isometry3d& t, std::vector<cv::Mat>& rs, std::vector<cv::Mat>& ts) {
  cv::Mat r(3, 3, CV_64F), v(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.at<double>(i, j) = t.linear()(i, j);
    v.at<double>(i) = t.translation()(i);
  }
  rs.push_back(r);
  ts.push_back(v);
}

double totalRms(const std::vector<HandEyeView>& views, const geometry::Intrinsics& k,
                HandEyeSetup setup, const Eigen::Isometry3d& cam, const Eigen::Isometry3d& tgt) {
  double sum = 0;
  size_t n = 0;
  for (const auto& v : views) {
    const double rms = reprojectionRms(
        v.target_points, v.pixels, predictedTargetInCamera(v.T_robot_gripper, setup, cam, tgt), k);
    sum += rms * rms * static_cast<double>(v.pixels.size());
    n += v.pixels.size();
  }
  return std::sqrt(sum / static_cast<double>(std::max<size_t>(n, 1)));
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// A pose disagrees when it stands out from the others (3x the median) and exceeds the absolute
// limits: the per-pose figures include each view's PnP noise, which is alike for all views.
void flagOutliers(const HandEyeOptions& o, std::vector<PoseResidual>& res) {
  std::vector<double> mm, deg, px;
  for (const auto& p : res) {
    mm.push_back(p.translation_mm);
    deg.push_back(p.rotation_deg);
    px.push_back(p.reprojection_px);
  }
  const double lim_mm = std::max(o.flag_mm, 3 * median(mm));
  const double lim_deg = std::max(o.flag_deg, 3 * median(deg));
  const double lim_px = std::max(o.flag_px, 3 * median(px));
  for (auto& p : res)
    p.flagged = p.translation_mm > lim_mm || p.rotation_deg > lim_deg || p.reprojection_px > lim_px;
}

void fillResiduals(const std::vector<HandEyeView>& views,
                   const std::vector<Eigen::Isometry3d>& cams, const geometry::Intrinsics& k,
                   HandEyeSetup setup, const HandEyeOptions& o, HandEyeResult& r) {
  r.residuals.clear();
  r.max_translation_mm = r.max_rotation_deg = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    const Eigen::Isometry3d implied =
        robotMotion(views[i].T_robot_gripper, setup) * r.camera * cams[i];
    PoseResidual p;
    p.name = views[i].name;
    p.translation_mm = (implied.translation() - r.target.translation()).norm() * 1000.0;
    p.rotation_deg = rotationDifferenceDeg(implied, r.target);
    p.reprojection_px = reprojectionRms(
        views[i].target_points, views[i].pixels,
        predictedTargetInCamera(views[i].T_robot_gripper, setup, r.camera, r.target), k);
    r.max_translation_mm = std::max(r.max_translation_mm, p.translation_mm);
    r.max_rotation_deg = std::max(r.max_rotation_deg, p.rotation_deg);
    r.residuals.push_back(p);
  }
  flagOutliers(o, r.residuals);
}

}  // namespace

bool parseHandEyeMethod(const std::string& name, HandEyeMethod& method) {
  for (const auto& [n, m] : kMethods)
    if (name == n) {
      method = m;
      return true;
    }
  return false;
}

const char* toString(HandEyeMethod method) {
  for (const auto& [n, m] : kMethods)
    if (m == method) return n;
  return "?";
}

Eigen::Isometry3d predictedTargetInCamera(const Eigen::Isometry3d& T_robot_gripper,
                                          HandEyeSetup setup, const Eigen::Isometry3d& camera,
                                          const Eigen::Isometry3d& target) {
  return camera.inverse() * robotMotion(T_robot_gripper, setup).inverse() * target;
}

PoseSpread poseSpread(const std::vector<Eigen::Isometry3d>& poses) {
  PoseSpread s;
  std::vector<Eigen::Vector3d> axes;
  for (size_t i = 0; i < poses.size(); ++i) {
    for (size_t j = i + 1; j < poses.size(); ++j) {
      const Eigen::AngleAxisd r(poses[i].linear().transpose() * poses[j].linear());
      const double deg = r.angle() * 180.0 / M_PI;
      s.max_rotation_deg = std::max(s.max_rotation_deg, deg);
      if (deg >= 5.0) axes.push_back(r.axis());
    }
  }
  for (size_t i = 0; i < axes.size(); ++i) {
    for (size_t j = i + 1; j < axes.size(); ++j) {
      // Axes are lines: a rotation about -a is one about a.
      const double c = std::min(1.0, std::abs(axes[i].dot(axes[j])));
      s.axis_spread_deg = std::max(s.axis_spread_deg, std::acos(c) * 180.0 / M_PI);
    }
  }
  return s;
}

std::string poseWarning(const PoseSpread& s, double min_rotation_deg, double min_axis_spread_deg) {
  char buf[256];
  if (s.max_rotation_deg < min_rotation_deg) {
    std::snprintf(buf, sizeof buf,
                  "the robot's poses turn by at most %.1f deg from each other (want >= %.0f): "
                  "tip the board more between poses",
                  s.max_rotation_deg, min_rotation_deg);
    return buf;
  }
  if (s.axis_spread_deg < min_axis_spread_deg) {
    std::snprintf(buf, sizeof buf,
                  "the robot's poses turn about axes within %.1f deg of one another (want >= "
                  "%.0f): the camera's position along that axis is poorly fixed; tip the board "
                  "about other axes too",
                  s.axis_spread_deg, min_axis_spread_deg);
    return buf;
  }
  return {};
}

HandEyeResult calibrateHandEye(const std::vector<HandEyeView>& views,
                               const geometry::Intrinsics& intrinsics, HandEyeSetup setup,
                               const HandEyeOptions& options) {
  if (views.size() < 3)
    throw CalibrationError("hand-eye calibration needs at least 3 poses, got " +
                           std::to_string(views.size()));
  std::vector<cv::Mat> r_g, t_g, r_c, t_c;
  std::vector<Eigen::Isometry3d> cams;
  for (const auto& v : views) {
    if (v.pixels.size() < 4 || v.pixels.size() != v.target_points.size())
      throw CalibrationError(v.name + ": the target was not seen (need >= 4 points)");
    cams.push_back(solveTargetPose(v.target_points, v.pixels, intrinsics).T_camera_target);
    splitRt(robotMotion(v.T_robot_gripper, setup), r_g, t_g);
    splitRt(cams.back(), r_c, t_c);
  }
  cv::Mat r_x, t_x;
  cv::calibrateHandEye(r_g, t_g, r_c, t_c, r_x, t_x, toCv(options.method));
  HandEyeResult result;
  result.camera.linear() =
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r_x.ptr<double>());
  result.camera.translation() = Eigen::Map<Eigen::Vector3d>(t_x.ptr<double>());
  result.camera_closed_form = result.camera;
  std::vector<Eigen::Isometry3d> targets;
  for (size_t i = 0; i < views.size(); ++i)
    targets.push_back(robotMotion(views[i].T_robot_gripper, setup) * result.camera * cams[i]);
  result.target = meanPose(targets);
  result.rms_px_closed_form = totalRms(views, intrinsics, setup, result.camera, result.target);
  result.rms_px = result.rms_px_closed_form;
  result.intrinsics = intrinsics;
  if (options.refine) {
    const HandEyeResult refined = options.refine_intrinsics
                                      ? refineHandEyeAndIntrinsics(views, intrinsics, setup, result)
                                      : refineHandEye(views, intrinsics, setup, result);
    result.camera = refined.camera;
    result.target = refined.target;
    result.intrinsics = refined.intrinsics;
    result.rms_px = totalRms(views, result.intrinsics, setup, result.camera, result.target);
  }
  fillResiduals(views, cams, result.intrinsics, setup, options, result);
  std::vector<Eigen::Isometry3d> grippers;
  grippers.reserve(views.size());
  for (const auto& v : views) grippers.push_back(v.T_robot_gripper);
  result.warning = poseWarning(poseSpread(grippers));
  return result;
}

}  // namespace cellguard::calib
