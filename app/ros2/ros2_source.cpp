#include "app/ros2/ros2_source.hpp"

#include <condition_variable>
#include <deque>
#include <mutex>

#include "app/live/message_rate.hpp"
#include "app/ros2/ros2_convert.hpp"
#include "app/ros2/ros2_names.hpp"
#include "app/ros2/ros2_participant.hpp"
#include "app/ros_common/ros_convert.hpp"

namespace cellguard::ros2 {
namespace {

/// Takes one sample at a time, on loan from the reader, and hands it to `use` when it is valid
/// data (not a dispose or unregister notice).
template <class Message, class Use>
void takeEach(dds_entity_t reader, Use use) {
  for (;;) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info;
    const dds_return_t n = dds_take(reader, samples, &info, 1, 1);
    if (n <= 0) return;
    if (info.valid_data) use(*static_cast<const Message*>(samples[0]));
    dds_return_loan(reader, samples, n);
  }
}

class Ros2Source final : public live::FrameSource {
 public:
  Ros2Source(const std::string& topic, const geometry::CameraConfig& camera,
             const config::LiveConfig& live, const live::MonitorClock& clock)
      : topic_(topic), camera_(camera), ros2_(live.ros2), clock_(clock) {
    status_.health.name = "ros2:" + topic;
    participant_ = Participant::acquire();
    image_ = listen(topic, &sensor_msgs_msg_dds__Image__desc, 4, &Ros2Source::onImage);
    info_ = listen(cameraInfoTopic(topic), &sensor_msgs_msg_dds__CameraInfo__desc, 1,
                   &Ros2Source::onInfo);
    joints_ = listen(ros2_.joint_topic, &sensor_msgs_msg_dds__JointState__desc, 50,
                     &Ros2Source::onJoints);
  }

  ~Ros2Source() override {
    // Readers first: dds_delete returns once a running callback has, so none touches `this`.
    joints_.reset();
    info_.reset();
    image_.reset();
  }

  live::SourceStatus next(double deadline, perception::DepthFrame& frame,
                          std::vector<perception::RobotState>& joints) override {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto until = clock_.start() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                            std::chrono::duration<double>(deadline));
    arrived_.wait_until(lock, until, [&] { return !frames_.empty(); });
    for (auto& reading : readings_) joints.push_back(std::move(reading));
    readings_.clear();
    if (frames_.empty()) {
      return cameraGone() ? live::SourceStatus::kDisconnected : live::SourceStatus::kTimeout;
    }
    frame = std::move(frames_.front());
    frames_.pop_front();
    return live::SourceStatus::kFrame;
  }

  live::LinkHealth health() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = clock_.now();
    live::LinkHealth copy = status_.at(now);
    copy.connected = rosmsg::topicFresh(copy.last_message, now);
    copy.detail = rosmsg::topicDetail(topic_, copy.last_message, now,
                                      {frame_problem_, info_problem_, joint_problem_});
    if (cameraGone()) copy.detail = "no publisher on " + topic_ + " any more; " + copy.detail;
    return copy;
  }

 private:
  using Callback = void (Ros2Source::*)(dds_entity_t reader);

  Entity listen(const std::string& ros_topic, const dds_topic_descriptor_t* type, int depth,
                Callback callback) {
    // One listener per reader, its argument the member to call: Cyclone calls it on its receive
    // thread whenever data arrived.
    callbacks_.push_back({this, callback});
    dds_listener_t* listener = dds_create_listener(&callbacks_.back());
    dds_lset_data_available(listener, [](dds_entity_t reader, void* arg) {
      auto* target = static_cast<Target*>(arg);
      (target->self->*(target->callback))(reader);
    });
    Entity reader = participant_->reader(ros_topic, type, Qos::kSensorData, depth, listener);
    dds_delete_listener(listener);
    return reader;
  }

  // Mutex held: the depth topic had a publisher and has none now.
  bool cameraGone() const {
    dds_subscription_matched_status_t status{};
    if (dds_get_subscription_matched_status(image_.get(), &status) < 0) return false;
    return status.total_count > 0 && status.current_count == 0;
  }

  void onImage(dds_entity_t reader) {
    takeEach<Image>(reader, [&](const Image& image) {
      const double now = clock_.now();
      perception::DepthFrame frame;
      const std::string problem =
          convertDepth(image, camera_.intrinsics.width, camera_.intrinsics.height, frame);
      std::lock_guard<std::mutex> lock(mutex_);
      frame_problem_ = problem.empty() ? "" : topic_ + ": " + problem;
      if (!problem.empty()) return;
      frame.index = index_++;
      frame.timestamp = now;
      frame.camera = 0;
      status_.message(now);
      frames_.push_back(std::move(frame));
      while (frames_.size() > 4) frames_.pop_front();
      arrived_.notify_all();
    });
  }

  void onInfo(dds_entity_t reader) {
    takeEach<CameraInfo>(reader, [&](const CameraInfo& info) {
      const std::string problem = checkCameraInfo(info, camera_.intrinsics);
      std::lock_guard<std::mutex> lock(mutex_);
      info_problem_ = problem;
    });
  }

  void onJoints(dds_entity_t reader) {
    takeEach<JointState>(reader, [&](const JointState& message) {
      perception::RobotState state;
      state.timestamp = clock_.now();
      const std::string problem = mapJoints(message, ros2_.joint_names, state);
      std::lock_guard<std::mutex> lock(mutex_);
      joint_problem_ = problem.empty() ? "" : ros2_.joint_topic + ": " + problem;
      if (!problem.empty()) return;
      readings_.push_back(std::move(state));
      if (readings_.size() > 1000) readings_.erase(readings_.begin());  // nobody calls next()
    });
  }

  struct Target {
    Ros2Source* self;
    Callback callback;
  };

  std::string topic_;
  geometry::CameraConfig camera_;
  config::Ros2Config ros2_;
  const live::MonitorClock& clock_;
  std::deque<Target> callbacks_;  // stable addresses, one per reader
  std::shared_ptr<Participant> participant_;
  Entity image_, info_, joints_;
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<perception::DepthFrame> frames_;
  std::vector<perception::RobotState> readings_;
  mutable live::RatedHealth status_;
  std::string frame_problem_, info_problem_, joint_problem_;  // the latest message's
  std::uint64_t index_ = 0;
};

}  // namespace

std::unique_ptr<live::FrameSource> makeRos2Source(const std::string& depth_topic,
                                                  const geometry::CameraConfig& camera,
                                                  const config::LiveConfig& live,
                                                  const live::MonitorClock& clock) {
  return std::make_unique<Ros2Source>(depth_topic, camera, live, clock);
}

}  // namespace cellguard::ros2
