#pragma once

// Pure conversions between ROS 1 messages and cellguard's types (no node, no threads), through
// the ones ROS 2 shares (app/ros_common/ros_convert.hpp).

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>

#include <string>
#include <vector>

#include "geometry/camera_config.hpp"
#include "perception/depth_frame.hpp"
#include "perception/robot_state.hpp"

namespace cellguard::ros1 {

/// Converts a REP 118 depth image into `frame` (width, height, depth_mm only): "16UC1" in
/// millimetres as is, "32FC1" in metres rounded to mm; NaN, inf, <= 0 and depths beyond
/// 65.535 m become 0 (no measurement). Returns "" on success, else why the image was refused:
/// another encoding, a size other than `width` x `height`, or a step/data size that does not fit.
std::string convertDepth(const sensor_msgs::Image& image, int width, int height,
                         perception::DepthFrame& frame);

/// "" when the camera_info matches the cell's camera: the same size, fx and fy within 0.5 %,
/// cx and cy within 2 px. Else a message naming the differences.
std::string checkCameraInfo(const sensor_msgs::CameraInfo& info, const geometry::Intrinsics& cell);

/// The joint positions in `names` order into `state.q` (valid = true). Returns "" on success,
/// else which names are missing (or that positions and names differ in length).
std::string mapJoints(const sensor_msgs::JointState& message, const std::vector<std::string>& names,
                      perception::RobotState& state);

/// The camera_info topic beside an image topic: the last path element replaced
/// ("/kinect2/sd/image_depth_rect" -> "/kinect2/sd/camera_info").
std::string cameraInfoTopic(const std::string& image_topic);

}  // namespace cellguard::ros1
