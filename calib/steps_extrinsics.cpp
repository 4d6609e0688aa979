#include <cmath>
#include <ostream>

#include "calib/apriltag.hpp"
#include "calib/board_pose.hpp"
#include "calib/hand_eye.hpp"
#include "calib/steps.hpp"
#include "calib/steps_io.hpp"
#include "calib/touch_points.hpp"
#include "calib/visp_camera.hpp"
#include "config/camera_file.hpp"
#include "config/config_error.hpp"
#include "config/extrinsics_file.hpp"
#include "config/robot_poses.hpp"

namespace cellguard::calib {
namespace {

using detail::format;

HandEyeView viewOf(const config::RobotPose& p, const ExtrinsicsStep& s) {
  const cv::Mat img = detail::readImage(p.image);
  HandEyeView v{p.image.filename().string(), p.T_robot_gripper, {}, {}};
  if (s.tag_id >= 0) {
    const AprilTagSpec tag{s.tag_id, s.tag_size};
    v.target_points = aprilTagPoints(tag);
    v.pixels = detectAprilTag(img, tag);
    if (v.pixels.empty())
      throw CalibrationError(p.image.string() + ": AprilTag 36h11 id " + std::to_string(s.tag_id) +
                             " not found");
    return v;
  }
  const BoardSpec spec = chessboardSpec(s.board);
  const Detection d = detectChessboard(img, spec);
  if (!d.found) throw CalibrationError(p.image.string() + ": " + d.reason);
  v.target_points = boardPoints(spec);
  v.pixels = d.corners;
  return v;
}

std::vector<HandEyeView> handEyeViews(const ExtrinsicsStep& s) {
  if (s.poses.empty() == s.visp.empty())
    throw CalibrationError("give exactly one of --poses FILE and --visp DIR");
  const auto poses =
      s.visp.empty() ? config::loadRobotPoses(s.poses) : config::loadVispFolder(s.visp);
  std::vector<HandEyeView> views;
  views.reserve(poses.size());
  for (const auto& p : poses) views.push_back(viewOf(p, s));
  return views;
}

void printHandEye(const HandEyeResult& r, const char* what, std::ostream& log) {
  const Eigen::Vector3d t = r.camera.translation();
  const Eigen::AngleAxisd aa(r.camera.linear());
  const Eigen::Vector3d tu = aa.axis() * aa.angle() * 180 / M_PI;
  log << format("%s t = (%.5f, %.5f, %.5f) m, theta-u = (%.4f, %.4f, %.4f) deg\n", what, t.x(),
                t.y(), t.z(), tu.x(), tu.y(), tu.z());
  log << format(
      "reprojection RMS %.3f px (closed form %.3f px); refinement moved the camera "
      "%.2f mm, %.3f deg\n",
      r.rms_px, r.rms_px_closed_form,
      (r.camera.translation() - r.camera_closed_form.translation()).norm() * 1e3,
      rotationDifferenceDeg(r.camera, r.camera_closed_form));
  for (const auto& p : r.residuals)
    log << format("  %-24s %6.2f mm %6.3f deg %6.2f px%s\n", p.name.c_str(), p.translation_mm,
                  p.rotation_deg, p.reprojection_px, p.flagged ? "  <- disagrees" : "");
  if (!r.warning.empty()) log << "WARNING: " << r.warning << "\n";
}

void runTouch(const ExtrinsicsStep& s, std::ostream& log) {
  const geometry::Intrinsics k = loadIntrinsics(s.camera);
  const BoardSpec spec = chessboardSpec(s.board);
  std::vector<Eigen::Vector2d> bxy;
  std::vector<Eigen::Vector3d> rxyz;
  for (const auto& t : config::loadTouchPoints(s.touch)) {
    bxy.push_back(t.board);
    rxyz.push_back(t.robot);
  }
  const TouchFit fit = fitBoardFromTouches(bxy, rxyz);
  if (!std::isfinite(fit.rms_mm))
    throw config::ConfigError(s.touch, "touch_points", "the points lie on one line");
  const Detection d = detectChessboard(detail::readImage(s.image), spec);
  if (!d.found) throw CalibrationError(s.image + ": " + d.reason);
  const TargetPose pose = solveTargetPose(boardPoints(spec), d.corners, k);
  const Eigen::Isometry3d T = robotFromCamera(fit.T_robot_board, pose.T_camera_target);
  log << format("touch fit rms %.2f mm (worst %.2f mm), PnP rms %.3f px\n", fit.rms_mm, fit.max_mm,
                pose.rms_px);
  config::saveExtrinsics(
      s.out, T,
      {"board on table, touched points + PnP", 1, pose.rms_px, fit.max_mm, -1, s.camera_name});
  log << "wrote " << s.out << "\n";
}

}  // namespace

void runExtrinsicsStep(const ExtrinsicsStep& s, std::ostream& log) {
  if (!s.touch.empty()) return runTouch(s, log);
  const bool in_hand = s.setup == "eye-in-hand";
  if (!in_hand && s.setup != "eye-to-hand")
    throw CalibrationError("--setup must be eye-to-hand or eye-in-hand");
  HandEyeOptions o;
  if (!parseHandEyeMethod(s.method, o.method))
    throw CalibrationError("--method " + s.method + ": tsai, park, horaud, andreff or daniilidis");
  o.refine = !s.no_refine;
  o.refine_intrinsics = !s.refine_intrinsics.empty();
  if (o.refine_intrinsics && s.no_refine)
    throw CalibrationError("--refine-intrinsics needs the refinement (drop --no-refine)");
  if (s.camera.empty() && s.visp.empty()) throw CalibrationError("give --camera FILE");
  const std::filesystem::path camera =
      s.camera.empty() ? findVispCameraXml(s.visp) : std::filesystem::path(s.camera);
  if (s.camera.empty()) log << "intrinsics from " << camera.string() << "\n";
  const auto setup = in_hand ? HandEyeSetup::kEyeInHand : HandEyeSetup::kEyeToHand;
  const HandEyeResult r = calibrateHandEye(handEyeViews(s), loadIntrinsics(camera), setup, o);
  const char* key = in_hand ? "T_gripper_camera" : "T_robot_camera";
  printHandEye(r, key, log);
  const std::string method = std::string(in_hand ? "eye_in_hand " : "eye_to_hand ") +
                             toString(o.method) + (o.refine ? " + reprojection refinement" : "") +
                             (o.refine_intrinsics ? " with the intrinsics" : "");
  config::saveExtrinsics(s.out, r.camera,
                         {method, static_cast<int>(r.residuals.size()), r.rms_px,
                          r.max_translation_mm, r.max_rotation_deg, s.camera_name},
                         key);
  log << "wrote " << s.out << " (" << key << ")\n";
  if (o.refine_intrinsics) {
    const geometry::Intrinsics& k = r.intrinsics;
    log << format("intrinsics refined with the robot's poses: fx %.3f fy %.3f cx %.3f cy %.3f px\n",
                  k.fx, k.fy, k.cx, k.cy);
    config::saveCameraOpenCv(s.refine_intrinsics, k, s.camera_name);
    config::saveCameraInfoRos(sibling(s.refine_intrinsics, "_ros.yaml"), k,
                              std::filesystem::path(s.refine_intrinsics).stem().string());
    log << "wrote " << s.refine_intrinsics << "\n";
  }
}

}  // namespace cellguard::calib
