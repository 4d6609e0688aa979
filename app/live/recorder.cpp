#include "app/live/recorder.hpp"

namespace cellguard::live {

Recorder::Recorder(const std::filesystem::path& dir, const config::CellConfig& cell,
                   std::string name, bool robot_obeys)
    : dir_(dir),
      writer_(dir, cell),
      inputs_(dir / "live_inputs.csv"),
      name_(std::move(name)),
      robot_obeys_(robot_obeys),
      thread_([this] { work(); }) {}

Recorder::~Recorder() { drain(); }

Recorder::Item Recorder::frameItem(const perception::DepthFrame& frame) {
  Item item;
  item.is_frame = true;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!spare_.empty()) {
      item.frame = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  item.frame.depth_mm.assign(frame.depth_mm.begin(), frame.depth_mm.end());
  item.frame.width = frame.width;
  item.frame.height = frame.height;
  item.frame.timestamp = frame.timestamp;
  item.frame.index = frame.index;
  item.frame.camera = frame.camera;
  return item;
}

void Recorder::frame(const perception::DepthFrame& frame) { push(frameItem(frame)); }

void Recorder::frames(const perception::FrameSet& frames) {
  Item item = frameItem(frames.front());
  item.more.assign(frames.begin() + 1, frames.end());
  push(std::move(item));
}

void Recorder::joint(const perception::RobotState& reading) {
  Item item;
  item.joint = reading;
  push(std::move(item));
}

void Recorder::push(Item item) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (error_) {
    lock.unlock();
    rethrow();
  }
  if (item.is_frame) {
    room_.wait(lock, [this] { return queued_frames_ < kMaxQueuedFrames || error_; });
    if (error_) {
      lock.unlock();
      rethrow();
    }
    ++queued_frames_;
  }
  queue_.push_back(std::move(item));
  work_ready_.notify_one();
}

void Recorder::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    work_ready_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, and everything is written
    Item item = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    try {
      if (item.is_frame) {
        if (item.more.empty()) {
          writer_.writeFrame(item.frame);
        } else {
          std::vector<const perception::DepthFrame*> set{&item.frame};
          for (const perception::DepthFrame& f : item.more) set.push_back(&f);
          writer_.writeFrames(set);
        }
        writer_.flush();
      } else {
        writer_.writeJoint(item.joint);
      }
    } catch (...) {
      lock.lock();
      if (!error_) error_ = std::current_exception();
      queue_.clear();
      queued_frames_ = 0;
      room_.notify_all();
      continue;
    }
    lock.lock();
    if (item.is_frame) {
      --queued_frames_;
      if (spare_.size() < 4) spare_.push_back(std::move(item.frame));
      room_.notify_all();
    }
  }
}

void Recorder::drain() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void Recorder::rethrow() {
  std::exception_ptr e;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    e = error_;
  }
  if (e) std::rethrow_exception(e);
}

void Recorder::input(const dataset::LiveInput& input) { inputs_.write(input); }

void Recorder::finish(double duration) {
  if (finished_) return;
  finished_ = true;
  drain();
  rethrow();
  config::DatasetInfo info;
  info.name = name_;
  info.duration = duration;
  info.mode = robot_obeys_ ? "live" : "open_loop";
  writer_.finish(info);
}

}  // namespace cellguard::live
