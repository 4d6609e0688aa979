#include "app/ros2/ros2_participant.hpp"

#include <mutex>
#include <stdexcept>

#include "app/ros2/ros2_names.hpp"

namespace cellguard::ros2 {
namespace {

std::mutex g_mutex;
std::weak_ptr<Participant> g_participant;

std::string failure(const std::string& what, dds_return_t code) {
  return what + ": " + dds_strretcode(code);
}

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};

}  // namespace

dds_qos_t* makeQos(Qos qos, int depth) {
  dds_qos_t* q = dds_create_qos();
  // A reliable write blocks at most this long for a full history of a slow reader.
  if (qos == Qos::kSensorData) {
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  } else {
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(5));
  }
  dds_qset_durability(
      q, qos == Qos::kLatched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  return q;
}

std::shared_ptr<Participant> Participant::acquire() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (auto existing = g_participant.lock()) return existing;
  const int domain = domainId();
  const dds_entity_t id =
      dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  if (id < 0) {
    throw std::runtime_error(failure("cannot create a DDS participant on domain " +
                                         std::to_string(domain) + " (check CYCLONEDDS_URI)",
                                     id));
  }
  std::shared_ptr<Participant> participant(new Participant(id, domain));
  g_participant = participant;
  return participant;
}

dds_entity_t Participant::topic(const std::string& ros_topic,
                                const dds_topic_descriptor_t* type) const {
  const std::string name = ddsTopic(ros_topic);
  // A second dds_create_topic of the same name and type in a participant is allowed: each
  // reader or writer gets its own topic handle, deleted with the participant.
  const dds_entity_t t = dds_create_topic(get(), type, name.c_str(), nullptr, nullptr);
  if (t < 0) throw std::runtime_error(failure("DDS topic " + name, t));
  return t;
}

Entity Participant::reader(const std::string& ros_topic, const dds_topic_descriptor_t* type,
                           Qos qos, int depth, const dds_listener_t* listener) const {
  const std::unique_ptr<dds_qos_t, QosDeleter> q(makeQos(qos, depth));
  const dds_entity_t r = dds_create_reader(get(), topic(ros_topic, type), q.get(), listener);
  if (r < 0) throw std::runtime_error(failure("DDS reader of " + ros_topic, r));
  return Entity(r);
}

Entity Participant::writer(const std::string& ros_topic, const dds_topic_descriptor_t* type,
                           Qos qos, int depth) const {
  const std::unique_ptr<dds_qos_t, QosDeleter> q(makeQos(qos, depth));
  const dds_entity_t w = dds_create_writer(get(), topic(ros_topic, type), q.get(), nullptr);
  if (w < 0) throw std::runtime_error(failure("DDS writer of " + ros_topic, w));
  return Entity(w);
}

}  // namespace cellguard::ros2
