#pragma once

// The benchmark's frames: realistic simulator frames (app/sim, Kinect V2 noise model) rendered
// once at start-up, so that every pipeline times the same depth images in the same run.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "perception/depth_frame.hpp"
#include "perception/monitor.hpp"
#include "perception/monitor_config.hpp"
#include "perception/robot_state.hpp"

namespace cellguard::bench {

/// One frame as the sensors deliver it, with what the simulator knows about it.
struct BenchFrame {
  perception::DepthFrame depth;  ///< index and timestamp are set by stamp()
  /// A set of several cameras: the other cameras' frames of the same moment (stamp() sets
  /// their index and timestamp too); empty otherwise.
  std::vector<perception::DepthFrame> more;
  perception::RobotState robot;   ///< the latest joint reading; its timestamp is set by stamp()
  double joint_age = 0.0;         ///< how much older the joint reading is than the frame [s]
  double scenario_time = 0.0;     ///< the frame's time in its scenario [s]
  bool person_in_danger = false;  ///< simulator truth (docs/simulator.md)
};

/// A named set of frames of one scenario, with the empty-cell frames a monitor learns from.
struct FrameSet {
  std::string name;         ///< reach, empty, changed (scaled sets: reach@1/4 ...)
  std::string description;  ///< one line, for the report
  perception::MonitorSetup setup;
  std::vector<BenchFrame> background;  ///< nobody in the cell, the robot at rest
  std::vector<BenchFrame> frames;      ///< the frames that are timed
};

/// Everything the benchmarks run on, rendered on first use.
struct BenchData {
  std::vector<FrameSet> sets;    ///< reach, empty, changed at 512x424
  std::vector<FrameSet> scaled;  ///< reach at 1/4 and 1/2 of the resolution per axis
  /// Frames of the two-camera engine cell's scenario (behind_the_arm_2cam.yaml): a hand under
  /// the raised arm; BenchFrame::more holds the second camera's frames ("reach_2cam").
  FrameSet two_cameras;
  double render_seconds = 0.0;
};
const BenchData& benchData();
const FrameSet& frameSet(const std::string& name);  ///< from sets or scaled; throws if unknown

/// Gives a frame the index i of a gap-free 30 Hz sequence (timestamps i / rate), keeping the
/// joint reading's age. Monitors see frames in the order they are stamped.
void stamp(BenchFrame& frame, std::uint64_t i, double rate_hz);

/// The frame (and the other cameras' frames) as the monitor takes them.
perception::FrameSet frameSetOf(const BenchFrame& frame);

/// A monitor that has learnt its background from the set's empty-cell frames (stamped 0 ..
/// n-1; every camera's for a set of several); `next` is the index to stamp the next frame with.
std::unique_ptr<perception::Monitor> learnedMonitor(const FrameSet& set, std::uint64_t& next);

/// The per-frame decision the baselines must reproduce: this frame alone keeps the robot stopped
/// (any HALT condition, or a still region in Z_d waiting for CONFIRM).
bool stops(const perception::FrameResult& r);
std::string reasons(const perception::FrameResult& r);

/// cellguard's decision on each frame of a set: a monitor learns from the set's background and
/// then processes its frames once, in order (computed once per set).
struct Reference {
  bool stop = true;
  std::string reasons;  ///< e.g. "intrusion+unseen_intrusion", "none"
};
const std::vector<Reference>& referenceDecisions(const FrameSet& set);

}  // namespace cellguard::bench
