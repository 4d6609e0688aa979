#pragma once

// Private to perception/: the stages of the per-frame path. Each owns its state between frames;
// Monitor::process (monitor.cpp) only wires them, in the order of docs/monitor.md.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/robot_body.hpp"
#include "geometry/zones.hpp"
#include "perception/background_model.hpp"
#include "perception/change_detection.hpp"
#include "perception/decision.hpp"
#include "perception/fail_safe.hpp"
#include "perception/height_raster.hpp"
#include "perception/joint_history.hpp"
#include "perception/monitor.hpp"
#include "perception/self_filter.hpp"

namespace cellguard::perception {

class CameraStage;

/// The robot: joint history, pose at the frame, body, zones with footprints, motion.
class RobotStage {
 public:
  RobotStage(const MonitorSetup& setup, const geometry::WorkspaceGrid& grid);

  void addReading(const RobotState& reading) { joints_.add(reading); }
  /// Interpolates the pose to t. Returns why it cannot be used (no valid reading, an unknown
  /// object, a reading too old or two readings too far apart), with `detail`; nullopt if usable.
  std::optional<Reason> poseAt(double t, std::string& detail);
  /// The body at t [s] (another camera's frame time), checked as poseAt checks the pose; the
  /// frame's pose and everything update() derives stay as they are.
  std::optional<Reason> bodyAt(double t, geometry::RobotBody& body, std::string& detail) const;
  /// The body, Z_r/Z_d/Z_h with the live footprints, and the self-filter's body, at t.
  void update(double t, SelfFilter& filter);
  /// Makes `area` a footprint (in Z_r) until the robot has left it plus release_settle.
  void addFootprint(const geometry::Mask& area, double t);

  /// The joints moved between the last two frames.
  bool movedLastFrame() const { return moved_last_frame_; }
  /// The robot acted (its joints moved, or it picked up or released an object) within
  /// `window` [s] before t.
  bool actedWithin(double t, double window) const { return t - last_action_ <= window; }
  /// Z_r ∪ Z_d has a cell on the grid's outermost ring: beyond it the zone is unwatched.
  bool zoneAtGridEdge() const;
  /// The robot's own doing explains this cell's change: it lies where an object was set down
  /// and reads the object's top (within τ), where one was picked up and reads lower than the
  /// model or no higher than the object's top (the surface it left, the object leaving), or
  /// under the arm's rest pose and was never seen (`observed` false: what the arm uncovers as
  /// it first moves). Heights [m].
  bool explains(int cell, float height, float model_height, bool observed) const;
  /// Makes `area` (the cells the resting arm hid while learning) a footprint whose never-seen
  /// cells explains() accepts.
  void addRestFootprint(const geometry::Mask& area, double t);
  /// A cell the resting arm hid while learning, or where the robot set an object down or picked
  /// one up, stays a footprint, once the robot (and there its shadow) has left it, until the
  /// camera has seen what is there: until settle(cell), then release_settle.
  bool waiting(int cell) const { return waiting_[static_cast<size_t>(cell)] != 0; }
  void settle(int cell) { waiting_[static_cast<size_t>(cell)] = 0; }
  /// The footprint cell lay in the robot's own Z_r (without footprints), or in its shadow where it
  /// set an object down or picked one up (inArmsShadow), at the last update.
  bool inOwnZone(int cell) const { return own_zone_[static_cast<size_t>(cell)] != 0; }
  /// The live footprint cells.
  const std::vector<int>& footprintList() const { return footprint_list_; }

  const geometry::Zones& zones() const { return zones_; }
  const geometry::Mask& footprintCells() const { return footprint_cells_; }
  const geometry::RobotBody& body() const { return body_; }
  double skew() const { return pose_.skew; }
  /// The fastest control point's speed between the last two frames [m/s] (0 for the first).
  double bodySpeed() const { return body_speed_; }

 private:
  void updateFootprints(double t);
  /// The camera's view of where the robot set an object down or picked one up is blocked by the
  /// arm (its links cast from the camera onto the place's plane), or partly blocked: such a cell
  /// counts as under the robot's own Z_r, so the footprint keeps it until the shadow has left.
  bool inArmsShadow(int cell) const;
  /// The arm's links, cast from `eye` onto the plane z [m], cover the cell.
  bool inShadowFrom(const Eigen::Vector3d& eye, int cell, double z) const;
  /// Why `pose` cannot be used (poseAt's reasons), with `detail`; nullopt if usable.
  std::optional<Reason> usable(const PoseAtFrame& pose, std::string& detail) const;
  void updateSpeed(double t);
  /// Records where an object was set down (its top) or picked up, for explains().
  void addPlace(const geometry::OrientedBox& box, bool picked);

