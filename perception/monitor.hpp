#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "geometry/zones.hpp"
#include "perception/background_model.hpp"
#include "perception/buttons.hpp"
#include "perception/change_detection.hpp"
#include "perception/depth_frame.hpp"
#include "perception/monitor_config.hpp"
#include "perception/robot_state.hpp"
#include "perception/safety_state.hpp"

namespace cellguard::perception {

/// Wall time each step of one frame took [µs] (steady clock).
struct StepTimes {
  double admit = 0;                  ///< size, watchdog and frozen-frame checks (content hash)
  double zones = 0;                  ///< joint interpolation, body, Z_r/Z_d/Z_h, self-filter set-up
  double deproject = 0;              ///< step 1 alone; 0 here: Monitor::process runs steps 1-3
                                     ///< as one pass (see Rasteriser), timed below
  double self_filter_rasterise = 0;  ///< steps 1-3: deprojection with the mixed-pixel filter,
                                     ///< self-filter and rasterisation, one pass over the pixels
  double compare = 0;                ///< step 4
  double cluster = 0;                ///< step 5
  double decide = 0;                 ///< step 7: HALT test, buttons, stillness, state machine
  double model_update = 0;           ///< accepted changes written into the OctoMap and I_S
  double distance = 0;               ///< FCL distance between the clusters and the body
  double total = 0;
};

/// One surviving change cluster.
struct ClusterSummary {
  int size = 0;                  ///< cells
  bool in_danger = false;        ///< a cell in Z_d
  bool robot_zone_only = false;  ///< every cell in Z_r (the robot's own doing)
  bool unseen_danger = false;    ///< continues into unknown/robot-hidden cells that reach Z_d
  bool press = false;            ///< presses a virtual button
  bool robot_explained = false;  ///< every cell is explained by the robot's doing: the top of
                                 ///< an object it set down, the surface it uncovered picking one
                                 ///< up, or what its resting arm hid while learning
  bool still = false;            ///< its interior cells (all, without any) kept their height
                                 ///< for the still time; the rim may flicker
  float top = 0.0f;              ///< highest point [m, robot frame z]
  int danger_cells = 0;          ///< cells in Z_d
  float centroid_x = 0.0f;       ///< mean cell centre [m, robot frame]
  float centroid_y = 0.0f;
  float max_rise = 0.0f;  ///< largest I − I_S over its cells [m] (< 0: all dropped)
};

/// How one camera of the monitor is doing (FrameResult::cameras), after a frame set.
struct CameraStatus {
  std::string name;      ///< the cell's camera name
  int camera = 0;        ///< its DepthFrame::camera
  bool used = false;     ///< its frame went into this frame set's raster
  bool fault = false;    ///< failed: left out of the fusion (see `reason`)
  bool lasting = false;  ///< the fault lasts until the monitor restarts (blind, moved)
  Reason reason = Reason::kCameraFault;  ///< the fault's kind (frozen, watchdog, bad frame,
                                         ///< blind danger zone, camera moved); with `fault`
  std::string detail;                    ///< what was found, with the frame
};

/// A still change region the operator is asked to confirm (one per connected region).
struct ConfirmRequest {
  int cluster = -1;        ///< index into FrameResult::clusters
  std::vector<int> cells;  ///< its cells (row-major grid indices), to highlight
};

/// What the monitor concluded from one frame. Default-constructed, it says HALT.
struct FrameResult {
  std::uint64_t frame = 0;
  double timestamp = 0.0;  ///< the frame's [s]
  bool evaluated = false;  ///< false: no result this frame (bad, repeated or learning
                           ///< frame, or no usable pose); `state` still holds
  SafetyState state = SafetyState::kHalt;  ///< after this frame
  std::vector<Reason> halt_reasons;        ///< HALT/FAULT conditions found in this frame
  std::vector<Event> events;               ///< write them before the next frame (nothing is lost)
  int changed_cells = 0;                   ///< |I_S − I| >= τ before clustering
  int danger_cells = 0;                    ///< cells of Z_d
  int blind_cells = 0;  ///< of them without depth and not robot-hidden (the blind share)
  std::vector<ClusterSummary> clusters;
  std::vector<ConfirmRequest> confirm_requests;
  int model_cells_updated = 0;  ///< cells the model took this frame
  double min_distance = std::numeric_limits<double>::infinity();  ///< cluster ↔ body [m]
  double joint_skew = 0.0;  ///< pose age used for the hull [s]
  /// Share of its programmed speed the robot may move at, for a robot link's speed slider:
  /// 0 unless the state is RUN; 1 in RUN with zones.mode fixed; with speed_separation, the
  /// largest share that keeps the protective separation to the nearest change.
  double speed_fraction = 0.0;
  /// One per camera of the monitor, in MonitorSetup order (camera, then more_cameras).
  std::vector<CameraStatus> cameras;
  StepTimes times;

