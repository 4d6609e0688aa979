#include "app/sensors/openni2/openni2_source.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "app/live/message_rate.hpp"
#include "app/sensors/openni2/openni2_device.hpp"

namespace cellguard::sensors {
namespace {

class OpenNi2Source final : public live::FrameSource {
 public:
  OpenNi2Source(const std::string& uri, const geometry::CameraConfig& camera,
                const config::LiveConfig& live, const live::MonitorClock& clock)
      : uri_(uri), camera_(camera), live_(live), clock_(clock) {
    status_.health.name = uri.empty() ? "openni2" : "openni2:" + uri;
    // The first open happens here so that a wrong URI or mode is an error at start-up; the
    // thread then owns the device.
    auto device = std::make_unique<OpenNi2Device>(uri_, camera_.intrinsics.width,
                                                  camera_.intrinsics.height, camera_.rate_hz);
    status_.health.connected = true;
    status_.health.detail = device->mode();
    thread_ = std::thread([this, d = std::move(device)]() mutable { run(std::move(d)); });
  }

  ~OpenNi2Source() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }

  live::SourceStatus next(double deadline, perception::DepthFrame& frame,
                          std::vector<perception::RobotState>& joints) override {
    (void)joints;
    std::unique_lock<std::mutex> lock(mutex_);
    const auto until = clock_.start() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                            std::chrono::duration<double>(deadline));
    changed_.wait_until(lock, until, [&] { return !queue_.empty(); });
    if (queue_.empty()) {
      return status_.health.connected ? live::SourceStatus::kTimeout
                                      : live::SourceStatus::kDisconnected;
    }
    frame = std::move(queue_.front());
    queue_.pop_front();
    return live::SourceStatus::kFrame;
  }

  live::LinkHealth health() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_.at(clock_.now());
  }

 private:
  void run(std::unique_ptr<OpenNi2Device> device);
  std::string stream(OpenNi2Device& device);
  void push(perception::DepthFrame&& frame);
  void lost(const std::string& why);
  bool sleepUnlessStopping(double seconds);
  bool stopping() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopping_;
  }

  std::string uri_;
  geometry::CameraConfig camera_;
  config::LiveConfig live_;
  const live::MonitorClock& clock_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<perception::DepthFrame> queue_;
  mutable live::RatedHealth status_;
  std::uint64_t index_ = 0;
  bool stopping_ = false;
  std::thread thread_;
};

void OpenNi2Source::run(std::unique_ptr<OpenNi2Device> device) {
  double backoff = live_.reconnect_min;
  while (!stopping()) {
    if (device) {
      const std::string why = stream(*device);
      device.reset();  // the teardown waits for the driver's thread
      if (why.empty()) break;
      lost(why);
      continue;  // the first reopen is immediate: a hiccup costs no back-off
    }
    try {
      device = std::make_unique<OpenNi2Device>(uri_, camera_.intrinsics.width,
                                               camera_.intrinsics.height, camera_.rate_hz);
      std::lock_guard<std::mutex> lock(mutex_);
      status_.health.connected = true;
      status_.health.detail = device->mode();
      ++status_.health.reconnects;
      backoff = live_.reconnect_min;
    } catch (const std::exception& e) {
      lost(e.what());
      if (!sleepUnlessStopping(backoff)) break;
      backoff = std::min(backoff * 2.0, live_.reconnect_max);
    }
  }
}

// Reads frames until the device fails (returns why) or the source stops (returns "").
std::string OpenNi2Source::stream(OpenNi2Device& device) {
  const double quiet_limit = std::max(1.0, 10.0 / device.fps());
  double last = clock_.now();
  while (!stopping()) {
    perception::DepthFrame frame;
    const OpenNi2Device::Read got = device.read(100, frame);
    const double now = clock_.now();
    if (got == OpenNi2Device::Read::kError) return device.error();
    if (got == OpenNi2Device::Read::kTimeout) {
      if (now - last > quiet_limit) return "no frame for " + std::to_string(now - last) + " s";
      continue;
    }
    last = now;
    frame.timestamp = now;
    push(std::move(frame));
  }
  return {};
}

void OpenNi2Source::push(perception::DepthFrame&& frame) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    frame.index = index_++;
    frame.camera = 0;
    status_.message(frame.timestamp);
    queue_.push_back(std::move(frame));
    while (queue_.size() > 4) queue_.pop_front();
  }
  changed_.notify_all();
}

void OpenNi2Source::lost(const std::string& why) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    status_.health.connected = false;
    status_.health.detail = why;
  }
  changed_.notify_all();
}

bool OpenNi2Source::sleepUnlessStopping(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return stopping_; });
  return !stopping_;
}

}  // namespace

std::unique_ptr<live::FrameSource> makeOpenNi2Source(const std::string& uri,
                                                     const geometry::CameraConfig& camera,
                                                     const config::LiveConfig& live,
                                                     const live::MonitorClock& clock) {
  return std::make_unique<OpenNi2Source>(uri, camera, live, clock);
}

}  // namespace cellguard::sensors
