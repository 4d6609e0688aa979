#include "perception/camera_stage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/camera.hpp"
#include "perception/fail_safe.hpp"
#include "perception/monitor_stages.hpp"

namespace cellguard::perception {

namespace {

// A frame whose time is this close to the set's is rasterised with the set's body.
constexpr double kSameTime = 1e-6;

}  // namespace

CameraStage::Camera::Camera(const MonitorSetup& s, const geometry::CameraConfig& config, int index,
                            const geometry::WorkspaceGrid& grid)
    : camera(config),
      guard(s.monitor.fail_safe, 1.0 / config.rate_hz, camera.width(), camera.height()),
      rasteriser(grid, camera, s.table_height, s.max_height, s.monitor.depth.mixed_pixel_gap),
      filter(grid, selfFilterPadding(s.monitor.self_filter, s.monitor.fail_safe)),
      covered(static_cast<size_t>(grid.size()), 0),
      blind(s.monitor.fail_safe.invalid_frames),
      moved(s.monitor.fail_safe.camera_moved_frames),
      period(1.0 / config.rate_hz) {
  status.name = config.name;
  status.camera = index;
}

CameraStage::CameraStage(const MonitorSetup& s, const geometry::WorkspaceGrid& grid)
    : setup_(s), grid_(grid) {
  cameras_.push_back(std::make_unique<Camera>(s, s.camera, s.camera_index, grid));
  for (size_t k = 0; k < s.more_cameras.size(); ++k) {
    if (!(s.more_cameras[k].rate_hz > 0.0)) {
      throw std::invalid_argument("monitor: camera '" + s.more_cameras[k].name +
                                  "' rate must be > 0");
    }
    cameras_.push_back(std::make_unique<Camera>(s, s.more_cameras[k],
                                                s.camera_index + 1 + static_cast<int>(k), grid));
  }
  for (const auto& c : cameras_) status_.push_back(c->status);
}

CameraStage::~CameraStage() = default;

bool CameraStage::admit(const DepthFrame* const* frames, std::size_t n, FrameFacts& facts,
                        SafetyStateMachine& machine, FrameResult& r) {
  for (auto& c : cameras_) {
    c->frame = nullptr;
    c->status.used = false;
    c->own_body = false;
  }
  const bool fused =
      count() == 1 ? admitOne(frames, n, facts, r) : admitSeveral(frames, n, facts, machine, r);
  for (size_t k = 0; k < cameras_.size(); ++k) status_[k] = cameras_[k]->status;
  return fused;
}

bool CameraStage::admitOne(const DepthFrame* const* frames, std::size_t n, FrameFacts& facts,
                           FrameResult& r) {
  Camera& c = *cameras_.front();
  if (n != 1) {
    facts.not_evaluated = Reason::kBadFrame;
    facts.not_evaluated_detail = "a set of " + std::to_string(n) +
                                 " frames for a monitor of one camera (" + c.status.name + ")";
    return false;
  }
  const DepthFrame& frame = *frames[0];
  r.frame = frame.index;
  r.timestamp = frame.timestamp;
  const std::string at = "frame " + std::to_string(frame.index);
  if (frame.camera != c.status.camera) {
    facts.not_evaluated = Reason::kBadFrame;
    facts.not_evaluated_detail = at + " comes from camera " + std::to_string(frame.camera) +
                                 "; this monitor watches camera " + std::to_string(c.status.camera);
    return false;
  }
  const FrameGuard::Admission admission = c.guard.admit(frame);
  if (admission.halt && !(admission.fresh && *admission.halt == Reason::kWatchdog)) {
    facts.not_evaluated = admission.halt;
    facts.not_evaluated_detail = admission.detail;
    return false;
  }
  facts.frame_late = admission.halt.has_value();
  if (facts.frame_late) facts.not_evaluated_detail = admission.detail;
  if (!admission.fresh) return false;
  c.frame = &frame;
  c.status.used = true;
  return true;
}

bool CameraStage::admitSeveral(const DepthFrame* const* frames, std::size_t n, FrameFacts& facts,
                               SafetyStateMachine& machine, FrameResult& r) {
  std::vector<const DepthFrame*> of(cameras_.size(), nullptr);
  const DepthFrame* newest = nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    const DepthFrame& f = *frames[i];
    const int slot = f.camera - setup_.camera_index;
    const bool known = slot >= 0 && slot < count();
    if (!known || of[static_cast<size_t>(slot)]) {
      facts.not_evaluated = Reason::kBadFrame;
      facts.not_evaluated_detail =
          "frame " + std::to_string(f.index) + " of camera " + std::to_string(f.camera) +
          (known ? ": two frames of this camera in one set"
                 : ": this monitor watches cameras " + std::to_string(setup_.camera_index) +
                       " to " + std::to_string(setup_.camera_index + count() - 1));
      return false;
    }
    of[static_cast<size_t>(slot)] = &f;
    if (!newest || f.timestamp > newest->timestamp) newest = &f;
  }
  if (!newest) return false;  // an empty set: nothing arrived
  r.frame = newest->index;
  r.timestamp = newest->timestamp;
  for (size_t k = 0; k < cameras_.size(); ++k) {
    admitCamera(*cameras_[k], of[k], r.timestamp, machine, r);
  }
  bool any = false, complete = true, all_late = true;
  std::string faults;
  for (const auto& c : cameras_) {
    if (c->status.fault) {
      faults += "; '" + c->status.name + "': " + toString(c->status.reason);
      continue;
    }
    complete &= c->status.used;
    any |= c->status.used;
    if (c->status.used) all_late &= c->late;
  }
  if (!faults.empty() && !any && complete) {  // every camera is out
    facts.not_evaluated = Reason::kCameraFault;
    facts.not_evaluated_detail = "frame " + std::to_string(r.frame) + ": no camera works" + faults;
    return false;
  }
  if (!complete || !any) return false;  // a working camera's frame is still to come
  facts.frame_late = all_late;
  if (all_late) facts.not_evaluated_detail = cameras_.front()->late_detail;
  return true;
}

