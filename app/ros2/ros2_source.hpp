#pragma once

#include <memory>
#include <string>

#include "app/live/live_io.hpp"
#include "config/live_config.hpp"
#include "geometry/camera_config.hpp"

namespace cellguard::ros2 {

/// A depth camera and the robot's joints from ROS 2 topics over DDS (Cyclone DDS, no rclcpp; the
/// process's participant: see Participant, domain from ROS_DOMAIN_ID).
///
/// Reads, all best effort and volatile (they match reliable and best-effort publishers alike):
/// - `depth_topic`, sensor_msgs/msg/Image per REP 118: 16UC1 [mm] or 32FC1 [m] (converted to
///   uint16 mm; NaN, inf and <= 0 become 0), keep last 4. A frame of another encoding or of a
///   size other than the camera's intrinsics is dropped, and health().detail says why;
/// - sensor_msgs/msg/CameraInfo beside it (the last path element replaced by "camera_info"): a
///   size or K that differs from the cell's camera is reported in health().detail, frames still
///   pass (the size check above guards the monitor);
/// - `live.ros2.joint_topic`, sensor_msgs/msg/JointState, mapped by name in
///   `live.ros2.joint_names` order; a reading that lacks a name is dropped and detail names it.
///
/// Timestamps: frames and joint readings carry their arrival time on the monitor clock, not the
/// header stamp (the sender's clock is not cellguard's). Messages are taken on Cyclone's receive
/// thread; next() waits on a condition variable until the deadline; the newest 4 frames are
/// queued, older ones dropped; joint readings that arrived are appended to `joints` on every
/// call. next() returns kDisconnected while the depth topic, after it had a publisher, has none
/// (the camera driver is gone), kTimeout when nothing came in time otherwise; the loop's
/// watchdog halts on stale frames and joints. Throws at construction (a bad topic name, a DDS
/// participant that cannot be created); next() and health() never throw; call them from one
/// thread.
std::unique_ptr<live::FrameSource> makeRos2Source(const std::string& depth_topic,
                                                  const geometry::CameraConfig& camera,
                                                  const config::LiveConfig& live,
                                                  const live::MonitorClock& clock);

}  // namespace cellguard::ros2
