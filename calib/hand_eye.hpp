#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry/camera.hpp"

namespace cellguard::calib {

/// Where the camera is.
enum class HandEyeSetup {
  kEyeToHand,  ///< fixed camera, target on the gripper (the paper's ceiling camera)
  kEyeInHand,  ///< camera on the gripper, target fixed in the cell
};

/// The closed-form AX = XB solvers of cv::calibrateHandEye.
enum class HandEyeMethod { kTsai, kPark, kHoraud, kAndreff, kDaniilidis };

/// Parses "tsai", "park", "horaud", "andreff", "daniilidis"; false for anything else.
bool parseHandEyeMethod(const std::string& name, HandEyeMethod& method);
const char* toString(HandEyeMethod method);

/// One robot pose with the target seen in that pose.
struct HandEyeView {
  std::string name;                            ///< image name, for messages
  Eigen::Isometry3d T_robot_gripper;           ///< gripper to robot base [m]
  std::vector<Eigen::Vector3d> target_points;  ///< target frame [m]
  std::vector<Eigen::Vector2d> pixels;         ///< where they were seen [px]
};

/// Options of the hand-eye calibration.
struct HandEyeOptions {
  HandEyeMethod method = HandEyeMethod::kPark;
  bool refine = true;  ///< minimise reprojection error over X and the target pose
  /// Refine the camera's intrinsics (f, c, k1, k2, p1, p2, k3) together with X and the target
  /// pose: the robot's poses tie every view's target pose to two transforms, which constrains
  /// the intrinsics far better than free per-view poses (the principal point above all). Only
  /// as good as the robot's kinematics: off for a robot whose poses are known to a few mm only.
  bool refine_intrinsics = false;
  /// A pose is flagged when its implied target pose is further off than max(flag_mm, 3 × the
  /// median over all poses) [mm], or likewise in rotation [deg] or reprojection error [px].
  double flag_mm = 5.0;
  double flag_deg = 0.5;
  double flag_px = 2.0;
};

/// How well one pose agrees with the solution.
struct PoseResidual {
  std::string name;
  double translation_mm = 0;   ///< distance of this pose's implied target pose from the solution
  double rotation_deg = 0;     ///< angle between them
  double reprojection_px = 0;  ///< RMS reprojection error with the solved transforms
  bool flagged = false;        ///< stands out from the other poses (see HandEyeOptions)
};

/// A hand-eye calibration. For eye-to-hand, camera = T_robot_camera and target =
/// T_gripper_target; for eye-in-hand, camera = T_gripper_camera and target = T_robot_target.
struct HandEyeResult {
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d camera_closed_form = Eigen::Isometry3d::Identity();  ///< before refinement
  double rms_px_closed_form = 0;  ///< reprojection RMS of the closed form [px]
  double rms_px = 0;              ///< reprojection RMS of the final solution [px]
  /// The intrinsics in effect: as given, or as refined with refine_intrinsics.
  geometry::Intrinsics intrinsics;
  std::vector<PoseResidual> residuals;
  double max_translation_mm = 0;
  double max_rotation_deg = 0;
  /// Non-empty when the robot's poses are too alike to pin the answer down (poseWarning).
  std::string warning;
};

/// How the robot's poses differ in orientation: the largest rotation between any two [deg], and
/// the largest angle between the axes of the rotations between pairs that turn by at least 5°
/// [deg] (AX = XB needs rotations about at least two axes; rotations about one axis leave the
/// translation along it free).
struct PoseSpread {
  double max_rotation_deg = 0;
  double axis_spread_deg = 0;
};
PoseSpread poseSpread(const std::vector<Eigen::Isometry3d>& T_robot_gripper);

/// A warning for poses that turn by less than `min_rotation_deg` (15°) or only about axes within
/// `min_axis_spread_deg` (15°) of each other; empty when they are varied enough.
std::string poseWarning(const PoseSpread& spread, double min_rotation_deg = 15.0,
                        double min_axis_spread_deg = 15.0);

/// Solves AX = XB from the target poses (PnP per view) and the robot poses, then optionally
/// refines. Needs at least 3 views with non-parallel rotation axes. Throws CalibrationError
/// naming the view when a view has fewer than 4 points or when there are too few views.
HandEyeResult calibrateHandEye(const std::vector<HandEyeView>& views,
                               const geometry::Intrinsics& intrinsics, HandEyeSetup setup,
                               const HandEyeOptions& options = {});

/// Levenberg–Marquardt over the 12 unknowns (camera and target transforms of `initial`),
/// minimising the reprojection error of every target point in every view. Returns the refined
/// pair; residuals are filled by the caller.
HandEyeResult refineHandEye(const std::vector<HandEyeView>& views,
                            const geometry::Intrinsics& intrinsics, HandEyeSetup setup,
                            const HandEyeResult& initial);

/// The same over the intrinsics too (refine_intrinsics): 12 + 9 unknowns. Returns the refined
/// pair with `intrinsics` set.
HandEyeResult refineHandEyeAndIntrinsics(const std::vector<HandEyeView>& views,
                                         const geometry::Intrinsics& intrinsics, HandEyeSetup setup,
                                         const HandEyeResult& initial);

/// The target-to-camera transform that `camera` and `target` predict for a view.
Eigen::Isometry3d predictedTargetInCamera(const Eigen::Isometry3d& T_robot_gripper,
                                          HandEyeSetup setup, const Eigen::Isometry3d& camera,
                                          const Eigen::Isometry3d& target);

}  // namespace cellguard::calib
