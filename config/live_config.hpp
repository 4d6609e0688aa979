#pragma once

#include <string>
#include <vector>

namespace cellguard::config {

/// `live.ur`: the Universal Robots link over RTDE. None of it is a safety-rated output.
struct UrLinkConfig {
  int heartbeat_register = 25;       ///< input_int_register_N written +1 per decision (24..47)
  int halt_register = 24;            ///< input_int_register_N: 0 = may move, else the state code
  int permit_bit = 64;               ///< input_bit_register_N: 1 = may move (64..127)
  bool speed_slider = true;          ///< speed_separation mode: send speed_slider_fraction
  double min_speed_fraction = 0.01;  ///< slider floor while moving (a slider of 0 and back
                                     ///< can protective-stop a UR)
  std::string dashboard = "off";     ///< "off", "pause_on_halt" or "stop_on_halt" (port 29999)
  double frequency = 0.0;            ///< RTDE output rate [Hz]; 0: the controller's maximum
  double link_timeout = 0.1;         ///< [s] no RTDE data for this long: link lost (HALT)
  double connect_timeout = 2.0;      ///< [s] per connection attempt
};

/// `live.modbus`: the Modbus TCP server a PLC polls. None of it is a safety-rated output.
struct ModbusLinkConfig {
  std::string bind = "127.0.0.1";  ///< address to listen on ("0.0.0.0": every interface)
  /// [s] the PLC's heartbeat (holding register 1) unchanged for this long clears the permit;
  /// 0: the PLC sends no heartbeat.
  double peer_timeout = 0.0;
};

/// `live.ros1`: topics for the ros1 source and link.
struct Ros1Config {
  std::string node_name = "cellguard";
  std::string joint_topic = "/joint_states";
  /// The robot's joints in the order of RobotState::q, matched by name in JointState.
  std::vector<std::string> joint_names = {"shoulder_pan_joint", "shoulder_lift_joint",
                                          "elbow_joint",        "wrist_1_joint",
                                          "wrist_2_joint",      "wrist_3_joint"};
};

/// `live.ros2`: names for the ros2 source and link (ROS 2 over DDS; the domain is ROS_DOMAIN_ID).
struct Ros2Config {
  std::string node_name = "cellguard";  ///< the link publishes /<node_name>/state etc.
  std::string joint_topic = "/joint_states";
  /// The robot's joints in the order of RobotState::q, matched by name in JointState.
  std::vector<std::string> joint_names = {"shoulder_pan_joint", "shoulder_lift_joint",
                                          "elbow_joint",        "wrist_1_joint",
                                          "wrist_2_joint",      "wrist_3_joint"};
};

/// `live`: how `cellguard monitor` talks to cameras and controllers.
struct LiveConfig {
  double reconnect_min = 0.5;  ///< [s] first wait before reconnecting a lost camera or link
  double reconnect_max = 5.0;  ///< [s] the wait doubles up to this
  UrLinkConfig ur;
  ModbusLinkConfig modbus;
  Ros1Config ros1;
  Ros2Config ros2;
};

}  // namespace cellguard::config
