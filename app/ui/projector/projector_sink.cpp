#include "app/ui/projector/projector_sink.hpp"

#include <cstdio>
#include <iostream>
#include <limits>
#include <opencv2/imgcodecs.hpp>

namespace cellguard::ui::projector {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

PngOutput::PngOutput(fs::path dir) : dir_(std::move(dir)) {}

void PngOutput::open() {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(dir_.string() + ": cannot create the folder: " + ec.message());
}

bool PngOutput::show(const cv::Mat& image, const UiFrame& frame, std::string& detail) {
  char name[32];
  std::snprintf(name, sizeof name, "%06llu.png", static_cast<unsigned long long>(frame.frame));
  const fs::path file = dir_ / name;
  try {
    if (cv::imwrite(file.string(), image)) return true;
  } catch (const cv::Exception&) {
  }
  detail = file.string() + ": cannot write";
  return false;
}

ProjectorSink::ProjectorSink(const calib::ProjectorResult& calibration, RenderOptions render,
                             std::unique_ptr<ProjectorOutput> output, SinkOptions options)
    : renderer_(calibration, std::move(render)),
      output_(std::move(output)),
      options_(std::move(options)) {
  if (!(options_.rate_hz > 0)) options_.rate_hz = 10.0;
  if (options_.queue == 0) options_.queue = 1;
  thread_ = std::thread([this] { run(); });
}

ProjectorSink::~ProjectorSink() { close(); }

void ProjectorSink::publish(std::shared_ptr<const UiFrame> frame) {
  if (!frame) return;
  std::unique_lock<std::mutex> lock(mutex_);
  if (stopping_) return;
  if (options_.every_frame) {
    // Offline only (SinkOptions::every_frame): wait for the render thread to take one.
    changed_.wait(lock, [&] { return stopping_ || !running_ || pending_.size() < options_.queue; });
    if (stopping_ || !running_) return;
  } else {
    pending_.clear();
  }
  pending_.push_back(std::move(frame));
  lock.unlock();
  if (options_.every_frame) changed_.notify_all();
}

double ProjectorSink::maxRateHz() const {
  return options_.every_frame ? std::numeric_limits<double>::infinity() : options_.rate_hz;
}

live::LinkHealth ProjectorSink::health() const {
  std::lock_guard<std::mutex> lock(mutex_);
  live::LinkHealth h;
  h.name = options_.name;
  h.connected = ok_;
  h.detail = detail_;
  h.rate_hz = rate_seen_;
  return h;
}

std::shared_ptr<const UiFrame> ProjectorSink::next(Clock::time_point until) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (options_.every_frame) {
    // Everything queued is shown; the clock only bounds how long one wait lasts.
    changed_.wait_until(lock, until, [&] { return stopping_ || !pending_.empty(); });
  } else {
    // Paced: sleep to the next tick whatever arrives meanwhile (the newest wins).
    changed_.wait_until(lock, until, [&] { return stopping_; });
  }
  if (pending_.empty()) return nullptr;
  std::shared_ptr<const UiFrame> f = std::move(pending_.front());
  pending_.pop_front();
  lock.unlock();
  changed_.notify_all();
  return f;
}

void ProjectorSink::run() {
  render();
  // Nothing renders any more (a failed output, a closed window): publish() must not wait.
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
    pending_.clear();
  }
  changed_.notify_all();
}

bool ProjectorSink::open() {
  try {
    output_->open();
    return true;
  } catch (const std::exception& e) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ok_ = false;
      detail_ = e.what();
    }
    std::cerr << options_.name << ": " << e.what() << "\n";
  }
  output_->close();
  return false;
}

void ProjectorSink::render() {
  if (!open()) return;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options_.rate_hz));
  Clock::time_point tick = Clock::now() + period;
  Clock::time_point window_start = Clock::now();
  std::uint64_t in_window = 0;
  for (;;) {
    std::shared_ptr<const UiFrame> frame = next(tick);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_ && pending_.empty() && !frame) break;
    }
    const Clock::time_point now = Clock::now();
    // A late tick is not caught up with a burst: the next one is a period from now.
    tick = std::max(tick + period, now);
    if (!frame) {
      output_->idle();
      if (output_->closed()) break;
      continue;
    }
    std::string detail;
    const bool ok = output_->show(renderer_.render(*frame), *frame, detail);
    ++shown_;
    ++in_window;
    std::lock_guard<std::mutex> lock(mutex_);
    if (!ok) {
      if (ok_) std::cerr << options_.name << ": " << detail << "\n";
      detail_ = detail;
    }
    ok_ = ok;
    if (now - window_start >= std::chrono::seconds(1)) {
      rate_seen_ = double(in_window) / std::chrono::duration<double>(now - window_start).count();
      window_start = now;
      in_window = 0;
    }
  }
  output_->close();
}

void ProjectorSink::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

}  // namespace cellguard::ui::projector
