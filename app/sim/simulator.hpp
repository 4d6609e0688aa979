#pragma once

#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "app/sim/depth_noise.hpp"
#include "app/sim/ir_image.hpp"
#include "app/sim/person_script.hpp"
#include "app/sim/renderer.hpp"
#include "app/sim/robot_meshes.hpp"
#include "app/sim/robot_motion.hpp"
#include "app/sim/safety_chain.hpp"
#include "app/sim/scene.hpp"
#include "app/sim/truth.hpp"
#include "config/scenario.hpp"
#include "perception/depth_frame.hpp"
#include "perception/robot_state.hpp"

namespace cellguard::sim {

/// The monitor's decision for the next frame period.
struct RobotCommand {
  bool may_move = true;  ///< false: the robot must decelerate and stay stopped
};

/// What the sensors deliver for one frame, and the truth behind it.
///
/// Every camera of the cell is rendered at the same instant (camera 0's frame times). A camera
/// that delivered nothing for this frame (a dropped_frames fault on it) keeps its slot: its
/// DepthFrame has index, timestamp, camera, width and height set and an empty depth_mm.
struct SimFrame {
  /// False when a dropped_frames fault swallowed this frame on every camera: every frame
  /// (depth and more_cameras) is then empty. A fault on some cameras only leaves this true.
  bool delivered = true;
  /// Camera 0's frame (depth.camera = 0); empty depth_mm when camera 0 delivered nothing.
  perception::DepthFrame depth;
  /// The frames of cameras 1..N-1 in the cell's order (.camera = its index, the same index and
  /// timestamp as `depth`); empty for a one-camera cell.
  std::vector<perception::DepthFrame> more_cameras;
  /// The calibrated camera's amplitude (IR) image beside its depth, the same pixels
  /// (row-major); empty unless the scenario has a calibration section (or that camera delivered
  /// nothing).
  std::vector<std::uint16_t> ir;
  /// Whose image `ir` is: the calibrated camera (config::calibratedCamera), an index into the
  /// cell's cameras.
  int ir_camera = 0;
  /// Joint readings that arrived since the previous frame, in time order, at their own rate.
  std::vector<perception::RobotState> joint_readings;
  /// The latest joint reading at the frame's time (stale or invalid under joint faults).
  perception::RobotState robot_state;
  FrameTruth truth;
};

/// Moves every camera's frame out of `frame` as one vector in camera order (depth, then
/// more_cameras): the set a multi-camera monitor takes. `frame.depth` and `frame.more_cameras`
/// are left empty.
std::vector<perception::DepthFrame> takeFrames(SimFrame& frame);

/// Knobs that are not part of a scenario file.
struct SimOptions {
  DepthNoiseConfig noise;
  PersonBody body;
  double substep = 0.002;  ///< physics step of robot and person [s]
  /// False: truth and joint readings only, no depth image of any camera (fast scripted-event
  /// checks); person_visible_cells is then 0.
  bool render = true;
  /// Empty: the arm is drawn as the monitor's capsules (geometry::RobotModel::bodyAt), which
  /// needs nothing outside the project. Otherwise a folder with UR's collision meshes
  /// (RobotMeshes: base.stl ... wrist3.stl, directly or in collision/), e.g.
  /// ../shared/data/ur5_description/meshes: the arm is drawn from them; gripper, carried object
  /// and all truth stay as with capsules (the truth uses the capsule model, as the monitor does).
  std::filesystem::path robot_meshes;
};

/// The workcell simulator: steps a scenario frame by frame at the first camera's rate, rendering
/// every camera of the cell from its own pose with its own noise stream (camera 0's stream is
/// seeded with the scenario seed, so its frames do not depend on the other cameras), which
/// costs one render per camera and frame. Closed loop: the caller passes the monitor's command each
/// step; open loop: pass the default command.
///
/// The safety chain is modelled (docs/simulator.md, "The safety chain"): the command passed to
/// step() is the decision made on the frame the previous step() returned (captured at t); it
/// reaches the robot at t + camera_latency + processing + link_latency of the cell's
/// perception::SeparationConfig (chainTiming()), and a stop then brings the robot to standstill
/// over its stopping time, not at once. The command passed to the first step() holds until the
/// first decision arrives.
class Simulator {
 public:
  /// Resolves the scenario (tool waypoints by inverse kinematics, segment timing, meshes).
  /// Throws config::ConfigError naming the scenario file and key when a waypoint is out of
  /// reach or too fast for the arm, std::runtime_error naming the file when a scene or robot
  /// mesh cannot be read, and std::invalid_argument when robot_meshes is set for an arm without
  /// mesh placements (all but the UR5).
  explicit Simulator(const config::ScenarioConfig& scenario, const SimOptions& options = {});
  ~Simulator();

