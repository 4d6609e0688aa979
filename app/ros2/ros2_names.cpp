#include "app/ros2/ros2_names.hpp"

#include <cstdlib>
#include <stdexcept>

#include "app/ros_common/ros_convert.hpp"

namespace cellguard::ros2 {

std::string ddsTopic(const std::string& ros_topic) {
  const std::string absolute =
      !ros_topic.empty() && ros_topic[0] == '/' ? ros_topic : "/" + ros_topic;
  if (absolute.size() < 2 || absolute.find("//") != std::string::npos || absolute.back() == '/') {
    throw std::invalid_argument("'" + ros_topic + "' is not a ROS 2 topic name");
  }
  return "rt" + absolute;
}

std::string privateTopic(const std::string& node_name, const std::string& name) {
  const std::string node = !node_name.empty() && node_name[0] == '/' ? node_name : "/" + node_name;
  return node + "/" + name;
}

std::string cameraInfoTopic(const std::string& image_topic) {
  return rosmsg::cameraInfoTopic(image_topic);
}

int domainId() {
  const char* text = std::getenv("ROS_DOMAIN_ID");
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  const long id = std::strtol(text, &end, 10);
  // 232 is the largest id whose RTPS ports (7400 + 250 * id + ...) fit in 16 bits.
  if (*end != '\0' || id < 0 || id > 232) {
    throw std::invalid_argument(std::string("ROS_DOMAIN_ID '") + text + "': expected 0..232");
  }
  return static_cast<int>(id);
}

}  // namespace cellguard::ros2
