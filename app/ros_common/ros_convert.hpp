#pragma once

// The conversions ROS 1 and ROS 2 share, on plain views of the messages' fields: both carry the
// same sensor_msgs/Image, CameraInfo, JointState and nav_msgs/OccupancyGrid contents, only in
// different containers (roscpp's vectors, Cyclone DDS's C sequences).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/camera_config.hpp"
#include "geometry/grid_config.hpp"
#include "geometry/zones.hpp"
#include "perception/depth_frame.hpp"
#include "perception/robot_state.hpp"

namespace cellguard::rosmsg {

/// A sensor_msgs/Image's fields: `data` points at `size` bytes, `step` bytes a row.
struct ImageView {
  std::string encoding;
  std::uint32_t width = 0;   ///< [px]
  std::uint32_t height = 0;  ///< [px]
  std::uint32_t step = 0;    ///< [bytes] per row
  bool big_endian = false;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;  ///< [bytes]
};

/// Converts a REP 118 depth image into `frame` (width, height, depth_mm only): "16UC1" in
/// millimetres as is, "32FC1" in metres rounded to mm; NaN, inf, <= 0 and depths beyond
/// 65.535 m become 0 (no measurement). Returns "" on success, else why the image was refused:
/// another encoding, a size other than `width` x `height`, or a step/data size that does not fit.
std::string convertDepth(const ImageView& image, int width, int height,
                         perception::DepthFrame& frame);

/// A sensor_msgs/CameraInfo's size and the focal lengths and centre of its K [px].
struct CameraInfoView {
  std::uint32_t width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

/// "" when the camera_info matches the cell's camera: the same size, fx and fy within 0.5 %,
/// cx and cy within 2 px. Else a message naming the differences.
std::string checkCameraInfo(const CameraInfoView& info, const geometry::Intrinsics& cell);

/// The positions of the joints in `names` order, from a sensor_msgs/JointState's `name` and
/// `position`, into `state.q` (valid = true). Returns "" on success, else which names are
/// missing (or that positions and names differ in length, or `names` is not one per joint).
std::string mapJoints(const std::vector<std::string>& message_names,
                      const std::vector<double>& positions, const std::vector<std::string>& names,
                      perception::RobotState& state);

/// The camera_info topic beside an image topic: the last path element replaced
/// ("/kinect2/sd/image_depth_rect" -> "/kinect2/sd/camera_info").
std::string cameraInfoTopic(const std::string& image_topic);

/// A depth-topic source's frames are fresh at `now` [s]: the last one (`last_message`, < 0 for
/// none yet) came within the last second.
bool topicFresh(double last_message, double now);
/// What such a source reports as its health detail: the latest messages' problems joined by
/// "; " (the empty ones left out), else whether frames arrive on `topic`.
std::string topicDetail(const std::string& topic, double last_message, double now,
                        const std::vector<std::string>& problems);

/// The zones as nav_msgs/OccupancyGrid data, row-major from the grid's min corner: 100 in Z_d,
/// 50 in Z_r, 0 elsewhere. Empty when the zones are not the grid's size.
std::vector<std::int8_t> zoneCells(const geometry::Zones& zones, const geometry::GridConfig& grid);

}  // namespace cellguard::rosmsg
