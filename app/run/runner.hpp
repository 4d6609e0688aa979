#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/run/cluster_log.hpp"
#include "app/run/evaluation.hpp"
#include "app/run/event_log.hpp"
#include "app/run/frame_log.hpp"
#include "app/run/overlay.hpp"
#include "app/run/report_html.hpp"
#include "app/run/summary.hpp"
#include "app/ui/ui_feed.hpp"
#include "config/cell_config.hpp"
#include "perception/monitor.hpp"

namespace cellguard::run {

/// What a run writes besides events.jsonl, frames.csv, clusters.csv, summary.json, report.html
/// and background.bt.
struct RunnerOptions {
  std::filesystem::path out;  ///< output folder (created)
  std::string name;           ///< run name for the report and progress lines
  std::string source;         ///< dataset or scenario, for the report
  bool frame_pngs = false;    ///< frames/NNNNNN.png: an overlay of every frame
  /// overlay.webm (VP8) or overlay.mp4 (H.264), whichever OpenCV's FFmpeg backend can write
  /// here (browserVideoFormat()); when neither, the overlays go to frames/NNNNNN.png instead.
  bool video = true;
  bool progress = true;  ///< a progress line on stderr every few seconds
  /// keyframes/NNNNNN.png at the first HALT and at each other event, for the report. The live
  /// monitor turns them off: rendering one takes longer than a frame period.
  bool key_frames = true;
  /// The robot stops when this monitor says so (live, closed loop, a recording made under
  /// cellguard). False for an open-loop recording: MonitorSetup::robot_obeys.
  bool robot_obeys = true;
  /// Called after a frame's events and row are written, before the next frame (tests).
  std::function<void(const perception::FrameResult&)> on_frame;
  /// Called with each frame's result right after the monitor made it, before anything is
  /// logged: the live loop sends the decision to the robot here. Returns the frame's latency
  /// [ms] (arrival to the permit leaving), written to frames.csv; NaN: none (offline).
  std::function<double(const perception::FrameResult&)> deliver;
  /// 0: keep every frame's record (offline runs). Otherwise the summary is kept as running
  /// totals (RunningSummary) and only about the latest `max_records` records stay in memory
  /// for the report's plots, so that a run of hours has flat memory; frames.csv has them all.
  std::size_t max_records = 0;
  /// The operator views (projected UI, web dashboard): given a snapshot after each frame is
  /// logged and after each tick or command with events, when one is due. Not owned; null: none.
  ui::UiFeed* views = nullptr;
  /// What the views show beside the monitor (links, latency); default: the latest frame's
  /// state, reasons and distance (offline runs).
  std::function<ui::UiContext()> view_context;
};

/// The per-frame loop around one Monitor: feeds it joint readings and frames, writes every
/// event (flushed) and frames.csv row before it returns, keeps the records, renders overlays,
/// and at finish() writes summary.json, report.html and the background. No simulator
/// dependency: offline processing, scenario runs and the live monitor all use it.
class Runner {
 public:
  /// Throws std::invalid_argument for a monitor setup it refuses, std::runtime_error when
  /// the output folder cannot be written.
  Runner(const config::CellConfig& cell, std::optional<perception::BackgroundModel> background,
         RunnerOptions options);
  ~Runner();

  void addJoint(const perception::RobotState& reading);
  /// Processes one frame and logs it. The result stays valid until the next call.
  const perception::FrameResult& process(const perception::DepthFrame& frame,
                                         const perception::RobotState& robot);
  /// The same for the frames of one moment from several cameras (perception::FrameSet).
  const perception::FrameResult& process(const perception::FrameSet& frames,
                                         const perception::RobotState& robot);
  /// The watchdog between frames (a gap in delivery); logs the events it causes. Returns them.
  std::vector<perception::Event> tick(double now);
  /// Records a frame that was not processed (bad input, --keep-going): a fault event and a
  /// skipped frames.csv row. The monitor's state holds.
  void skip(std::uint64_t frame, double time, const std::string& message);
  /// A fault event that is not a frame (a timeline problem).
  void fault(std::uint64_t frame, double time, const std::string& message);
  /// A command from an input other than the table buttons (a PLC, a robot link, a UI);
  /// logs the events it causes. Returns them.
  std::vector<perception::Event> command(const perception::Command& command, double now);
  /// The live decision latency, for summary.json (set before finish()).
  void setLatency(const Stats& latency_ms) { summary_.latency_ms = latency_ms; }
  /// Hands the views a snapshot now, whether one is due or not (the end of a run).
  void showViews();
  /// Halts, faults and the other event counts so far.
  const RunSummary& counts() const { return summary_; }

  bool robotMayMove() const { return monitor_->state() == perception::SafetyState::kRun; }
  const perception::Monitor& monitor() const { return *monitor_; }
  const std::vector<FrameRecord>& records() const { return records_; }

  /// Saves the background (when learnt), evaluates against `truth` when not empty, writes
  /// summary.json and report.html. Returns the summary.
  RunSummary finish(const std::vector<TruthSample>& truth);

 private:
  /// Delivers, shows and logs last_, the result process() just got.
  const perception::FrameResult& logged();
  void logEvents(const std::vector<perception::Event>& events, const perception::FrameResult* r);
  /// Adds an event to the report's list, with an overlay of `r` when there is one.
  void reportEvent(std::uint64_t frame, double time, EventKind kind, const std::string& label,
                   const perception::FrameResult* r);
  /// Gives the views a snapshot when one is due; `r` null between frames.
  void updateViews(const perception::FrameResult* r, bool force = false);
  ui::UiContext offlineContext() const;
  void openVideo();
  std::string videoFile() const;
  void overlays(const perception::FrameResult& r);
  void progress(std::uint64_t frame, double time);
  void keep(const FrameRecord& record);

  config::CellConfig cell_;
  perception::MonitorSetup setup_;
  RunnerOptions options_;
  std::unique_ptr<perception::Monitor> monitor_;
  EventLog events_;
  FrameLog frames_;
  ClusterLog clusters_;
  OverlayVideo video_;
  std::vector<FrameRecord> records_;
  std::vector<ReportEvent> report_events_;
  int key_frames_ = 0;
  std::optional<VideoFormat> video_format_;
  std::string video_note_;
  std::vector<std::pair<double, double>> video_anchors_;  // see ReportContext
  double last_video_time_ = 0.0;
  RunSummary summary_;
  RunningSummary running_;
  bool first_halt_ = true;
  perception::FrameResult last_;
  std::chrono::steady_clock::time_point start_, last_progress_;
};

}  // namespace cellguard::run
