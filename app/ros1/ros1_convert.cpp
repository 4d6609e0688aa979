#include "app/ros1/ros1_convert.hpp"

#include "app/ros_common/ros_convert.hpp"

namespace cellguard::ros1 {

std::string convertDepth(const sensor_msgs::Image& image, int width, int height,
                         perception::DepthFrame& frame) {
  rosmsg::ImageView view;
  view.encoding = image.encoding;
  view.width = image.width;
  view.height = image.height;
  view.step = image.step;
  view.big_endian = image.is_bigendian != 0;
  view.data = image.data.data();
  view.size = image.data.size();
  return rosmsg::convertDepth(view, width, height, frame);
}

std::string checkCameraInfo(const sensor_msgs::CameraInfo& info, const geometry::Intrinsics& cell) {
  return rosmsg::checkCameraInfo(
      {info.width, info.height, info.K[0], info.K[4], info.K[2], info.K[5]}, cell);
}

std::string mapJoints(const sensor_msgs::JointState& message, const std::vector<std::string>& names,
                      perception::RobotState& state) {
  return rosmsg::mapJoints(message.name, message.position, names, state);
}

std::string cameraInfoTopic(const std::string& image_topic) {
  return rosmsg::cameraInfoTopic(image_topic);
}

}  // namespace cellguard::ros1
