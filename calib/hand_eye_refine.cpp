#include "calib/board_pose.hpp"
#include "calib/hand_eye.hpp"
#include "calib/least_squares.hpp"

namespace cellguard::calib {
namespace {

// Parameters are small corrections (rotation vector, translation) applied on the right of the
// starting transforms, so the solver works near zero where the rotation vector is well behaved.
Eigen::Isometry3d perturb(const Eigen::Isometry3d& base, const Eigen::VectorXd& x, int at) {
  Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
  d.linear() = rotationFromVector(x.segment<3>(at));
  d.translation() = x.segment<3>(at + 3);
  return base * d;
}

// Intrinsics as parameters: fx, fy, cx, cy, k1, k2, p1, p2, k3 (offsets from `base`).
geometry::Intrinsics intrinsicsOf(const geometry::Intrinsics& base, const Eigen::VectorXd& x,
                                  int at) {
  geometry::Intrinsics k = base;
  k.fx += x[at];
  k.fy += x[at + 1];
  k.cx += x[at + 2];
  k.cy += x[at + 3];
  for (int i = 0; i < 5; ++i) k.distortion[static_cast<size_t>(i)] += x[at + 4 + i];
  return k;
}

ResidualFunction reprojection(const std::vector<HandEyeView>& views,
                              const geometry::Intrinsics& intrinsics, HandEyeSetup setup,
                              const HandEyeResult& initial, bool with_intrinsics) {
  Eigen::Index n = 0;
  for (const auto& v : views) n += 2 * static_cast<Eigen::Index>(v.pixels.size());
  return [&views, intrinsics, setup, initial, with_intrinsics, n](const Eigen::VectorXd& x,
                                                                  Eigen::VectorXd& r) {
    const Eigen::Isometry3d cam = perturb(initial.camera, x, 0);
    const Eigen::Isometry3d tgt = perturb(initial.target, x, 6);
    const geometry::Intrinsics k = with_intrinsics ? intrinsicsOf(intrinsics, x, 12) : intrinsics;
    r.resize(n);
    Eigen::Index i = 0;
    for (const auto& v : views) {
      const Eigen::Isometry3d T = predictedTargetInCamera(v.T_robot_gripper, setup, cam, tgt);
      for (size_t j = 0; j < v.pixels.size(); ++j) {
        const Eigen::Vector3d p = T * v.target_points[j];
        // A point behind the camera gets a large but finite residual so LM backs off.
        const Eigen::Vector2d e =
            p.z() > 1e-6 ? projectPoint(k, p) - v.pixels[j] : Eigen::Vector2d(1e4, 1e4);
        r(i++) = e.x();
        r(i++) = e.y();
      }
    }
  };
}

}  // namespace

HandEyeResult refineHandEyeAndIntrinsics(const std::vector<HandEyeView>& views,
                                         const geometry::Intrinsics& intrinsics, HandEyeSetup setup,
                                         const HandEyeResult& initial) {
  const ResidualFunction f = reprojection(views, intrinsics, setup, initial, true);
  LeastSquaresOptions o;
  o.max_iterations = 200;
  const LeastSquaresResult lm = levenbergMarquardt(f, Eigen::VectorXd::Zero(21), o);
  HandEyeResult out = initial;
  out.camera = perturb(initial.camera, lm.x, 0);
  out.target = perturb(initial.target, lm.x, 6);
  out.intrinsics = intrinsicsOf(intrinsics, lm.x, 12);
  return out;
}

HandEyeResult refineHandEye(const std::vector<HandEyeView>& views,
                            const geometry::Intrinsics& intrinsics, HandEyeSetup setup,
                            const HandEyeResult& initial) {
  const ResidualFunction f = reprojection(views, intrinsics, setup, initial, false);
  const LeastSquaresResult lm = levenbergMarquardt(f, Eigen::VectorXd::Zero(12));
  HandEyeResult out = initial;
  out.camera = perturb(initial.camera, lm.x, 0);
  out.target = perturb(initial.target, lm.x, 6);
  out.intrinsics = intrinsics;
  return out;
}

}  // namespace cellguard::calib