  const MonitorSetup& setup_;
  geometry::WorkspaceGrid grid_;
  geometry::RobotModel model_;
  JointHistory joints_;
  PoseAtFrame pose_;
  geometry::RobotBody body_;
  geometry::Zones zones_;
  std::string carried_;
  std::optional<geometry::OrientedBox> carried_box_;
  // Footprints, per cell: where the robot just worked (an object picked up or set down, the
  // cells the resting arm hid while learning) stays in Z_r until release_settle after the
  // robot's own Z_r last covered the cell. 0 = no footprint.
  std::vector<double> footprint_until_;
  std::vector<int> footprint_list_;  ///< the cells with footprint_until_ > 0
  /// Per footprint cell, what the robot did there and the top [m] of the object it handled.
  /// Cleared with the footprint cell.
  enum class Place : std::uint8_t { kNone, kReleased, kPicked, kRest };
  std::vector<Place> place_;
  std::vector<float> place_top_;
  geometry::Mask footprint_cells_;           ///< the cells of footprint_list_ as a mask
  std::vector<std::uint8_t> waiting_;        ///< see waiting()
  std::vector<std::uint8_t> own_zone_;       ///< see inOwnZone(), for footprint cells
  const std::vector<Eigen::Vector3d> eyes_;  ///< the cameras' centres, robot frame [m]
  std::optional<geometry::JointVector> last_q_;
  std::vector<Eigen::Vector3d> last_points_;  ///< the control points at the previous frame
  double last_t_ = 0.0;
  double body_speed_ = 0.0;
  bool moved_last_frame_ = false;
  double last_action_ = -1e300;  ///< [s] the last frame in which the robot acted
};

/// Steps 4 and 5: compare with I_S, drop thin changes, cluster.
struct ChangeStage {
  ChangeStage(const MonitorSetup& setup, const geometry::WorkspaceGrid& grid);
  /// Step 4: marks the changes and drops the thin ones; returns the number of cells kept.
  int compare(const BackgroundModel& model, const HeightRaster& current);
  /// Step 5: the kept changes' points, then their clusters.
  void cluster(const CameraStage& cameras, HeightRaster& current);

  float tau;
  int wide_square;  ///< keepWideChanges' square [cells]
  geometry::WorkspaceGrid grid;
  GridClusterer clusterer;
  std::vector<std::uint8_t> changed;       ///< the compare
  std::vector<std::uint8_t> wide_changes;  ///< of them, those keepWideChanges keeps
  int wide_count = 0;                      ///< cells set in wide_changes
  std::pair<int, int> wide_rows{0, 0};     ///< grid rows [first, second) holding all of them
  std::vector<std::uint8_t> scratch;
  ChangeClusters clusters;
};

/// Per-frame cell counts for the scene checks.
struct CellCounts {
  int danger = 0;          ///< cells of Z_d
  int watchable = 0;       ///< of them seen while learning
  int blind = 0;           ///< of those unknown now, not robot-hidden and not occluded
  int static_known = 0;    ///< seen cells outside Z_r
  int static_changed = 0;  ///< of them changed
};

/// Unseen danger, blind cells and the camera checks: what the frame says about the scene.
class SceneStage {
 public:
  SceneStage(const MonitorSetup& setup, const geometry::WorkspaceGrid& grid);
  /// Counts the zone cells, marks the unseen-danger region and the blind cells.
  /// `wide_count` is the number of cells set in wide_changes.
  void scan(const geometry::Zones& zones, const BackgroundModel& model, const HeightRaster& current,
            const std::vector<std::uint8_t>& wide_changes, int wide_count);
  /// The blind and camera-moved rules; fills facts.blind_danger / facts.fault and the counts.
  void judge(const geometry::Zones& zones, const ChangeClusters& clusters, FrameFacts& facts,
             std::string& detail, FrameResult& r);
  /// The cell or one of its 8 neighbours lies in the unseen-danger region.
  bool nearUnseenDanger(int cell) const;
  bool anyUnseenDanger() const { return !unseen_cells_.empty(); }

 private:
  void clear();
  /// The seeds of row y's cells [begin, end) of zones.bounds (seed_row_): unseen danger, blind.
  void seedRow(const geometry::Zones& zones, int y, int begin, int end, const HeightRaster& current,
               const std::uint8_t* observed);
  /// The cell (x, y) and its neighbours in the grid all lie in Z_d.
  bool insideDanger(const geometry::Zones& zones, int x, int y) const;
  /// The largest connected patch of blind cells that touches a change or Z_d's outer edge.
  int largestExposedBlindPatch(const geometry::Zones& zones, const ChangeClusters& clusters);
  /// Of it, the flood over wide_blind_ (the blind cells that hold the change square).
  int largestWidePatch(const geometry::Zones& zones, const ChangeClusters& clusters);