  bool robotMayMove() const { return state == SafetyState::kRun; }
};

/// The safety monitor: the paper's shared-workspace model (section 3) with the fail-safe rules
/// of docs/monitor.md, for one camera or several fused into one height raster. process() is the
/// only per-frame call; tick() and command() may be called between frames. Not thread-safe:
/// call from one thread.
///
/// Without a background the first `monitor.background.frames` fresh frames (empty cell, robot at
/// rest) build it; the monitor starts, and stays, HALT until ENABLE+GO.
class Monitor {
 public:
  /// Throws std::invalid_argument for an inconsistent setup (invalid camera, grid, zones or
  /// robot; self-filter padding larger than the robot margin ω; a background of another size;
  /// zones.mode speed_separation without stopping data for the robot model).
  explicit Monitor(const MonitorSetup& setup, std::optional<BackgroundModel> background = {});
  ~Monitor();
  Monitor(const Monitor&) = delete;
  Monitor& operator=(const Monitor&) = delete;

  /// Runs the whole per-frame path. `robot` is the latest joint reading (it joins a short
  /// history; the pose is interpolated to frame.timestamp). Never throws for bad input: a bad
  /// frame halts with Reason::kBadFrame and a message naming the frame.
  FrameResult process(const DepthFrame& frame, const RobotState& robot);
  /// The same for a frame set of several cameras (one frame per camera of the setup; a camera
  /// without a frame, or with an empty one, delivered nothing). The frames within one frame
  /// period of the newest are fused, each rasterised with the robot's pose at its own time. A
  /// camera whose frames stop, freeze or are bad, or that goes blind or moves, is a camera
  /// fault (Reason::kCameraFault event naming it): it is left out, and the monitor goes on
  /// while the others see every Z_d cell seen while learning, else halts. A set that lacks the
  /// frame of a working camera is not evaluated (the state holds), as a repeated frame.
  FrameResult process(const FrameSet& frames, const RobotState& robot);
  /// Adds a joint reading between frames (e.g. from a 125 Hz driver stream).
  void addRobotState(const RobotState& robot);
  /// Watchdog, for the live loop to call between frames: HALT when no fresh frame arrived
  /// within the limit before `now` [s, monitor clock]. Returns the events it caused.
  std::vector<Event> tick(double now);
  /// A command from any input, evaluated against the latest frame; refused (event) when that
  /// frame is older than the watchdog limit or the danger zone is not clear.
  std::vector<Event> command(const Command& command, double now);

  SafetyState state() const;
  bool learning() const;
  /// The background model (only after learning(); throws std::logic_error before).
  const BackgroundModel& background() const;
  /// Writes the background as `.bt`. Throws std::runtime_error (or logic_error while learning).
  /// The file carries backgroundIdentity(setup) (BackgroundModel::save).
  void saveBackground(const std::filesystem::path& path) const;

  /// Views of the latest evaluated frame, for UIs and tests (row-major grid cells).
  const geometry::Zones& zones() const;
  const std::vector<float>& currentHeights() const;       ///< I [m], NaN = unseen
  const std::vector<std::uint8_t>& robotHidden() const;   ///< 1 = robot-hidden
  const std::vector<std::uint8_t>& humanChanges() const;  ///< M_h
  const ChangeClusters& clusters() const;
  const std::vector<ButtonStatus>& buttons() const;
  double selfFilterPadding() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The identity a background saved by this setup's monitor carries, and one loaded for it must
/// (geometry::backgroundIdentity of its grid, table, height band and camera).
std::string backgroundIdentity(const MonitorSetup& setup);

}  // namespace cellguard::perception
