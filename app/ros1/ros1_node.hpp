#pragma once

#include <ros/node_handle.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace cellguard::ros1 {

/// The one ROS 1 node of a cellguard process, shared by the ros1 source and the ros1 link.
///
/// The first acquire() calls ros::init (name from `node_name`, ros::init_options::
/// NoSigintHandler so that cellguard keeps its own SIGINT handling) and ros::start, once per
/// process; the master is found through ROS_MASTER_URI, this host through ROS_IP/ROS_HOSTNAME.
/// Master calls give up after 1 s instead of retrying for ever. A spinner thread, alive while
/// any holder lives, runs the callbacks (subscriptions of both users) and checks the master
/// every 0.5 s (two failed checks in a row: lost). When the master comes back after it was lost (a
/// restarted roscore knows no registrations), it runs the reconnect hooks on the spinner thread so
/// that the users subscribe and advertise again.
class Ros1Node {
 public:
  /// The process's node, created on first use. Never throws for a missing master.
  static std::shared_ptr<Ros1Node> acquire(const std::string& node_name);
  ~Ros1Node();
  Ros1Node(const Ros1Node&) = delete;
  Ros1Node& operator=(const Ros1Node&) = delete;

  ros::NodeHandle& node() { return node_; }            ///< the global namespace
  ros::NodeHandle& privateNode() { return private_; }  ///< "~": /<node_name>/...
  /// The master answered the latest check. Thread-safe.
  bool masterUp() const { return master_up_; }
  /// How often the master came back after it was lost.
  std::uint64_t reconnects() const { return reconnects_; }

  /// Runs `hook` on the spinner thread each time the master comes back. Returns an id for
  /// removeReconnectHook(), which waits until a running hook has finished.
  int addReconnectHook(std::function<void()> hook);
  void removeReconnectHook(int id);

 private:
  Ros1Node();
  void spin();

  ros::NodeHandle node_;
  ros::NodeHandle private_;
  std::atomic<bool> master_up_{false};
  std::atomic<std::uint64_t> reconnects_{0};
  std::atomic<bool> stopping_{false};
  int failed_checks_ = 0;  // spinner thread only
  std::mutex hooks_mutex_;
  std::map<int, std::function<void()>> hooks_;
  int next_hook_ = 0;
  std::thread spinner_;
};

}  // namespace cellguard::ros1
