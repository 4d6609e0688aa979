#pragma once

#include <dds/dds.h>

#include <memory>
#include <string>

namespace cellguard::ros2 {

/// A DDS entity handle that deletes its entity (and the entity's children) when it goes.
/// dds_delete waits for a listener call in progress on that entity to return.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t id) : id_(id) {}
  ~Entity() { reset(); }
  Entity(Entity&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = other.id_;
      other.id_ = 0;
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const { return id_; }
  void reset() {
    if (id_ > 0) dds_delete(id_);
    id_ = 0;
  }

 private:
  dds_entity_t id_ = 0;
};

/// The QoS a ROS 2 user expects (docs.ros.org, "About Quality of Service settings"); every policy
/// that matters is set, since DDS's own defaults differ from ROS 2's.
enum class Qos {
  kSensorData,  ///< best effort, volatile, keep last `depth` (rclcpp::SensorDataQoS: 5)
  kDefault,     ///< reliable, volatile, keep last `depth` (rclcpp's default: 10)
  kLatched,     ///< reliable, transient local, keep last `depth` (late joiners get the last one)
};

/// The DDS participant of a cellguard process, shared by the ros2 source and the ros2 link
/// (one participant is one ROS 2 "context"). Domain from ROS_DOMAIN_ID (default 0); the network
/// setup from Cyclone's own configuration (CYCLONEDDS_URI; by default Cyclone picks one
/// interface and uses multicast discovery). Thread-safe; the participant lives while a holder
/// does.
class Participant {
 public:
  /// The process's participant, created on first use. Throws std::runtime_error when DDS cannot
  /// create it (a bad CYCLONEDDS_URI, no usable interface) and std::invalid_argument for a bad
  /// ROS_DOMAIN_ID.
  static std::shared_ptr<Participant> acquire();

  dds_entity_t get() const { return participant_.get(); }
  int domain() const { return domain_; }

  /// A reader of ROS 2 topic `ros_topic` with `type`; `listener` may be null (copied by DDS).
  /// Throws std::runtime_error naming the topic when DDS refuses.
  Entity reader(const std::string& ros_topic, const dds_topic_descriptor_t* type, Qos qos,
                int depth, const dds_listener_t* listener = nullptr) const;
  /// A writer of ROS 2 topic `ros_topic` with `type`. Throws as reader().
  Entity writer(const std::string& ros_topic, const dds_topic_descriptor_t* type, Qos qos,
                int depth) const;

 private:
  Participant(dds_entity_t participant, int domain) : participant_(participant), domain_(domain) {}
  dds_entity_t topic(const std::string& ros_topic, const dds_topic_descriptor_t* type) const;

  Entity participant_;
  int domain_;
};

/// The DDS QoS of `qos` with history depth `depth`; the caller deletes it (dds_delete_qos).
dds_qos_t* makeQos(Qos qos, int depth);

}  // namespace cellguard::ros2
