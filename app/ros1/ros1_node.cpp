#include "app/ros1/ros1_node.hpp"

#include <ros/callback_queue.h>
#include <ros/init.h>
#include <ros/master.h>

namespace cellguard::ros1 {
namespace {

std::mutex g_mutex;
std::weak_ptr<Ros1Node> g_node;
bool g_initialised = false;

}  // namespace

std::shared_ptr<Ros1Node> Ros1Node::acquire(const std::string& node_name) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (auto existing = g_node.lock()) return existing;
  if (!g_initialised) {
    ros::init(ros::M_string{}, node_name,
              ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
    ros::master::setRetryTimeout(ros::WallDuration(1.0));
    // Started explicitly so that dropping the last NodeHandle does not shut ROS down: ros::init
    // cannot be repeated in a process, so the node lives until the process exits.
    ros::start();
    g_initialised = true;
  }
  std::shared_ptr<Ros1Node> node(new Ros1Node());
  g_node = node;
  return node;
}

Ros1Node::Ros1Node() : private_("~") {
  master_up_ = ros::master::check();
  spinner_ = std::thread([this] { spin(); });
}

Ros1Node::~Ros1Node() {
  stopping_ = true;
  spinner_.join();
}

int Ros1Node::addReconnectHook(std::function<void()> hook) {
  std::lock_guard<std::mutex> lock(hooks_mutex_);
  hooks_[next_hook_] = std::move(hook);
  return next_hook_++;
}

void Ros1Node::removeReconnectHook(int id) {
  std::lock_guard<std::mutex> lock(hooks_mutex_);  // held while hooks run
  hooks_.erase(id);
}

void Ros1Node::spin() {
  ros::CallbackQueue& queue = *ros::getGlobalCallbackQueue();
  ros::WallTime next_check = ros::WallTime::now();
  while (!stopping_ && ros::ok()) {
    queue.callAvailable(ros::WallDuration(0.02));
    if (ros::WallTime::now() < next_check) continue;
    next_check = ros::WallTime::now() + ros::WallDuration(0.5);
    // Two failed checks in a row (0.5 s apart) count as lost: a master busy for a moment is not
    // worth subscribing everything anew.
    failed_checks_ = ros::master::check() ? 0 : failed_checks_ + 1;
    const bool up = failed_checks_ < 2;
    const bool came_back = up && !master_up_;
    master_up_ = up;
    if (!came_back) continue;
    ++reconnects_;
    std::lock_guard<std::mutex> lock(hooks_mutex_);
    for (auto& [id, hook] : hooks_) hook();
  }
}

}  // namespace cellguard::ros1
