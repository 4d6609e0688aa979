#pragma once

#include <memory>

#include "app/live/live_io.hpp"
#include "config/live_config.hpp"
#include "geometry/grid_config.hpp"

namespace cellguard::ros2 {

/// Publishes cellguard's decision on ROS 2 topics in the node's namespace (`live.ros2.node_name`,
/// default "cellguard": ~/state is /cellguard/state, DDS topic rt/cellguard/state), over the
/// process's DDS participant (domain ROS_DOMAIN_ID, shared with the ros2 source):
///
/// | topic           | type                       | QoS                         | when          |
/// |-----------------|----------------------------|-----------------------------|---------------|
/// | `~/state`       | std_msgs/msg/String        | reliable, transient local,  | on change:    |
/// |                 |                            | keep last 1                 | RUN, HALT, ...|
/// | `~/safe_to_move`| std_msgs/msg/Bool          | reliable, transient local,  | every decision|
/// |                 |                            | keep last 1                 |               |
/// | `~/min_distance`| std_msgs/msg/Float32       | reliable, volatile, last 10 | every decision|
/// |                 |                            |                             | [m]; NaN: none|
/// | `~/zones`       | nav_msgs/msg/OccupancyGrid | reliable, transient local,  | at most 5 Hz  |
/// |                 |                            | keep last 1                 |               |
///
/// safe_to_move is true only in RUN with the permit. The zones: 100 danger, 50 robot zone, 0 free,
/// frame_id "base", on `grid` (the cell's workspace grid; zones of another size are not
/// published). send() returns SteadyTime{} while no reader is matched on ~/safe_to_move. It
/// provides no joints and no hold: a subscriber that acts on safe_to_move must itself stop when
/// the messages stop or the publisher goes (a lost subscriber never lets anything go on).
/// close() publishes safe_to_move false, waits up to 200 ms for the readers' acknowledgements,
/// then deletes the writers. None of this is a safety-rated output. Throws at construction when
/// DDS cannot make the participant or the writers; never after.
std::unique_ptr<live::RobotLink> makeRos2Link(const config::LiveConfig& live,
                                              const live::MonitorClock& clock,
                                              const geometry::GridConfig& grid);

}  // namespace cellguard::ros2
