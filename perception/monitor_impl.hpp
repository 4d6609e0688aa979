#pragma once

// Private to perception/: the monitor's stages and its memory between frames, shared by
// monitor.cpp (the per-frame path) and monitor_decide.cpp (step 7, the decision).

#include <string>
#include <vector>

#include "geometry/camera.hpp"
#include "perception/buttons.hpp"
#include "perception/camera_stage.hpp"
#include "perception/decision.hpp"
#include "perception/monitor.hpp"
#include "perception/monitor_stages.hpp"
#include "perception/separation.hpp"

namespace cellguard::perception {

struct Monitor::Impl {
  Impl(const MonitorSetup& setup, std::optional<BackgroundModel> background);

  // The per-frame path (monitor.cpp).
  FrameResult process(const DepthFrame* const* frames, std::size_t n, const RobotState& reading);
  bool admit(const DepthFrame* const* frames, std::size_t n, const RobotState& reading,
             FrameFacts& facts, FrameResult& r);
  void learn(FrameResult& r);
  void absorbRobotsDoing(FrameResult& r);
  void settleFootprints(double t);  // part of absorbRobotsDoing: the rest footprint
  void measureDistance(FrameResult& r);

  // Step 7 (monitor_decide.cpp).
  void gatherFacts(double t, FrameFacts& facts, std::string& detail, FrameResult& r);
  void decide(FrameFacts& facts, std::string detail, FrameResult& r);
  void decideUnevaluated(const FrameFacts& facts, FrameResult& r);
  void applyCommand(const Command& c, double t, std::vector<Event>& events);

  const MonitorSetup setup;  // first: the stages keep a reference to it
  geometry::WorkspaceGrid grid;
  CameraStage cameras;
  SelfFilter self_filter;
  ButtonPanel panel;
  SafetyStateMachine machine;
  RobotStage robot;
  ChangeStage changes;
  SceneStage scene;
  RegionStage regions;
  ModelStage model;
  HeightRaster current;

  /// What the latest frames left for the commands that come between frames.
  struct Memory {
    bool announced = false;
    std::uint64_t last_frame = 0;
    double last_time = 0.0;
    bool evaluated = false;  ///< the latest frame was evaluated
    Judgement judgement;     ///< of the latest evaluated frame
    std::vector<ConfirmRequest> requests;
  } memory;

  /// zones.mode speed_separation: the pair's constant terms (distance and speed set per frame).
  std::optional<SpeedSeparationInput> ssm;
  /// This frame's human–robot pair (nullopt: fixed zones, or no change to measure from).
  std::optional<SpeedSeparationInput> ssmPair(const FrameResult& r) const;
  double speedFraction(const FrameResult& r) const;

  std::vector<std::uint8_t> is_press;
  std::vector<std::string> pending_presses;  ///< this frame's button presses, for the log
  std::vector<Command> pending_commands;     ///< this frame's button commands, after the verdict
  std::vector<int> accept_cells;
  std::vector<float> accept_heights;
  std::vector<std::uint8_t> in_cluster;  // per cell, scratch of settleFootprints: 0 between calls
  // Per waiting footprint cell seen outside a cluster: since when [s] (-1 = not) and at what
  // height [m] it has read the same, for settleFootprints.
  std::vector<double> uncovered_since;
  std::vector<float> uncovered_height;
  std::vector<Eigen::Vector3d> cluster_points;
};

}  // namespace cellguard::perception
