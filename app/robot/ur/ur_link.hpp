#pragma once

#include <memory>
#include <string>

#include "app/live/live_io.hpp"
#include "config/live_config.hpp"

namespace cellguard::robot {

/// Where a UR controller listens.
struct UrAddress {
  std::string host;
  int rtde_port = 30004;
  int dashboard_port = 29999;
};

/// "HOST[:RTDE_PORT[:DASHBOARD_PORT]]" (the part after "ur:"); an IPv6 host goes in brackets,
/// "[::1]:30004". Throws std::invalid_argument with a message that shows the expected form.
UrAddress parseUrAddress(const std::string& text);

/// The Universal Robots link over RTDE (docs/integration.md). Not a safety-rated output.
///
/// send() writes one RTDE input package on the calling thread: halt register (0 when the robot
/// may move, else 1 + the SafetyState code), heartbeat register (Decision::seq truncated to
/// int32), permit bit (may_move) and, with `live.ur.speed_slider`, speed_slider_fraction =
/// clamp(speed_fraction, min_speed_fraction, 1) while moving (min_speed_fraction when not).
/// poll() returns the joints received since the last poll, each stamped with the controller's
/// `timestamp` mapped onto the monitor clock (offset from the least-delayed package), and a
/// hold while: not connected or the connection is lost, no RTDE data for link_timeout,
/// safety_mode is not NORMAL, or robot_mode is not RUNNING.
/// A background thread connects, reconnects with back-off (reconnect_min doubling up to
/// reconnect_max) and, with `dashboard` = pause_on_halt / stop_on_halt, sends `pause` /
/// `stop` on the dashboard when may_move goes from true to false. It never sends play, unlock,
/// power or brake commands. Construction does not block on the network; it throws
/// std::invalid_argument only for a `dashboard` value other than those three.
std::unique_ptr<live::RobotLink> makeUrLink(const UrAddress& address,
                                            const config::LiveConfig& live,
                                            const live::MonitorClock& clock);

}  // namespace cellguard::robot
