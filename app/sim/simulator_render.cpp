// The simulator's cameras: each camera's view of the scene, with its noise and its faults
// (bumped, frozen, dropped, invalid depth), and the IR image of the calibrated one.

#include <Eigen/Geometry>

#include "app/sim/simulator.hpp"

namespace cellguard::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

const Renderer& Simulator::rendererAt(int k, double t) {
  CameraView& v = views_[static_cast<size_t>(k)];
  if (!faultActive("camera_bump", t, k)) return *v.renderer;
  if (!v.bumped_renderer) {
    geometry::CameraConfig moved = v.config;
    for (const auto& f : scenario_.faults) {
      if (f.type != "camera_bump" || !hits(f, k)) continue;
      moved.T_robot_camera.translation() += f.translation;
      moved.T_robot_camera.linear() =
          moved.T_robot_camera.linear() *
          Eigen::AngleAxisd(f.rotation_deg * kPi / 180.0, Eigen::Vector3d::UnitX()).matrix();
    }
    v.bumped_camera = std::make_unique<geometry::PinholeCamera>(moved);
    v.bumped_renderer = std::make_unique<Renderer>(*v.bumped_camera);
  }
  return *v.bumped_renderer;
}

void Simulator::renderView(int k, double t, perception::DepthFrame& out) {
  CameraView& v = views_[static_cast<size_t>(k)];
  rendererAt(k, t).render(scene_, v.render);
  auto& depth = out.depth_mm;
  // A dropped frame is still drawn with noise, so the noise stream is the same with or without
  // the fault.
  v.noise->apply(v.render, scene_, v.rng, depth);
  if (faultActive("frozen_frames", t, k) && !v.last_delivered.empty()) depth = v.last_delivered;
  const int w = v.render.width;
  for (const auto& f : scenario_.faults) {
    if (f.type != "invalid_depth" || t < f.start || t >= f.start + f.duration || !hits(f, k))
      continue;
    for (int row = static_cast<int>(f.region[1]); row < static_cast<int>(f.region[3]); ++row)
      for (int u = static_cast<int>(f.region[0]); u < static_cast<int>(f.region[2]); ++u)
        depth[static_cast<size_t>(row * w + u)] = 0;
  }
  if (faultActive("dropped_frames", t, k))
    depth.clear();
  else
    v.last_delivered = depth;
}

void Simulator::renderDepth(double t, SimFrame& frame) {
  frame.more_cameras.resize(views_.size() - 1);
  bool any = false;
  for (int k = 0; k < cameraCount(); ++k) {
    perception::DepthFrame& out = k == 0 ? frame.depth : frame.more_cameras[k - 1];
    renderView(k, t, out);
    any = any || !out.depth_mm.empty();
  }
  if (board_) {
    std::vector<PrintedBoard> boards{*board_};
    const ProjectorLight* light = projector_ && projector_->lit() ? projector_.get() : nullptr;
    if (light) projector_->prepare(scene_);
    const int k = ir_camera_;
    renderIr(views_[static_cast<size_t>(k)].render, rendererAt(k, t).camera(), scene_, boards, ir_,
             ir_rng_, frame.ir, light);
    frame.ir_camera = k;
    if ((k == 0 ? frame.depth : frame.more_cameras[static_cast<size_t>(k - 1)]).depth_mm.empty())
      frame.ir.clear();
  }
  frame.delivered = any;
}

const geometry::PinholeCamera& Simulator::seenFrom(int k) const {
  const CameraView& v = view(k);
  return faultActive("camera_bump", time_, k) && v.bumped_camera ? *v.bumped_camera : *v.camera;
}

}  // namespace cellguard::sim
