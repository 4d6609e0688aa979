#pragma once

// Private to perception/: the monitor's state, shared by monitor.cpp (the per-frame path) and
// monitor_decide.cpp (step 7, the decision).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/camera.hpp"
#include "geometry/robot_body.hpp"
#include "perception/background_model.hpp"
#include "perception/buttons.hpp"
#include "perception/change_detection.hpp"
#include "perception/fail_safe.hpp"
#include "perception/height_raster.hpp"
#include "perception/joint_history.hpp"
#include "perception/monitor.hpp"
#include "perception/self_filter.hpp"

namespace cellguard::perception {

/// Step 7's findings for one frame, before they reach the state machine.
struct Assessment {
  FrameVerdict verdict;
  bool danger_clear = false;         ///< nothing meets Z_d and no fail-safe fired
  bool clear_after_confirm = false;  ///< as above once the confirm requests are accepted
  std::vector<Command> commands;     ///< from the virtual buttons
  std::vector<std::string> presses;
};

/// Per-frame cell counts for the scene checks.
struct CellCounts {
  int danger = 0;          ///< cells of Z_d
  int watchable = 0;       ///< of them seen while learning
  int blind = 0;           ///< of those unknown now and not robot-hidden
  int static_known = 0;    ///< seen cells outside Z_r
  int static_changed = 0;  ///< of them changed
};

struct Monitor::Impl {
  explicit Impl(const MonitorSetup& setup);

  // Per-frame path (monitor.cpp).
  bool admit(const DepthFrame& frame, const RobotState& robot, FrameResult& r);
  bool poseForFrame(double t, FrameResult& r);
  void updateZones(double t);
  void learn(double t, FrameResult& r);
  void updateModel(FrameResult& r);
  /// Writes accept_cells/accept_heights into the model and the rasteriser's shadow test.
  void acceptIntoModel();
  void measureDistance(FrameResult& r);

  // Step 7 (monitor_decide.cpp).
  void decide(const DepthFrame& frame, FrameResult& r);
  Assessment assess(double t, FrameResult& r);
  CellCounts scanCells();
  void resetStillness();
  void markUnseenDanger();
  bool nearUnseenDanger(int cell) const;  ///< it or one of its 8 neighbours is unseen danger
  bool insideDanger(int cell) const;      ///< it and its 8 neighbours (in the grid) are in Z_d
  void summariseClusters(FrameResult& r);
  void updateStillness(double t, FrameResult& r);
  bool interior(int cell, int label) const;  ///< its four neighbours are in cluster `label`
  void findConfirmRequests(FrameResult& r);
  void checkSceneHealth(const CellCounts& n, FrameResult& r, Assessment& a);
  void applyCommand(const Command& c, double t, std::vector<Event>& events);

  MonitorSetup setup;
  geometry::WorkspaceGrid grid;
  geometry::PinholeCamera camera;
  geometry::RobotModel robot_model;
  FrameGuard guard;
  JointHistory joints;
  SelfFilter self_filter;
  Rasteriser rasteriser;
  GridClusterer clusterer;
  ButtonPanel panel;
  SafetyStateMachine machine;
  BackgroundBuilder builder;
  std::optional<BackgroundModel> model;
  Persistence blind_danger;
  Persistence camera_moved;
  int wide_square;  ///< keepWideChanges' square [cells]

  // Scratch reused every frame.
  HeightRaster current;
  std::vector<std::uint8_t> changed;       ///< step 4's compare
  std::vector<std::uint8_t> wide_changes;  ///< of them, those keepWideChanges keeps
  std::vector<std::uint8_t> scratch;
  ChangeClusters clusters;
  geometry::RobotBody body;
  geometry::Zones zones;
  std::vector<std::uint8_t> unseen_danger;
  std::vector<int> unseen_cells;  ///< the cells set in unseen_danger
  std::vector<int> stack;
  std::vector<std::pair<int, int>> flood_runs;  ///< markUnseenDanger: runs [first, last] of a row
  std::vector<std::uint8_t> seed_row;  ///< scanCells: one row of the zones' box, 1 = flood seed
  std::vector<std::uint8_t> human_changes;
  std::vector<int> human_cells;  ///< the cells set in human_changes
  std::vector<std::uint8_t> cluster_is_press;
  std::vector<float> still_ref;
  std::vector<double> still_since;
  std::vector<int> still_cells;  ///< the cells whose still_since is not NaN
  /// Per cell with a running clock, the frames in a row it showed the background.
  std::vector<std::uint8_t> background_run;
  static constexpr int kBackgroundFrames = 3;
  std::vector<int> accept_cells;
  std::vector<float> accept_heights;
  std::vector<float> rendered;
  std::vector<Eigen::Vector3d> cluster_points;

  // What the previous frames left behind.
  bool announced = false;
  PoseAtFrame pose;
  std::string carried;
  std::optional<geometry::OrientedBox> carried_box;
  /// Where the robot's doing leaves a change for the model to take: the place an object was
  /// picked up from or set down on (its box grown by ω), and the cells the resting arm hid while
  /// learning. A footprint belongs to Z_r (its changes update the model) while the robot's own
  /// Z_r overlaps it and release_settle after; a cluster that reaches into it from outside Z_r
  /// counts as touching Z_d.
  struct Footprint {
    geometry::Mask area;
    double until = 0.0;  ///< [s]
  };
  std::vector<Footprint> footprints;
  geometry::Mask footprint_cells;   ///< union of the live footprints, this frame
  geometry::CellBox footprint_box;  ///< its bounds (empty: no footprint cells)
  std::uint64_t last_frame = 0;
  double last_time = 0.0;
  bool last_evaluated = false;
  bool last_clear = false;
  bool last_clear_after_confirm = false;
  std::vector<ConfirmRequest> last_requests;
};

}  // namespace cellguard::perception