void CameraStage::admitCamera(Camera& c, const DepthFrame* f, double t, SafetyStateMachine& machine,
                              FrameResult& r) {
  c.late = false;
  // Frames older than one frame period before the newest are not of this moment.
  if (!f || f->depth_mm.empty() || f->timestamp < t - c.period) {
    c.recovered = 0;
    if (!c.status.fault && c.guard.expired(t)) {
      fail(c, Reason::kWatchdog, "no frame for more than " + std::to_string(c.guard.limit()) + " s",
           false, machine, r);
    }
    return;
  }
  const FrameGuard::Admission a = c.guard.admit(*f);
  if (a.halt && !(a.fresh && *a.halt == Reason::kWatchdog)) {
    fail(c, *a.halt, a.detail, false, machine, r);
    c.recovered = 0;
    return;
  }
  if (!a.fresh) return;  // a repeat below the frozen-frame limit
  if (c.status.fault) {
    // Back only after as many good frames in a row as make a frozen camera; blind and moved
    // cameras stay out (they need a person to look).
    const int needed = std::max(1, setup_.monitor.fail_safe.frozen_frames);
    if (c.status.lasting || ++c.recovered < needed) return;
    c.status.fault = false;
    machine.note(Reason::kCameraFault, r.frame, r.timestamp,
                 "camera '" + c.status.name + "' delivers good frames again: back in the fusion",
                 r.events);
  }
  c.frame = f;
  c.status.used = true;
  c.late = a.halt.has_value();
  c.late_detail = a.detail;
}

void CameraStage::fail(Camera& c, Reason reason, const std::string& detail, bool lasting,
                       SafetyStateMachine& machine, FrameResult& r) {
  c.status.used = false;
  c.frame = nullptr;
  if (c.status.fault && (c.status.lasting || !lasting)) return;
  c.status.fault = true;
  c.status.lasting = lasting;
  c.status.reason = reason;
  c.status.detail = detail;
  c.recovered = 0;
  machine.note(Reason::kCameraFault, r.frame, r.timestamp,
               "camera '" + c.status.name + "' failed (" + toString(reason) + "): " + detail +
                   (lasting ? "; left out until the monitor restarts" : "; left out"),
               r.events);
}

bool CameraStage::posesAt(const RobotStage& robot, FrameFacts& facts) {
  if (count() == 1) return true;
  double t = -std::numeric_limits<double>::infinity();
  for (const auto& c : cameras_) {
    if (c->frame) t = std::max(t, c->frame->timestamp);
  }
  for (auto& c : cameras_) {
    if (!c->frame || std::abs(c->frame->timestamp - t) <= kSameTime) continue;
    std::string detail;
    if (const std::optional<Reason> why = robot.bodyAt(c->frame->timestamp, c->body, detail)) {
      facts.not_evaluated = why;
      facts.not_evaluated_detail = "frame " + std::to_string(c->frame->index) + " of camera '" +
                                   c->status.name + "': " + detail;
      return false;
    }
    c->own_body = true;
  }
  return true;
}

}  // namespace cellguard::perception
