#pragma once

// Private to perception/: the monitor's cameras. Per camera its frame guard, rasteriser and
// health; steps 1-3 for each, and their fusion into one height raster (docs/monitor.md,
// "Several cameras"). With one camera it is a thin wrapper: the frame is rasterised straight
// into the monitor's raster and the whole-frame rules are that camera's health.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/camera.hpp"
#include "geometry/robot_body.hpp"
#include "geometry/zones.hpp"
#include "perception/background_model.hpp"
#include "perception/decision.hpp"
#include "perception/depth_frame.hpp"
#include "perception/fail_safe.hpp"
#include "perception/height_raster.hpp"
#include "perception/monitor.hpp"
#include "perception/safety_state.hpp"
#include "perception/self_filter.hpp"

namespace cellguard::perception {

class RobotStage;

class CameraStage {
 public:
  CameraStage(const MonitorSetup& setup, const geometry::WorkspaceGrid& grid);
  ~CameraStage();

  int count() const { return static_cast<int>(cameras_.size()); }

  /// Sorts the set's frames to the cameras and runs each camera's guard; sets r.frame and
  /// r.timestamp (the newest frame's time) and marks the frames to fuse. Returns false when the
  /// set is not evaluated: facts.not_evaluated says why, or is empty for a repeat (or a set
  /// that lacks a working camera's frame). Camera faults and recoveries are noted in r.events.
  bool admit(const DepthFrame* const* frames, std::size_t n, FrameFacts& facts,
             SafetyStateMachine& machine, FrameResult& r);
  /// The pose at each fused frame's own time, where it is not the set's (after
  /// RobotStage::poseAt at the set's time). False, with facts.not_evaluated, when one is not
  /// usable.
  bool posesAt(const RobotStage& robot, FrameFacts& facts);
  /// Steps 1-3 for every fused frame, into one raster: per cell the highest point any camera
  /// sees; unseen only where no camera sees it (robot-hidden or occluded where any camera says
  /// so). `filter` holds the body at the set's time.
  void rasterise(const RobotStage& robot, const SelfFilter& filter, HeightRaster& out);
  /// Several cameras: each fused camera's health (blind in Z_d, moved), then, while any camera
  /// is out, whether the working ones saw, in their first frames, every Z_d cell any camera saw
  /// then, up to patches smaller than min_cluster_size (else facts.camera_lost, or facts.fault
  /// for a camera that moved).
  void judge(const geometry::Zones& zones, const BackgroundModel& model, FrameFacts& facts,
             std::string& detail, SafetyStateMachine& machine, FrameResult& r);
  /// Rasteriser::fillPoints from the camera each cell's point came from.
  void fillPoints(const std::vector<std::uint8_t>& cells, HeightRaster& out, std::size_t begin,
                  std::size_t end) const;

  void setBackground(const BackgroundModel& model);
  void updateBackground(const std::vector<int>& cells, const std::vector<float>& heights);

  /// No camera has delivered a fresh frame within the watchdog limit before `now` [s].
  bool expired(double now) const;
  double watchdogLimit() const;
  const std::vector<CameraStatus>& status() const { return status_; }

 private:
  struct Camera {
    Camera(const MonitorSetup& s, const geometry::CameraConfig& config, int index,
           const geometry::WorkspaceGrid& grid);

    geometry::PinholeCamera camera;
    FrameGuard guard;
    Rasteriser rasteriser;
    SelfFilter filter;    // the body at its frame's own time, when that is not the set's
    HeightRaster raster;  // several cameras: its own raster, before the fusion
    std::vector<std::uint8_t> covered;  // cells it saw in the first background.frames sets
    Persistence blind;
    Persistence moved;
    double period;  // [s]
    CameraStatus status;
    int recovered = 0;  // fresh frames in a row since its fault
    // This set's:
    const DepthFrame* frame = nullptr;
    bool late = false;  // fresh, after a gap longer than the watchdog limit
    std::string late_detail;
    bool own_body = false;
    geometry::RobotBody body;
  };
  bool admitOne(const DepthFrame* const* frames, std::size_t n, FrameFacts& facts, FrameResult& r);
  bool admitSeveral(const DepthFrame* const* frames, std::size_t n, FrameFacts& facts,
                    SafetyStateMachine& machine, FrameResult& r);
  /// Several cameras: one camera's frame of the set (or none), its guard, its fault or recovery.
  void admitCamera(Camera& c, const DepthFrame* frame, double t, SafetyStateMachine& machine,
                   FrameResult& r);
  void fail(Camera& c, Reason reason, const std::string& detail, bool lasting,
            SafetyStateMachine& machine, FrameResult& r);
  void fuse(HeightRaster& out) const;
  void learnCoverage();
  void checkHealth(Camera& c, const geometry::Zones& zones, const BackgroundModel& model,
                   SafetyStateMachine& machine, FrameResult& r);
  /// The largest connected patch of Z_d cells that some camera saw in its first frames and no
  /// working camera did [cells].
  int uncoveredDanger(const geometry::Zones& zones);

  const MonitorSetup& setup_;
  geometry::WorkspaceGrid grid_;
  std::vector<std::unique_ptr<Camera>> cameras_;
  std::vector<CameraStatus> status_;
  int coverage_sets_ = 0;           // frame sets that taught the cameras' coverage so far
  std::vector<std::uint8_t> lost_;  // uncoveredDanger's scratch, all 0 between calls
  std::vector<int> lost_cells_;
};

}  // namespace cellguard::perception
