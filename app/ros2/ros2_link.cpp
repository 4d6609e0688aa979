#include "app/ros2/ros2_link.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

#include "app/ros2/ros2_convert.hpp"
#include "app/ros2/ros2_names.hpp"
#include "app/ros2/ros2_participant.hpp"
#include "perception/monitor.hpp"
#include "std_msgs/msg/Bool.h"
#include "std_msgs/msg/Float32.h"
#include "std_msgs/msg/String.h"

namespace cellguard::ros2 {
namespace {

std::int64_t unixNanoseconds() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

class Ros2Link final : public live::RobotLink {
 public:
  Ros2Link(const config::LiveConfig& live, const live::MonitorClock& clock,
           const geometry::GridConfig& grid)
      : clock_(clock), grid_(grid), participant_(Participant::acquire()) {
    const std::string& node = live.ros2.node_name;
    safe_topic_ = privateTopic(node, "safe_to_move");
    state_ = participant_->writer(privateTopic(node, "state"), &std_msgs_msg_dds__String__desc,
                                  Qos::kLatched, 1);
    safe_ = participant_->writer(safe_topic_, &std_msgs_msg_dds__Bool__desc, Qos::kLatched, 1);
    distance_ = participant_->writer(privateTopic(node, "min_distance"),
                                     &std_msgs_msg_dds__Float32__desc, Qos::kDefault, 10);
    zones_ = participant_->writer(privateTopic(node, "zones"),
                                  &nav_msgs_msg_dds__OccupancyGrid__desc, Qos::kLatched, 1);
  }
  ~Ros2Link() override { close(); }

  live::SteadyTime send(const live::Decision& d) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return {};
    std_msgs_msg_dds__Bool_ permit{d.may_move && d.state == perception::SafetyState::kRun};
    const bool sent = dds_write(safe_.get(), &permit) == DDS_RETCODE_OK;
    const auto left = std::chrono::steady_clock::now();
    std_msgs_msg_dds__Float32_ distance{d.min_distance >= 0.0 && std::isfinite(d.min_distance)
                                            ? static_cast<float>(d.min_distance)
                                            : std::numeric_limits<float>::quiet_NaN()};
    dds_write(distance_.get(), &distance);
    if (!have_state_ || d.state != last_state_) publishState(d.state);
    const double now = clock_.now();
    if (d.monitor && now - zones_time_ >= 0.2) publishZones(*d.monitor, now);
    last_sent_ = now;
    return sent && readers() > 0 ? left : live::SteadyTime{};
  }

  live::LinkInput poll() override { return {}; }

  void close() override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    closed_ = true;
    std_msgs_msg_dds__Bool_ permit{false};
    dds_write(safe_.get(), &permit);
    // Bounded: a reader that does not acknowledge in time does not hold the stop up.
    dds_wait_for_acks(safe_.get(), DDS_MSECS(200));
    for (Entity* e : {&state_, &safe_, &distance_, &zones_}) e->reset();
  }

  live::LinkHealth health() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    live::LinkHealth health;
    health.name = "ros2:" + safe_topic_.substr(0, safe_topic_.rfind('/'));
    const std::uint32_t listeners = closed_ ? 0 : readers();
    health.connected = listeners > 0;
    health.detail = std::to_string(listeners) + " subscriber(s) on " + safe_topic_ + " (domain " +
                    std::to_string(participant_->domain()) + ")";
    if (!zones_problem_.empty()) health.detail += "; " + zones_problem_;
    health.last_message = last_sent_;
    return health;
  }

 private:
  // Mutex held.
  std::uint32_t readers() const {
    dds_publication_matched_status_t status{};
    if (dds_get_publication_matched_status(safe_.get(), &status) < 0) return 0;
    return status.current_count;
  }

  void publishState(perception::SafetyState state) {
    std::string text = perception::toString(state);
    std_msgs_msg_dds__String_ message{text.data()};
    dds_write(state_.get(), &message);
    last_state_ = state;
    have_state_ = true;
  }

  void publishZones(const perception::Monitor& monitor, double now) {
    zones_time_ = now;
    std::vector<std::int8_t> cells = zoneCells(monitor.zones(), grid_);
    if (cells.empty()) {
      zones_problem_ = "zones of " + std::to_string(monitor.zones().danger.size()) +
                       " cells, the grid has " + std::to_string(grid_.width * grid_.height) +
                       ": not published";
      return;
    }
    zones_problem_.clear();
    const OccupancyGrid message = gridMessage(cells, grid_, unixNanoseconds());
    dds_write(zones_.get(), &message);
  }

  const live::MonitorClock& clock_;
  geometry::GridConfig grid_;
  std::shared_ptr<Participant> participant_;
  std::string safe_topic_;
  mutable std::mutex mutex_;
  Entity state_, safe_, distance_, zones_;
  perception::SafetyState last_state_ = perception::SafetyState::kHalt;
  bool have_state_ = false;
  double zones_time_ = -1e9;
  double last_sent_ = -1.0;
  std::string zones_problem_;
  bool closed_ = false;
};

}  // namespace

std::unique_ptr<live::RobotLink> makeRos2Link(const config::LiveConfig& live,
                                              const live::MonitorClock& clock,
                                              const geometry::GridConfig& grid) {
  return std::make_unique<Ros2Link>(live, clock, grid);
}

}  // namespace cellguard::ros2
