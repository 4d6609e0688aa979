#pragma once

#include <memory>
#include <string>

#include "app/live/live_io.hpp"
#include "config/live_config.hpp"
#include "geometry/camera_config.hpp"

namespace cellguard::ros1 {

/// A depth camera and the robot's joints from ROS 1 topics (roscpp, one node per process: see
/// Ros1Node; master from ROS_MASTER_URI).
///
/// Subscribes to
/// - `depth_topic`, sensor_msgs/Image per REP 118: 16UC1 [mm] or 32FC1 [m] (converted to uint16
///   mm; NaN, inf and <= 0 become 0). A frame of another encoding or of a size other than the
///   camera's intrinsics is dropped, and health().detail says why;
/// - the camera_info beside it (the last path element replaced by "camera_info"): a size or K
///   that differs from the cell's camera is reported in health().detail and logged once, frames
///   still pass (the size check above guards the monitor);
/// - `live.ros1.joint_topic`, sensor_msgs/JointState, mapped by name in `live.ros1.joint_names`
///   order; a reading that lacks a name is dropped and detail names the joints.
///
/// Timestamps: frames and joint readings carry their arrival time on the monitor clock, not the
/// message header's stamp (the sender's clock is not cellguard's). next() waits on a condition
/// variable until the deadline; the newest 4 frames are queued, older ones dropped; joint
/// readings that arrived are appended to `joints` on every call. While the master does not
/// answer next() returns kDisconnected at its deadline; when the master is back the subscriptions
/// are made again. next() and health() never throw; call them from one thread.
std::unique_ptr<live::FrameSource> makeRos1Source(const std::string& depth_topic,
                                                  const geometry::CameraConfig& camera,
                                                  const config::LiveConfig& live,
                                                  const live::MonitorClock& clock);

}  // namespace cellguard::ros1
