#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "app/ui/projector/projector_renderer.hpp"
#include "app/ui/ui_frame.hpp"

namespace cellguard::ui::projector {

/// Where rendered projector images go. Every call comes from the sink's render thread, in the
/// order open(), show()/idle()..., close(); open() may throw (the sink reports it in health()).
class ProjectorOutput {
 public:
  virtual ~ProjectorOutput() = default;
  virtual void open() {}
  /// A new image of the snapshot `frame` (BGR, projector pixels). Returns false on a failure,
  /// with `detail` saying what.
  virtual bool show(const cv::Mat& image, const UiFrame& frame, std::string& detail) = 0;
  /// One render period passed without a new snapshot (a window keeps its events serviced).
  virtual void idle() {}
  /// True when the output wants to end (its window was closed).
  virtual bool closed() const { return false; }
  virtual void close() {}
};

/// PNGs DIR/NNNNNN.png (the snapshot's frame number, zero-padded to 6 digits); DIR is created.
class PngOutput : public ProjectorOutput {
 public:
  explicit PngOutput(std::filesystem::path dir);
  void open() override;
  bool show(const cv::Mat& image, const UiFrame& frame, std::string& detail) override;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

/// How a ProjectorSink paces itself.
struct SinkOptions {
  std::string name = "projector";  ///< for health() and messages, e.g. "projector:png:out/p"
  double rate_hz = 10.0;           ///< [Hz] render rate on the sink's own steady clock
  /// Render every snapshot (offline `process --frames`): publish() waits while `queue` snapshots
  /// are pending, so no frame is dropped. Only for runs without a robot: the live monitor keeps
  /// false (the newest snapshot wins, publish never waits). Once the output has failed to open
  /// or has closed, publish() drops snapshots instead of waiting.
  bool every_frame = false;
  std::size_t queue = 4;  ///< pending snapshots at most with every_frame
};

/// The projected table UI as an operator view: publish() only stores the snapshot (the newest
/// wins); the sink's own thread wakes at rate_hz on the steady clock (no vsync is assumed),
/// renders the newest snapshot it has not shown with a ProjectorRenderer and hands the image to
/// its output. The thread starts in the constructor and is joined in close().
class ProjectorSink : public UiSink {
 public:
  ProjectorSink(const calib::ProjectorResult& calibration, RenderOptions render,
                std::unique_ptr<ProjectorOutput> output, SinkOptions options);
  ~ProjectorSink() override;
  ProjectorSink(const ProjectorSink&) = delete;
  ProjectorSink& operator=(const ProjectorSink&) = delete;

  void publish(std::shared_ptr<const UiFrame> frame) override;
  /// The feed's snapshot rate: rate_hz, or unlimited with every_frame.
  double maxRateHz() const override;
  live::LinkHealth health() const override;
  void close() override;

  /// Snapshots rendered and handed to the output so far.
  std::uint64_t shown() const { return shown_.load(); }

 private:
  void run();
  bool open();
  void render();
  std::shared_ptr<const UiFrame> next(std::chrono::steady_clock::time_point until);

  ProjectorRenderer renderer_;
  std::unique_ptr<ProjectorOutput> output_;
  SinkOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::shared_ptr<const UiFrame>> pending_;
  bool stopping_ = false;
  bool running_ = true;  ///< the render thread still takes snapshots
  std::string detail_;
  bool ok_ = true;
  std::atomic<std::uint64_t> shown_{0};
  double rate_seen_ = 0.0;
  std::thread thread_;
};

}  // namespace cellguard::ui::projector
