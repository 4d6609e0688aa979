#include "app/ros2/ros2_convert.hpp"

#include "app/ros_common/ros_convert.hpp"

namespace cellguard::ros2 {
namespace {

std::string text(const char* s) { return s == nullptr ? std::string() : std::string(s); }

}  // namespace

std::string convertDepth(const Image& image, int width, int height, perception::DepthFrame& frame) {
  rosmsg::ImageView view;
  view.encoding = text(image.encoding);
  view.width = image.width;
  view.height = image.height;
  view.step = image.step;
  view.big_endian = image.is_bigendian != 0;
  view.data = image.data._buffer;
  view.size = image.data._length;
  return rosmsg::convertDepth(view, width, height, frame);
}

std::string checkCameraInfo(const CameraInfo& info, const geometry::Intrinsics& cell) {
  return rosmsg::checkCameraInfo(
      {info.width, info.height, info.k[0], info.k[4], info.k[2], info.k[5]}, cell);
}

std::string mapJoints(const JointState& message, const std::vector<std::string>& names,
                      perception::RobotState& state) {
  std::vector<std::string> message_names;
  message_names.reserve(message.name._length);
  for (std::uint32_t k = 0; k < message.name._length; ++k) {
    message_names.push_back(text(message.name._buffer[k]));
  }
  const double* p = message.position._buffer;
  const std::vector<double> positions(p, p + (p ? message.position._length : 0));
  return rosmsg::mapJoints(message_names, positions, names, state);
}

std::vector<std::int8_t> zoneCells(const geometry::Zones& zones, const geometry::GridConfig& grid) {
  return rosmsg::zoneCells(zones, grid);
}

OccupancyGrid gridMessage(std::vector<std::int8_t>& cells, const geometry::GridConfig& grid,
                          std::int64_t stamp_ns) {
  OccupancyGrid m{};
  m.header.stamp.sec = static_cast<std::int32_t>(stamp_ns / 1000000000);
  m.header.stamp.nanosec = static_cast<std::uint32_t>(stamp_ns % 1000000000);
  m.header.frame_id = const_cast<char*>("base");  // DDS only reads it
  m.info.map_load_time = m.header.stamp;
  m.info.resolution = static_cast<float>(grid.cell_size);
  m.info.width = static_cast<std::uint32_t>(grid.width);
  m.info.height = static_cast<std::uint32_t>(grid.height);
  m.info.origin.position.x = grid.origin_x;
  m.info.origin.position.y = grid.origin_y;
  m.info.origin.orientation.w = 1.0;
  m.data._buffer = cells.data();
  m.data._length = m.data._maximum = static_cast<std::uint32_t>(cells.size());
  m.data._release = false;
  return m;
}

}  // namespace cellguard::ros2
