#include "app/run/runner.hpp"

#include <cmath>
#include <iostream>

#include "app/dataset/dataset_writer.hpp"

namespace cellguard::run {
namespace fs = std::filesystem;
using perception::SafetyState;

namespace {

constexpr size_t kMaxKeyFrames = 60;

perception::MonitorSetup setupFor(const config::CellConfig& cell, bool robot_obeys) {
  perception::MonitorSetup s = config::monitorSetup(cell, 0);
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
  if (options_.frame_pngs) fs::create_directories(options_.out / "frames");
  // Bounded runs keep their records in one allocation: no growth and no reallocation churn.
  if (options_.max_records > 0) records_.reserve(2 * options_.max_records);
}

Runner::~Runner() = default;

void Runner::addJoint(const perception::RobotState& reading) { monitor_->addRobotState(reading); }

void Runner::keyFrame(const perception::FrameResult& r, const std::string& label) {
  if (!options_.key_frames || keys_.size() >= kMaxKeyFrames) return;
  const std::string png = "keyframes/" + dataset::DatasetWriter::stem(r.frame) + ".png";
  writePng(options_.out / png, renderOverlay(*monitor_, setup_, r));
  keys_.push_back({r.frame, r.timestamp, label, png});
}

void Runner::logEvents(const std::vector<perception::Event>& events,
                       const perception::FrameResult* r) {
  for (const perception::Event& e : events) {
    const EventKind kind = events_.write(e);
    summary_.halts += kind == EventKind::kHalt ? 1 : 0;
    summary_.confirm_requests += kind == EventKind::kConfirmRequest ? 1 : 0;
    summary_.button_presses += kind == EventKind::kButton ? 1 : 0;
    summary_.faults += kind == EventKind::kFault ? 1 : 0;
    if (!r) continue;
    const std::string what = std::string(toString(kind)) + ": " + perception::toString(e.reason) +
                             (e.detail.empty() ? "" : " (" + e.detail + ")");
    if (kind == EventKind::kHalt && first_halt_) {
      first_halt_ = false;
      keyFrame(*r, "first " + what);
    } else if (kind != EventKind::kHalt && kind != EventKind::kTransition) {
      keyFrame(*r, what);
    }
  }
}

void Runner::overlays(const perception::FrameResult& r) {
  if (!options_.frame_pngs && !options_.video) return;
  const cv::Mat img = renderOverlay(*monitor_, setup_, r);
  if (options_.frame_pngs) {
    writePng(options_.out / "frames" / (dataset::DatasetWriter::stem(r.frame) + ".png"), img);
  }
  if (options_.video && !video_.isOpen() &&
      !video_.open(options_.out / "overlay.avi", img.size(), setup_.camera.rate_hz)) {
    options_.video = false;
    std::cerr << options_.name << ": OpenCV cannot write overlay.avi here; no video\n";
  }
  video_.write(img);
}

const perception::FrameResult& Runner::process(const perception::DepthFrame& frame,
                                               const perception::RobotState& robot) {
  last_ = monitor_->process(frame, robot);
  const double latency = options_.deliver ? options_.deliver(last_) : std::nan("");
  logEvents(last_.events, &last_);
  FrameRecord record = recordOf(last_);
  record.latency_ms = latency;
  frames_.write(record);
  keep(record);
  clusters_.write(last_);
  overlays(last_);
  progress(frame.index, frame.timestamp);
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

void Runner::tick(double now) { logEvents(monitor_->tick(now), nullptr); }

std::vector<perception::Event> Runner::command(const perception::Command& command, double now) {
  std::vector<perception::Event> events = monitor_->command(command, now);
  logEvents(events, nullptr);
  return events;
}

void Runner::fault(std::uint64_t frame, double time, const std::string& message) {
  events_.writeFault(frame, time, monitor_->state(), message);
  ++summary_.faults;
}

void Runner::skip(std::uint64_t frame, double time, const std::string& message) {
  fault(frame, time, message);
  FrameRecord r;
  r.index = frame;
  r.timestamp = time;
  r.skipped = true;
  r.state = monitor_->state();
  r.halt = !robotMayMove();
  r.min_distance = std::numeric_limits<double>::infinity();
  frames_.write(r);
  keep(r);
  if (keys_.size() < kMaxKeyFrames) keys_.push_back({frame, time, "skipped: " + message, ""});
}

void Runner::progress(std::uint64_t frame, double time) {
  const auto now = std::chrono::steady_clock::now();
  if (!options_.progress || now - last_progress_ < std::chrono::seconds(3)) return;
  last_progress_ = now;
  std::cerr << options_.name << ": frame " << frame << " (t = " << time << " s), "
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
  ReportContext context{cell_.name, options_.source, setup_.zones.robot_margin,
                        setup_.zones.danger_margin, options_.video ? "overlay.avi" : ""};
  writeReport(options_.out / "report.html", summary_, records_, keys_, context);
  return summary_;
}

}  // namespace cellguard::run