  const MonitorSetup& setup_;
  geometry::WorkspaceGrid grid_;
  CellCounts counts_;
  Persistence blind_share_;
  Persistence camera_moved_;
  std::vector<std::uint8_t> unseen_danger_;
  std::vector<int> unseen_cells_;  ///< the cells set in unseen_danger_
  std::vector<std::uint8_t> blind_;
  std::vector<int> blind_cells_;  ///< the cells set in blind_
  std::vector<int> stack_;
  std::vector<std::pair<int, int>> flood_runs_;
  std::vector<std::uint8_t> seed_row_;
  std::vector<std::uint8_t> known_row_;  ///< scan's scratch: one row's known flags
  std::vector<std::uint8_t> visited_;
  std::vector<std::uint8_t> wide_blind_;  ///< the blind cells that hold the change square
                                          ///< (all 0 between frames)
  std::vector<std::uint8_t> scratch_;
};

/// Per change cluster: its summary, the decision's facts, stillness (kept between frames), M_h.
class RegionStage {
 public:
  RegionStage(const MonitorSetup& setup, const geometry::WorkspaceGrid& grid);
  /// Summaries and facts of this frame's clusters (FrameResult::clusters, FrameFacts::regions).
  void assess(double t, const ChangeClusters& clusters, const std::vector<std::uint8_t>& changed,
              const HeightRaster& current, const BackgroundModel& model, const RobotStage& robot,
              const SceneStage& scene, const std::vector<std::uint8_t>& is_press, FrameResult& r,
              FrameFacts& facts);
  /// The confirmable regions' known cells, one request per region.
  std::vector<ConfirmRequest> confirmRequests(const Judgement& j, const ChangeClusters& clusters,
                                              const HeightRaster& current) const;
  const std::vector<std::uint8_t>& humanChanges() const { return human_changes_; }

 private:
  void summarise(const ChangeClusters& clusters, const HeightRaster& current,
                 const BackgroundModel& model, const RobotStage& robot, const SceneStage& scene,
                 FrameResult& r);
  void resetStillness(const ChangeClusters& clusters, const std::vector<std::uint8_t>& changed,
                      const HeightRaster& current);
  void updateStillness(double t, const ChangeClusters& clusters, const HeightRaster& current,
                       const geometry::Zones& zones, FrameResult& r);
  bool interior(const ChangeClusters& clusters, int cell, int label) const;
  /// FrameFacts::regions[k].object_like for every cluster.
  void markObjectLike(const ChangeClusters& clusters, const BackgroundModel& model,
                      const FrameResult& r, FrameFacts& facts);
  bool nearAny(const ChangeClusters& clusters, int k, const std::vector<std::uint8_t>& marks) const;

  const MonitorSetup& setup_;
  geometry::WorkspaceGrid grid_;
  std::vector<float> still_ref_;
  std::vector<double> still_since_;
  std::vector<int> still_cells_;  ///< the cells whose still_since_ is not NaN
  /// Per cell with a running clock, the frames in a row it showed the background.
  std::vector<std::uint8_t> background_run_;
  static constexpr int kBackgroundFrames = 3;
  std::vector<std::uint8_t> human_changes_;
  std::vector<int> human_cells_;
  std::vector<std::uint8_t> unfit_;  ///< scratch: cells of clusters that are no object
};

/// The background: learning at start-up, the check of a loaded one, and accepted changes.
class ModelStage {
 public:
  ModelStage(const MonitorSetup& setup, const geometry::WorkspaceGrid& grid,
             std::optional<BackgroundModel> loaded);
  bool ready() const { return model_.has_value(); }
  const BackgroundModel& model() const { return *model_; }
  /// Adds a learning frame; builds the model once enough still, stable frames are in. Returns
  /// the cells the resting arm hid (a footprint to add) when the model was built, else empty.
  std::optional<geometry::Mask> learn(const HeightRaster& current, bool robot_moved,
                                      std::uint64_t frame, double t,
                                      const SafetyStateMachine& machine, FrameResult& r);
  /// A loaded background must match the first evaluated frame: true (once) when it does not.
  bool loadedMismatch(const ChangeClusters& clusters, const RobotStage& robot, std::string& detail);
  /// Writes heights into the model's columns and the cameras' shadow tests.
  void accept(const std::vector<int>& cells, const std::vector<float>& heights,
              CameraStage& cameras);

 private:
  const MonitorSetup& setup_;
  geometry::WorkspaceGrid grid_;
  BackgroundBuilder builder_;
  std::optional<BackgroundModel> model_;
  bool loaded_unchecked_ = false;
  std::string waiting_;  ///< why learning waits ("" = it does not), announced once
  std::vector<float> rendered_;
};

}  // namespace cellguard::perception
