#pragma once

// Private to config/: the field list of the `live:` section of a cell file (see yaml_io.hpp for
// the describe(visitor, struct) pattern).

#include "config/live_config.hpp"
#include "config/yaml_io.hpp"

namespace cellguard::config {

template <class V>
void describeLive(V& v, LiveConfig& l) {
  v.field("reconnect_min", l.reconnect_min, between(0.01, 60),
          "s, first wait before reconnecting a lost camera or robot link");
  v.field("reconnect_max", l.reconnect_max, between(0.01, 600), "s, the wait doubles up to this");
  v.section("ur", [&](V& s) {
    auto& u = l.ur;
    s.field("halt_register", u.halt_register, betweenInt(24, 47),
            "input_int_register_N: 0 = may move, else 1 + the state code");
    s.field("heartbeat_register", u.heartbeat_register, betweenInt(24, 47),
            "input_int_register_N: +1 per decision (the URScript's rtde_set_watchdog input)");
    s.field("permit_bit", u.permit_bit, betweenInt(64, 127), "input_bit_register_N: 1 = may move");
    s.field("speed_slider", u.speed_slider,
            "speed_separation mode: set the speed slider to the allowed fraction");
    s.field("min_speed_fraction", u.min_speed_fraction, between(0.01, 1),
            "slider floor while the robot may move (UR protective-stops on 0 and back)");
    s.field("dashboard", u.dashboard, oneOf({"off", "pause_on_halt", "stop_on_halt"}),
            "dashboard server (port 29999): pause or stop the program on HALT");
    s.field("frequency", u.frequency, between(0, 500),
            "Hz, RTDE output rate; 0: the controller's maximum (CB3 125, e-Series 500)");
    s.field("link_timeout", u.link_timeout, between(0.01, 10),
            "s, no RTDE data for this long: link lost (the robot may not move)");
    s.field("connect_timeout", u.connect_timeout, between(0.1, 60), "s, per connection attempt");
  });
  v.section("modbus", [&](V& s) {
    s.field("bind", l.modbus.bind, nonEmpty(), "address the Modbus TCP server listens on");
    s.field("peer_timeout", l.modbus.peer_timeout, between(0, 60),
            "s, the PLC's heartbeat (holding register 1) unchanged this long: may not move; "
            "0: no PLC heartbeat");
  });
  v.section("ros1", [&](V& s) {
    s.field("node_name", l.ros1.node_name, nonEmpty(), "ROS node name");
    s.field("joint_topic", l.ros1.joint_topic, nonEmpty(), "sensor_msgs/JointState topic");
    s.names("joint_names", l.ros1.joint_names, 6,
            "the robot's joints in order q1..q6, matched by name in JointState");
  });
  v.section("ros2", [&](V& s) {
    s.field("node_name", l.ros2.node_name, nonEmpty(),
            "ROS 2 node name: the ros2 link publishes /<node_name>/state etc.");
    s.field("joint_topic", l.ros2.joint_topic, nonEmpty(), "sensor_msgs/msg/JointState topic");
    s.names("joint_names", l.ros2.joint_names, 6,
            "the robot's joints in order q1..q6, matched by name in JointState");
  });
}

}  // namespace cellguard::config
