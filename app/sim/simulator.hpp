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
struct SimFrame {
  /// False when a dropped_frames fault swallowed this frame: `depth` is then empty.
  bool delivered = true;
  perception::DepthFrame depth;
  /// The amplitude (IR) image beside the depth, the same pixels (row-major); empty unless the
  /// scenario has a calibration section (or a dropped frame).
  std::vector<std::uint16_t> ir;
  /// Joint readings that arrived since the previous frame, in time order, at their own rate.
  std::vector<perception::RobotState> joint_readings;
  /// The latest joint reading at the frame's time (stale or invalid under joint faults).
  perception::RobotState robot_state;
  FrameTruth truth;
};

/// Knobs that are not part of a scenario file.
struct SimOptions {
  DepthNoiseConfig noise;
  PersonBody body;
  double substep = 0.002;  ///< physics step of robot and person [s]
  /// False: truth and joint readings only, no depth image (fast scripted-event checks);
  /// person_visible_cells is then 0.
  bool render = true;
  /// Empty: the arm is drawn as the monitor's capsules (geometry::RobotModel::bodyAt), which
  /// needs nothing outside the project. Otherwise a folder with UR's collision meshes
  /// (RobotMeshes: base.stl ... wrist3.stl, directly or in collision/), e.g.
  /// ../shared/data/ur5_description/meshes: the arm is drawn from them; gripper, carried object
  /// and all truth stay as with capsules (the truth uses the capsule model, as the monitor does).
  std::filesystem::path robot_meshes;
};

/// The workcell simulator: steps a scenario frame by frame at the camera's rate, rendering the
/// first camera of the cell. Closed loop: the caller passes the monitor's command each step;
/// open loop: pass the default command.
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
  /// The calibrated camera (what the monitor is told), not a bumped one.
  const geometry::PinholeCamera& camera() const { return *camera_; }
  /// The camera the frames are rendered from: camera() unless a calibration scenario moves it
  /// (config::trueCamera), the truth a calibration must recover.
  const geometry::PinholeCamera& renderCamera() const {
    return true_camera_ ? *true_camera_ : *camera_;
  }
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
  /// The scene and exact render of the last step.
  const Scene& lastScene() const { return scene_; }
  const RenderImage& lastRender() const { return render_; }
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
  void renderDepth(double t, SimFrame& frame);
  void computeTruth(const std::vector<bool>& person_ids, SimFrame& frame) const;
  std::string activeFaults(double t) const;
  bool faultActive(const std::string& type, double t) const;
  const geometry::ObjectConfig* cellObject(const std::string& name) const;

  config::ScenarioConfig scenario_;
  SimOptions options_;
  geometry::CameraConfig camera_config_;
  std::unique_ptr<geometry::PinholeCamera> camera_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<geometry::PinholeCamera> true_camera_;  // calibration scenarios only
  std::unique_ptr<geometry::PinholeCamera> bumped_camera_;
  std::unique_ptr<Renderer> bumped_renderer_;
  geometry::WorkspaceGrid grid_;
  geometry::RobotModel model_;
  ChainTiming chain_;
  CommandPipe commands_{0.0, true};
  SignalBoard signals_;
  std::unique_ptr<RobotMotion> motion_;
  std::unique_ptr<PersonScript> person_;
  std::unique_ptr<RobotMeshes> robot_meshes_;  ///< null: capsules
  DepthNoise noise_;
  std::mt19937_64 rng_;
  int capability_cells_ = 25;
  std::uint64_t frame_count_ = 0;
  std::uint64_t next_frame_ = 0;
  double time_ = 0.0;
  std::uint64_t reading_count_ = 0;
  std::deque<Sample> history_;
  std::optional<geometry::JointVector> external_q_;
  perception::RobotState last_reading_;
  std::vector<std::uint16_t> last_delivered_;
  std::vector<MovableObject> objects_;
  Scene static_scene_;
  Scene scene_;
  RenderImage render_;
  std::optional<PrintedBoard> board_;
  std::unique_ptr<ProjectorLight> projector_;
  IrConfig ir_;
  std::mt19937 ir_rng_;  // its own stream: the depth noise stays as without an IR image
};

}  // namespace cellguard::sim
