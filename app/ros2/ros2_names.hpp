#pragma once

// ROS 2's names on DDS (ros2/design, "Topic and Service name mapping to DDS"): pure functions.

#include <string>

namespace cellguard::ros2 {

/// The DDS topic of a ROS 2 topic: "/ns/name" -> "rt/ns/name" (a relative "name" is taken as
/// "/name"). Throws std::invalid_argument for an empty name or one with "//" or a trailing "/".
std::string ddsTopic(const std::string& ros_topic);

/// "~/name" of a node called `node_name` ("cellguard" or "/cellguard"): "/cellguard/name".
std::string privateTopic(const std::string& node_name, const std::string& name);

/// The camera_info topic beside an image topic: the last path element replaced
/// ("/camera/depth/image_raw" -> "/camera/depth/camera_info").
std::string cameraInfoTopic(const std::string& image_topic);

/// The DDS domain: ROS_DOMAIN_ID when set and not empty (0..232), else 0. Throws
/// std::invalid_argument for anything else.
int domainId();

}  // namespace cellguard::ros2
