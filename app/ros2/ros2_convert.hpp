#pragma once

// Pure conversions between ROS 2 messages (the C types idlc generates from idl/) and cellguard's
// types: no DDS entities, no threads.

#include <string>
#include <vector>

#include "geometry/camera_config.hpp"
#include "geometry/grid_config.hpp"
#include "geometry/zones.hpp"
#include "nav_msgs/msg/OccupancyGrid.h"
#include "perception/depth_frame.hpp"
#include "perception/robot_state.hpp"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"
#include "sensor_msgs/msg/JointState.h"

namespace cellguard::ros2 {

using Image = sensor_msgs_msg_dds__Image_;
using CameraInfo = sensor_msgs_msg_dds__CameraInfo_;
using JointState = sensor_msgs_msg_dds__JointState_;
using OccupancyGrid = nav_msgs_msg_dds__OccupancyGrid_;

/// Converts a REP 118 depth image into `frame` (width, height, depth_mm only): "16UC1" in
/// millimetres as is, "32FC1" in metres rounded to mm; NaN, inf, <= 0 and depths beyond
/// 65.535 m become 0 (no measurement). Returns "" on success, else why the image was refused:
/// another encoding, a size other than `width` x `height`, or a step/data size that does not fit.
std::string convertDepth(const Image& image, int width, int height, perception::DepthFrame& frame);

/// "" when the camera_info matches the cell's camera: the same size, fx and fy within 0.5 %,
/// cx and cy within 2 px. Else a message naming the differences.
std::string checkCameraInfo(const CameraInfo& info, const geometry::Intrinsics& cell);

/// The joint positions in `names` order into `state.q` (valid = true). Returns "" on success,
/// else which names are missing (or that positions and names differ in length).
std::string mapJoints(const JointState& message, const std::vector<std::string>& names,
                      perception::RobotState& state);

/// The zones as occupancy values on `grid`, row-major from the grid's min corner: 100 danger,
/// 50 robot zone, 0 free. Empty when the zones' size is not the grid's.
std::vector<std::int8_t> zoneCells(const geometry::Zones& zones, const geometry::GridConfig& grid);

/// An OccupancyGrid message over `cells` (which must outlive it): frame_id "base", the grid's
/// resolution and origin, stamped `stamp_ns` [ns since the Unix epoch].
OccupancyGrid gridMessage(std::vector<std::int8_t>& cells, const geometry::GridConfig& grid,
                          std::int64_t stamp_ns);

}  // namespace cellguard::ros2
