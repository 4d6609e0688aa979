#pragma once

// Private to config/: the field lists of the `monitor:` and `separation:` sections of a cell
// file (see yaml_io.hpp for the describe(visitor, struct) pattern).

#include <string>

#include "config/yaml_io.hpp"
#include "perception/monitor_config.hpp"
#include "perception/separation_config.hpp"

namespace cellguard::config {

template <class V>
void describeMonitor(V& v, perception::MonitorConfig& m) {
  v.section("depth", [&](V& s) {
    s.field("mixed_pixel_gap", m.depth.mixed_pixel_gap, between(0, 1),
            "m, a pixel this far from both the nearest and farthest depth within 2 px along its "
            "row or column is a mixed pixel at an edge and dropped; 0 keeps all");
  });
  v.section("self_filter", [&](V& s) {
    s.field("base_padding", m.self_filter.base_padding, atLeast(0),
            "m, sensor noise and calibration error at the robot's surface");
    s.field("max_body_speed", m.self_filter.max_body_speed, atLeast(0),
            "m/s, fastest any robot point moves (controller's safety-rated limit)");
  });
  v.section("fail_safe", [&](V& s) {
    auto& f = m.fail_safe;
    s.field("watchdog_periods", f.watchdog_periods, greaterThan(0),
            "frame periods without a frame before HALT");
    s.field("frozen_frames", f.frozen_frames, atLeastInt(1),
            "repeats of the same frame content or timestamp before HALT");
    s.field("max_joint_skew", f.max_joint_skew, greaterThan(0),
            "s, joint reading older than the frame by more halts");
    s.field("joint_period", f.joint_period, between(0.0005, 1),
            "s, the controller's joint-state period (UR RTDE: 0.008 = 125 Hz)");
    s.field("max_joint_gap", f.max_joint_gap, between(1, 1000),
            "joint periods; readings further apart are not interpolated across (HALT)");
    s.field("invalid_share", f.invalid_share, between(0.001, 1),
            "share of Z_d cells without depth that counts as blind");
    s.field("invalid_frames", f.invalid_frames, atLeastInt(1), "blind frames in a row before HALT");
    s.field("camera_moved_share", f.camera_moved_share, between(0.01, 1),
            "share of the static scene changed at once that means the camera moved");
    s.field("camera_moved_frames", f.camera_moved_frames, atLeastInt(1),
            "frames in a row before FAULT");
  });
  v.section("background", [&](V& s) {
    s.field("frames", m.background.frames, betweenInt(1, 1000),
            "frames of the empty cell to build the background from");
    s.field("min_valid_share", m.background.min_valid_share, between(0.01, 1),
            "share of them a cell must be seen in; else it is modelled as table");
  });
  v.section("confirm", [&](V& s) {
    s.field("still_time", m.confirm.still_time, atLeast(0),
            "s a change must stay put before it may be confirmed");
    s.field("still_tolerance", m.confirm.still_tolerance, greaterThan(0),
            "m, height wobble that still counts as 'put'");
    s.field("release_settle", m.confirm.release_settle, atLeast(0),
            "s a released object stays in Z_r so the model takes it");
    s.field("max_object_height", m.confirm.max_object_height, greaterThan(0),
            "m above the table; a still region reaching higher is no object and never offered");
  });
}

template <class V>
void describeSeparation(V& v, perception::SeparationConfig& s) {
  v.field("camera_latency", s.camera_latency, between(0, 10),
          "s, exposure to the frame's arrival at the monitor (state its source)");
  v.field("processing", s.processing, between(0, 10), "s, the monitor's per-frame budget");
  v.field("link_latency", s.link_latency, between(0, 10),
          "s, decision to the controller acting on it");
  v.field("robot_stop_time", s.robot_stop_time, between(0, 10),
          "s, stop command to standstill (the controller's stopping time limit + tolerance); "
          "0 = the model's stopping table");
  v.field("robot_stop_distance", s.robot_stop_distance, between(0, 10),
          "m, travel while stopping (stopping distance limit + tolerance); 0 = the table");
  v.field("max_tool_speed", s.max_tool_speed, between(0.001, 10),
          "m/s, tool and elbow speed limit the controller's safety configuration enforces");
  v.field("approach_speed", s.approach_speed, between(1.6, 10),
          "m/s, lowest K: ISO 13855 gives 2.0, or 1.6 when K·T + C > 0.5 m; 2.0 forces hands");
  v.field("position_uncertainty", s.position_uncertainty, between(0, 1),
          "m, calibration error of the zones' position");
  v.field("deceleration", s.deceleration, between(0.01, 100),
          "m/s², the robot's braking, for zones.mode speed_separation");
}

}  // namespace cellguard::config
