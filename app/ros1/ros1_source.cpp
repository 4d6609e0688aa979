#include "app/ros1/ros1_source.hpp"

#include <ros/ros.h>

#include <condition_variable>
#include <deque>
#include <mutex>

#include "app/live/message_rate.hpp"
#include "app/ros1/ros1_convert.hpp"
#include "app/ros1/ros1_node.hpp"
#include "app/ros_common/ros_convert.hpp"

namespace cellguard::ros1 {
namespace {

class Ros1Source final : public live::FrameSource {
 public:
  Ros1Source(const std::string& topic, const geometry::CameraConfig& camera,
             const config::LiveConfig& live, const live::MonitorClock& clock)
      : topic_(topic),
        camera_(camera),
        ros1_(live.ros1),
        clock_(clock),
        node_(Ros1Node::acquire(live.ros1.node_name)) {
    status_.health.name = "ros1:" + topic;
    subscribe();
    hook_ = node_->addReconnectHook([this] { subscribe(); });
  }

  ~Ros1Source() override {
    node_->removeReconnectHook(hook_);
    std::lock_guard<std::mutex> lock(subscribers_mutex_);
    for (ros::Subscriber* s : {&image_, &info_, &joints_}) s->shutdown();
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
      return node_->masterUp() ? live::SourceStatus::kTimeout : live::SourceStatus::kDisconnected;
    }
    frame = std::move(frames_.front());
    frames_.pop_front();
    return live::SourceStatus::kFrame;
  }

  live::LinkHealth health() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = clock_.now();
    live::LinkHealth copy = status_.at(now);
    copy.connected = node_->masterUp() && rosmsg::topicFresh(copy.last_message, now);
    copy.detail = rosmsg::topicDetail(topic_, copy.last_message, now,
                                      {frame_problem_, info_problem_, joint_problem_});
    if (!node_->masterUp()) copy.detail = "ROS master not reachable; " + copy.detail;
    copy.reconnects = node_->reconnects();
    return copy;
  }

 private:
  // On the constructing thread, then on the spinner thread after the master came back.
  void subscribe() {
    std::lock_guard<std::mutex> lock(subscribers_mutex_);
    ros::NodeHandle& nh = node_->node();
    const auto hints = ros::TransportHints().tcpNoDelay();
    image_ = nh.subscribe(topic_, 2, &Ros1Source::onImage, this, hints);
    info_ = nh.subscribe(cameraInfoTopic(topic_), 1, &Ros1Source::onInfo, this, hints);
    joints_ = nh.subscribe(ros1_.joint_topic, 50, &Ros1Source::onJoints, this, hints);
  }

  void onImage(const sensor_msgs::Image::ConstPtr& image) {
    const double now = clock_.now();
    perception::DepthFrame frame;
    const std::string problem =
        convertDepth(*image, camera_.intrinsics.width, camera_.intrinsics.height, frame);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      frame_problem_ = problem.empty() ? "" : topic_ + ": " + problem;
      if (!problem.empty()) return;
      frame.index = index_++;
      frame.timestamp = now;
      frame.camera = 0;
      status_.message(now);
      frames_.push_back(std::move(frame));
      while (frames_.size() > 4) frames_.pop_front();
    }
    arrived_.notify_all();
  }

  void onInfo(const sensor_msgs::CameraInfo::ConstPtr& info) {
    const std::string problem = checkCameraInfo(*info, camera_.intrinsics);
    std::lock_guard<std::mutex> lock(mutex_);
    if (!problem.empty() && !warned_) {
      ROS_WARN("cellguard: %s", problem.c_str());
      warned_ = true;
    }
    info_problem_ = problem;
  }

  void onJoints(const sensor_msgs::JointState::ConstPtr& message) {
    perception::RobotState state;
    state.timestamp = clock_.now();
    const std::string problem = mapJoints(*message, ros1_.joint_names, state);
    std::lock_guard<std::mutex> lock(mutex_);
    joint_problem_ = problem.empty() ? "" : ros1_.joint_topic + ": " + problem;
    if (!problem.empty()) return;
    readings_.push_back(std::move(state));
    if (readings_.size() > 1000) readings_.erase(readings_.begin());  // nobody calls next()
  }

  std::string topic_;
  geometry::CameraConfig camera_;
  config::Ros1Config ros1_;
  const live::MonitorClock& clock_;
  std::shared_ptr<Ros1Node> node_;
  int hook_ = -1;
  std::mutex subscribers_mutex_;
  ros::Subscriber image_, info_, joints_;
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<perception::DepthFrame> frames_;
  std::vector<perception::RobotState> readings_;
  mutable live::RatedHealth status_;
  std::string frame_problem_, info_problem_, joint_problem_;  // the latest message's
  std::uint64_t index_ = 0;
  bool warned_ = false;
};

}  // namespace

std::unique_ptr<live::FrameSource> makeRos1Source(const std::string& depth_topic,
                                                  const geometry::CameraConfig& camera,
                                                  const config::LiveConfig& live,
                                                  const live::MonitorClock& clock) {
  return std::make_unique<Ros1Source>(depth_topic, camera, live, clock);
}

}  // namespace cellguard::ros1
