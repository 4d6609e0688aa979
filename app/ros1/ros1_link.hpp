#pragma once

#include <memory>

#include "app/live/live_io.hpp"
#include "config/live_config.hpp"
#include "geometry/grid_config.hpp"

namespace cellguard::ros1 {

/// Publishes cellguard's decision on ROS 1 topics in the node's private namespace (node name
/// `live.ros1.node_name`, default "/cellguard"; the node is shared with the ros1 source):
///
/// | topic           | type                   | when                                         |
/// |-----------------|------------------------|----------------------------------------------|
/// | `~state`        | std_msgs/String        | latched; on every change: RUN, HALT, ...      |
/// | `~safe_to_move` | std_msgs/Bool          | every decision (frame or watchdog tick)       |
/// | `~min_distance` | std_msgs/Float32       | every decision [m]; NaN when unknown          |
/// | `~zones`        | nav_msgs/OccupancyGrid | latched; at most 5 Hz; 100 danger, 50 robot    |
/// |                 |                        | zone, 0 free; frame_id "base", on `grid`      |
///
/// `grid` is the cell's workspace grid (the zones are cells of it); zones whose size differs
/// from it are not published. send() returns SteadyTime{} while nobody subscribes to
/// ~safe_to_move. It provides no joints and no hold: a subscriber that acts on safe_to_move must
/// itself stop when the messages stop. close() publishes safe_to_move false, gives it 100 ms to
/// go out, then unadvertises. Publishers are advertised again when a lost master returns. None of
/// this is a safety-rated output. Never throws after construction.
std::unique_ptr<live::RobotLink> makeRos1Link(const config::LiveConfig& live,
                                              const live::MonitorClock& clock,
                                              const geometry::GridConfig& grid);

}  // namespace cellguard::ros1
