#include "app/ros1/ros1_link.hpp"

#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float32.h>
#include <std_msgs/String.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include "app/ros1/ros1_node.hpp"
#include "app/ros_common/ros_convert.hpp"
#include "perception/monitor.hpp"

namespace cellguard::ros1 {
namespace {

using Clock = std::chrono::steady_clock;

nav_msgs::OccupancyGrid zonesMessage(const geometry::Zones& zones,
                                     const geometry::GridConfig& grid) {
  nav_msgs::OccupancyGrid message;
  message.header.frame_id = "base";
  message.header.stamp = ros::Time::now();
  message.info.resolution = static_cast<float>(grid.cell_size);
  message.info.width = static_cast<std::uint32_t>(grid.width);
  message.info.height = static_cast<std::uint32_t>(grid.height);
  message.info.origin.position.x = grid.origin_x;
  message.info.origin.position.y = grid.origin_y;
  message.info.origin.orientation.w = 1.0;
  message.data = rosmsg::zoneCells(zones, grid);
  return message;
}

class Ros1Link final : public live::RobotLink {
 public:
  Ros1Link(const config::LiveConfig& live, const live::MonitorClock& clock,
           const geometry::GridConfig& grid)
      : clock_(clock), grid_(grid), node_(Ros1Node::acquire(live.ros1.node_name)) {
    advertise();
    hook_ = node_->addReconnectHook([this] { advertise(); });
  }
  ~Ros1Link() override {
    close();
    node_->removeReconnectHook(hook_);
  }

  live::SteadyTime send(const live::Decision& d) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return {};
    std_msgs::Bool permit;
    permit.data = d.may_move && d.state == perception::SafetyState::kRun;
    safe_.publish(permit);
    std_msgs::Float32 distance;
    distance.data = d.min_distance >= 0.0 && std::isfinite(d.min_distance)
                        ? static_cast<float>(d.min_distance)
                        : std::numeric_limits<float>::quiet_NaN();
    distance_.publish(distance);
    if (!have_state_ || d.state != state_) publishState(d.state);
    const double now = clock_.now();
    if (d.monitor && now - zones_time_ >= 0.2) publishZones(*d.monitor, now);
    last_sent_ = now;
    return safe_.getNumSubscribers() > 0 ? Clock::now() : live::SteadyTime{};
  }

  live::LinkInput poll() override { return {}; }

  void close() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (closed_) return;
      closed_ = true;
      std_msgs::Bool permit;
      permit.data = false;
      safe_.publish(permit);
    }
    // roscpp writes to subscribers on its own threads: let the last permit leave first.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::lock_guard<std::mutex> lock(mutex_);
    for (ros::Publisher* p : {&state_pub_, &safe_, &distance_, &zones_pub_}) p->shutdown();
  }

  live::LinkHealth health() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    live::LinkHealth health;
    health.name = "ros1:" + node_->privateNode().getNamespace();
    const std::uint32_t listeners = closed_ ? 0 : safe_.getNumSubscribers();
    health.connected = node_->masterUp() && listeners > 0;
    health.detail = std::to_string(listeners) + " subscriber(s) on " + safe_.getTopic();
    if (!node_->masterUp()) health.detail = "ROS master not reachable; " + health.detail;
    if (!zones_problem_.empty()) health.detail += "; " + zones_problem_;
    health.last_message = last_sent_;
    health.reconnects = node_->reconnects();
    return health;
  }

 private:
  // On the constructing thread, then on the spinner thread after the master came back.
  void advertise() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    ros::NodeHandle& nh = node_->privateNode();
    state_pub_ = nh.advertise<std_msgs::String>("state", 1, true);
    safe_ = nh.advertise<std_msgs::Bool>("safe_to_move", 10);
    distance_ = nh.advertise<std_msgs::Float32>("min_distance", 10);
    zones_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("zones", 1, true);
    if (have_state_) publishState(state_);
  }

  void publishState(perception::SafetyState state) {
    std_msgs::String message;
    message.data = perception::toString(state);
    state_pub_.publish(message);
    state_ = state;
    have_state_ = true;
  }

  void publishZones(const perception::Monitor& monitor, double now) {
    const geometry::Zones& zones = monitor.zones();
    const int cells = grid_.width * grid_.height;
    zones_time_ = now;
    if (zones.danger.size() != cells || zones.robot.size() != cells) {
      zones_problem_ = "zones of " + std::to_string(zones.danger.size()) + " cells, the grid has " +
                       std::to_string(cells) + ": not published";
      return;
    }
    zones_problem_.clear();
    zones_pub_.publish(zonesMessage(zones, grid_));
  }

  const live::MonitorClock& clock_;
  geometry::GridConfig grid_;
  std::shared_ptr<Ros1Node> node_;
  int hook_ = -1;
  mutable std::mutex mutex_;
  ros::Publisher state_pub_, safe_, distance_, zones_pub_;
  perception::SafetyState state_ = perception::SafetyState::kHalt;
  bool have_state_ = false;
  double zones_time_ = -1e9;
  double last_sent_ = -1.0;
  std::string zones_problem_;
  bool closed_ = false;
};

}  // namespace

std::unique_ptr<live::RobotLink> makeRos1Link(const config::LiveConfig& live,
                                              const live::MonitorClock& clock,
                                              const geometry::GridConfig& grid) {
  return std::make_unique<Ros1Link>(live, clock, grid);
}

}  // namespace cellguard::ros1
