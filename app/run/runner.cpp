#include "app/run/runner.hpp"

#include <cmath>
#include <iostream>

#include "app/dataset/dataset_writer.hpp"
#include "app/run/report_format.hpp"

namespace cellguard::run {
namespace fs = std::filesystem;
using perception::SafetyState;

namespace {

constexpr int kMaxKeyFrames = 60;
constexpr size_t kMaxReportEvents = 1000;
constexpr int kVideoScale = 2;  // video pixels per grid cell
constexpr size_t kMaxVideoAnchors = 10000;

perception::MonitorSetup setupFor(const config::CellConfig& cell, bool robot_obeys) {
  perception::MonitorSetup s = config::monitorSetup(cell);  // every camera, fused
  s.robot_obeys = robot_obeys;
  return s;
}

fs::path prepared(const fs::path& out) {
  fs::create_directories(out);
  return out;
}

}  // namespace

Runner::Runner(const config::CellConfig& cell, std::optional<perception::BackgroundModel> bg,
               RunnerOptions options)
    : cell_(cell),
      setup_(setupFor(cell, options.robot_obeys)),
      options_(std::move(options)),
      monitor_(std::make_unique<perception::Monitor>(setup_, std::move(bg))),
      events_(prepared(options_.out) / "events.jsonl"),
      frames_(options_.out / "frames.csv"),
      clusters_(options_.out / "clusters.csv"),
      running_(1.0 / setup_.camera.rate_hz),
      start_(std::chrono::steady_clock::now()),
      last_progress_(start_) {
  summary_.name = options_.name;
  fs::remove_all(options_.out / "keyframes");
  fs::create_directories(options_.out / "keyframes");
  openVideo();
  if (options_.frame_pngs) fs::create_directories(options_.out / "frames");
  // Bounded runs keep their records in one allocation: no growth and no reallocation churn.
  if (options_.max_records > 0) records_.reserve(2 * options_.max_records);
}

Runner::~Runner() = default;

std::string Runner::videoFile() const {
  return "overlay" + (video_format_ ? video_format_->extension : std::string(".webm"));
}

void Runner::addJoint(const perception::RobotState& reading) { monitor_->addRobotState(reading); }

void Runner::openVideo() {
  if (!options_.video) {
    video_note_ = "No overlay video was written: video was turned off for this run.";
    return;
  }
  video_format_ = browserVideoFormat();
  if (video_format_) return;
  options_.video = false;
  options_.frame_pngs = true;
  video_note_ =
      "OpenCV's FFmpeg backend in this build can write neither WebM (VP8) nor MP4 (H.264), so "
      "there is no video: every frame's overlay is in frames/NNNNNN.png instead.";
  std::cerr << options_.name << ": " << video_note_ << "\n";
}

void Runner::reportEvent(std::uint64_t frame, double time, EventKind kind, const std::string& label,
                         const perception::FrameResult* r) {
  if (report_events_.size() >= kMaxReportEvents) return;
  ReportEvent e{frame, time, reportGroup(kind), label, "", std::nan("")};
  if (options_.video && video_.isOpen()) {
    // An event of a frame comes before that frame is written; others after the last one.
    const double index = static_cast<double>(video_.frames()) + (r ? 0.5 : -0.5);
    e.video_s = std::max(0.0, index) / setup_.camera.rate_hz;
  } else if (options_.video && r) {
    e.video_s = 0.5 / setup_.camera.rate_hz;  // the first frame opens the video
  }
  if (r && options_.key_frames && key_frames_ < kMaxKeyFrames) {
    ++key_frames_;
    e.png = "keyframes/" + dataset::DatasetWriter::stem(r->frame) + ".png";
    writePng(options_.out / e.png, renderOverlay(*monitor_, setup_, *r));
  }
  report_events_.push_back(std::move(e));
}

void Runner::logEvents(const std::vector<perception::Event>& events,
                       const perception::FrameResult* r) {
  for (const perception::Event& e : events) {
    const EventKind kind = events_.write(e);
    summary_.halts += kind == EventKind::kHalt ? 1 : 0;
    summary_.confirm_requests += kind == EventKind::kConfirmRequest ? 1 : 0;
    summary_.button_presses += kind == EventKind::kButton ? 1 : 0;
    summary_.faults += kind == EventKind::kFault ? 1 : 0;
    if (kind == EventKind::kTransition) continue;
    std::string what = std::string(toString(kind)) + ": " + perception::toString(e.reason) +
                       (e.detail.empty() ? "" : " (" + e.detail + ")");
    if (kind == EventKind::kHalt && first_halt_) {
      first_halt_ = false;
      what = "first " + what;
    }
    reportEvent(e.frame, e.time, kind, what, r);
  }
}

void Runner::overlays(const perception::FrameResult& r) {
  if (options_.frame_pngs) {
    writePng(options_.out / "frames" / (dataset::DatasetWriter::stem(r.frame) + ".png"),
             renderOverlay(*monitor_, setup_, r));
  }
  if (!options_.video) return;
  // Two pixels per cell: the encoder's time per frame and the file grow with the pixels, and
  // the banner stays readable.
  const cv::Mat img = renderOverlay(*monitor_, setup_, r, kVideoScale);
  if (!video_.isOpen() &&
      !video_.open(options_.out / videoFile(), *video_format_, img.size(), setup_.camera.rate_hz)) {
    options_.video = false;
    video_note_ = "OpenCV could not open " + videoFile() + " for writing; no video.";
    std::cerr << options_.name << ": " << video_note_ << "\n";
    return;
  }
  const double period = 1.0 / setup_.camera.rate_hz;
  const bool gap = video_.frames() == 0 || r.timestamp - last_video_time_ > 1.5 * period;
  if (gap && video_anchors_.size() < kMaxVideoAnchors) {
    video_anchors_.emplace_back(r.timestamp, static_cast<double>(video_.frames()) * period);
  }
  last_video_time_ = r.timestamp;
  video_.write(img);
}

const perception::FrameResult& Runner::process(const perception::DepthFrame& frame,
                                               const perception::RobotState& robot) {
  last_ = monitor_->process(frame, robot);
  return logged();
}

const perception::FrameResult& Runner::process(const perception::FrameSet& frames,
                                               const perception::RobotState& robot) {
  last_ = monitor_->process(frames, robot);
  return logged();
}

const perception::FrameResult& Runner::logged() {
  const double latency = options_.deliver ? options_.deliver(last_) : std::nan("");
  // The views right after the robot: a halt's key frame (written in logEvents) takes tens of
  // ms, which the operator would otherwise wait for on the screen.
  updateViews(&last_);
  logEvents(last_.events, &last_);
  FrameRecord record = recordOf(last_);
  record.latency_ms = latency;
  frames_.write(record);
  keep(record);
  clusters_.write(last_);
  overlays(last_);
  progress(last_.frame, last_.timestamp);
  if (options_.on_frame) options_.on_frame(last_);
  return last_;
}

void Runner::keep(const FrameRecord& record) {
  running_.add(record);
  records_.push_back(record);
  const std::size_t cap = options_.max_records;
  if (cap > 0 && records_.size() >= 2 * cap) {
    records_.erase(records_.begin(), records_.end() - static_cast<std::ptrdiff_t>(cap));
  }
}

std::vector<perception::Event> Runner::tick(double now) {
  std::vector<perception::Event> events = monitor_->tick(now);
  logEvents(events, nullptr);
  if (options_.views && !events.empty()) {
    options_.views->addEvents(events);
    updateViews(nullptr);
  }
  return events;
}

std::vector<perception::Event> Runner::command(const perception::Command& command, double now) {
  std::vector<perception::Event> events = monitor_->command(command, now);
  logEvents(events, nullptr);
  if (options_.views) {
    options_.views->addEvents(events);
    updateViews(nullptr);
  }
  return events;
}

void Runner::showViews() { updateViews(nullptr, true); }

void Runner::updateViews(const perception::FrameResult* r, bool force) {
  if (!options_.views) return;
  const auto context = [this] {
    return options_.view_context ? options_.view_context() : offlineContext();
  };
  options_.views->update(*monitor_, r, context, force);
}

ui::UiContext Runner::offlineContext() const {
  ui::UiContext c;
  c.frame = last_.frame;
  c.time = last_.timestamp;
  c.state = monitor_->state();
  for (perception::Reason reason : last_.halt_reasons)
    c.reasons.push_back(perception::toString(reason));
  c.min_distance = std::isfinite(last_.min_distance) ? last_.min_distance : -1.0;
  c.speed_fraction = last_.speed_fraction;
  c.camera.name = options_.source;
  c.camera.connected = true;
  return c;
}

void Runner::fault(std::uint64_t frame, double time, const std::string& message) {
  events_.writeFault(frame, time, monitor_->state(), message);
  ++summary_.faults;
  reportEvent(frame, time, EventKind::kFault, "fault: " + message, nullptr);
}

void Runner::skip(std::uint64_t frame, double time, const std::string& message) {
  events_.writeFault(frame, time, monitor_->state(), message);
  ++summary_.faults;
  reportEvent(frame, time, EventKind::kFault, "skipped: " + message, nullptr);
  FrameRecord r;
  r.index = frame;
  r.timestamp = time;
  r.skipped = true;
  r.state = monitor_->state();
  r.halt = !robotMayMove();
  r.min_distance = std::numeric_limits<double>::infinity();
  frames_.write(r);
  keep(r);
}

void Runner::progress(std::uint64_t frame, double time) {
  const auto now = std::chrono::steady_clock::now();
  if (!options_.progress || now - last_progress_ < std::chrono::seconds(3)) return;
  last_progress_ = now;
  std::cerr << options_.name << ": frame " << frame << " (t = " << fmt::fixed(time, 2) << " s), "
            << perception::toString(monitor_->state()) << ", " << summary_.halts << " halts, "
            << summary_.faults << " faults\n";
}

RunSummary Runner::finish(const std::vector<TruthSample>& truth) {
  const double period = 1.0 / setup_.camera.rate_hz;
  if (!monitor_->learning()) monitor_->saveBackground(options_.out / "background.bt");
  if (options_.max_records > 0) {
    running_.fill(summary_);
  } else {
    summarise(records_, period, summary_);
  }
  if (!truth.empty()) {
    summary_.truth = evaluate(decisionsOf(records_), truth, period, summary_.duration_s);
  }
  summary_.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  writeSummary(options_.out / "summary.json", summary_);
  ReportContext context;
  context.cell = cell_.name;
  context.source = options_.source;
  context.robot_margin = setup_.zones.robot_margin;
  context.danger_margin = setup_.zones.danger_margin;
  context.period = period;
  if (options_.video && video_.isOpen()) {
    context.video = videoFile();
    context.video_mime = video_format_->mime;
    context.video_anchors = video_anchors_;
    video_.close();
  } else {
    context.video_note = video_note_.empty() ? "No frame was written to a video." : video_note_;
  }
  writeReport(options_.out / "report.html", summary_, records_, report_events_, context);
  return summary_;
}

}  // namespace cellguard::run