  /// Renders the next frame (frame 0 at t = 0), after advancing the world to its time under
  /// the command given (which applies over the period since the previous frame).
  SimFrame step(const RobotCommand& command = {});

  /// From now on the arm is drawn at `q` [rad] (the latest pose a real controller reported)
  /// instead of following the scenario's robot script; the script, its gripper events and the
  /// command passed to step() no longer move it.
  void followRobot(const geometry::JointVector& q) { external_q_ = q; }

  /// Off: the following steps render no image (truth and joint readings only, as
  /// SimOptions::render false) until it is turned on again; for tools that need a few frames.
  void setRendering(bool on) { options_.render = on; }

  /// Number of frames in the scenario's duration.
  std::uint64_t frameCount() const { return frame_count_; }
  bool done() const { return next_frame_ >= frame_count_; }
  double framePeriod() const { return 1.0 / camera_config_.rate_hz; }

  const config::ScenarioConfig& scenario() const { return scenario_; }
  const geometry::WorkspaceGrid& grid() const { return grid_; }
  /// Camera 0 as calibrated (what the monitor is told), not a bumped one.
  const geometry::PinholeCamera& camera() const { return camera(0); }
  /// Camera k (an index into the cell's cameras) as calibrated. Throws std::out_of_range for a
  /// camera the cell does not have.
  const geometry::PinholeCamera& camera(int k) const { return *view(k).camera; }
  /// Number of cameras rendered: the cell's cameras.
  int cameraCount() const { return static_cast<int>(views_.size()); }
  /// The calibrated camera (irCamera()) as its frames are rendered: camera(irCamera()) unless a
  /// calibration scenario moves it (config::trueCamera), the truth a calibration must recover.
  const geometry::PinholeCamera& renderCamera() const {
    return true_camera_ ? *true_camera_ : camera(ir_camera_);
  }
  /// The camera a calibration scenario calibrates (config::calibratedCamera): whose frames come
  /// from renderCamera() and carry SimFrame::ir. 0 without a calibration section.
  int irCamera() const { return ir_camera_; }
  /// A calibration scenario's projector (config::trueProjector): what it is shown lights the
  /// following frames' IR images. Null when the scenario has none.
  ProjectorLight* projector() { return projector_.get(); }
  /// A calibration scenario's printed board where it was in the last step; none otherwise.
  const std::optional<PrintedBoard>& board() const { return board_; }
  const geometry::RobotModel& robotModel() const { return model_; }
  /// The safety chain's timing in effect (stop_time: the scenario's robot.stop_time when set).
  const ChainTiming& chain() const { return chain_; }
  const RobotMotion& robot() const { return *motion_; }
  const Person* person() const;
  /// The scene and camera 0's exact render of the last step.
  const Scene& lastScene() const { return scene_; }
  const RenderImage& lastRender() const { return lastRender(0); }
  /// Camera k's exact render of the last step (empty before the first rendered step).
  const RenderImage& lastRender(int k) const { return view(k).render; }
  const std::vector<MovableObject>& objects() const { return objects_; }
  /// The signals the scripts raise and wait for; a driver may raise its own (the study's
  /// operator model releases the robot's `wait` waypoints this way).
  SignalBoard& signals() { return signals_; }
  const SignalBoard& signals() const { return signals_; }
  /// The person's script (null without a person): a driver may append actions as it goes.
  PersonScript* personScript() { return person_.get(); }
  /// Simulation time of the last step [s].
  double time() const { return time_; }

 private:
  struct Sample {
    double t;
    geometry::JointVector q;
    std::string carried;
  };
  void buildStaticScene();
  void initObjects();
  void advanceWorld(double t_end, SimFrame& frame);
  void handleGripper();
  void emitReadings(double t_from, double t_to, SimFrame& frame);
  Sample sampleAt(double t) const;
  void buildScene(std::vector<bool>& person_ids);
  /// Places a calibration scenario's board for the current time and adds it to the scene.
  void placeBoard();
  /// One camera's view: its cameras, renderer, noise stream and last frames.
  struct CameraView {
    geometry::CameraConfig config;
    std::unique_ptr<geometry::PinholeCamera> camera;  ///< as calibrated
    std::unique_ptr<Renderer> renderer;               ///< from camera, or camera 0's true camera
    std::unique_ptr<geometry::PinholeCamera> bumped_camera;  ///< made at the first bump
    std::unique_ptr<Renderer> bumped_renderer;
    std::unique_ptr<DepthNoise> noise;
    std::mt19937_64 rng;
    RenderImage render;
    std::vector<std::uint16_t> last_delivered;
  };
  const CameraView& view(int k) const { return views_.at(static_cast<size_t>(k)); }
  /// Renders camera k into `out` (its depth; empty when dropped) at frame time t.
  void renderView(int k, double t, perception::DepthFrame& out);
  /// Camera k's renderer at time t: its bumped one while a camera_bump fault hits it.
  const Renderer& rendererAt(int k, double t);
  void renderDepth(double t, SimFrame& frame);
  void computeTruth(const std::vector<bool>& person_ids, SimFrame& frame) const;
  /// The camera whose view camera k's render is (bumped or as calibrated), for the truth.
  const geometry::PinholeCamera& seenFrom(int k) const;
  std::string activeFaults(double t) const;
  /// Any fault of `type` active at t (on any camera for camera faults).
  bool faultActive(const std::string& type, double t) const;
  /// A fault of `type` active at t that hits camera k (its `camera` key is empty or k's name).
  bool faultActive(const std::string& type, double t, int k) const;
  bool hits(const config::FaultConfig& f, int k) const;
  const geometry::ObjectConfig* cellObject(const std::string& name) const;

  config::ScenarioConfig scenario_;
  SimOptions options_;
  geometry::CameraConfig camera_config_;  // camera 0: the frame rate
  std::vector<CameraView> views_;         // one per camera of the cell, in its order
  std::unique_ptr<geometry::PinholeCamera> true_camera_;  // calibration scenarios only
  int ir_camera_ = 0;  // the calibrated camera: rendered from true_camera_, with an IR image
  geometry::WorkspaceGrid grid_;
  geometry::RobotModel model_;
  ChainTiming chain_;
  CommandPipe commands_{0.0, true};
  SignalBoard signals_;
  std::unique_ptr<RobotMotion> motion_;
  std::unique_ptr<PersonScript> person_;
  std::unique_ptr<RobotMeshes> robot_meshes_;  ///< null: capsules
  int capability_cells_ = 25;
  std::uint64_t frame_count_ = 0;
  std::uint64_t next_frame_ = 0;
  double time_ = 0.0;
  std::uint64_t reading_count_ = 0;
  std::deque<Sample> history_;
  std::optional<geometry::JointVector> external_q_;
  perception::RobotState last_reading_;
  std::vector<MovableObject> objects_;
  Scene static_scene_;
  Scene scene_;
  std::optional<PrintedBoard> board_;
  std::unique_ptr<ProjectorLight> projector_;
  IrConfig ir_;
  std::mt19937 ir_rng_;  // its own stream: the depth noise stays as without an IR image
};

}  // namespace cellguard::sim
