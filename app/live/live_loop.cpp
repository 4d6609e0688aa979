#include "app/live/live_loop.hpp"

#include <cmath>
#include <iostream>

#include "app/dataset/dataset_writer.hpp"
#include "geometry/grid.hpp"

namespace cellguard::live {

using perception::SafetyState;

namespace {

/// Records hold the last 1000 to 2000 frames (about a minute) for the report; the rest is on disk.
constexpr std::size_t kMaxRecords = 1000;

std::optional<perception::BackgroundModel> loadBackground(const config::CellConfig& cell,
                                                          const LiveOptions& o) {
  if (!o.background) return std::nullopt;
  return perception::BackgroundModel::load(
      *o.background, geometry::WorkspaceGrid(cell.workspace.grid), cell.workspace.table_height,
      cell.workspace.max_height, perception::backgroundIdentity(config::monitorSetup(cell)));
}

/// What the monitor is given is what the files give back (the writer's µs precision).
perception::RobotState rounded(perception::RobotState r) {
  r.timestamp = dataset::roundMicro(r.timestamp);
  for (double& q : r.q) q = dataset::roundMicro(q);
  r.gripper = std::round(r.gripper * 10.0) / 10.0;
  return r;
}

}  // namespace

LiveLoop::LiveLoop(const config::CellConfig& cell, FrameSource& source,
                   std::vector<std::unique_ptr<RobotLink>>& links, const MonitorClock& clock,
                   LiveOptions options)
    : cell_(cell),
      source_(source),
      links_(links),
      clock_(clock),
      options_(std::move(options)),
      period_(1.0 / cell.cameras.at(0).rate_hz) {
  const int cameras = static_cast<int>(cell.cameras.size());
  if (source.cameraCount() < cameras) {
    throw std::runtime_error(source.health().name + " delivers " +
                             std::to_string(source.cameraCount()) + " camera(s), the cell has " +
                             std::to_string(cameras) +
                             ": give a cell with the cameras the source has");
  }
  for (auto& link : links_) {
    if (!joint_link_ && link->providesJoints()) joint_link_ = link.get();
  }
  // A controller that reads the permit obeys it, whatever the scenario or recording says.
  const bool obeys = joint_link_ != nullptr || source.robotObeys();
  if (!options_.record.empty()) {
    recorder_ = std::make_unique<Recorder>(options_.record, cell, "monitor", obeys);
    source.record(options_.record);
  }
  run::RunnerOptions r;
  r.out = options_.out;
  r.name = "monitor";
  r.source = source.health().name;
  r.video = options_.video;
  r.progress = false;
  r.key_frames = false;  // rendering them would stall the loop (and the heartbeat) for a period
  r.robot_obeys = obeys;
  r.max_records = kMaxRecords;
  r.deliver = [this](const perception::FrameResult& result) { return deliver(result, arrived_); };
  r.views = options_.views;
  r.view_context = [this] { return viewContext(); };
  runner_ = std::make_unique<run::Runner>(cell, loadBackground(cell, options_), std::move(r));
}

LiveLoop::~LiveLoop() {
  for (auto& link : links_) link->close();
}

double LiveLoop::now() const { return source_.unpaced() ? last_frame_time_ : clock_.now(); }

LiveResult LiveLoop::run() {
  perception::DepthFrame frame;
  while (!finished(now())) {
    pollLinks();
    const double t = now();
    const double deadline = have_frame_ ? std::min(next_tick_, t + period_) : t + period_;
    scratch_joints_.clear();
    const SourceStatus status = source_.next(deadline, frame, scratch_joints_);
    if (!joint_link_) {
      for (const auto& j : scratch_joints_) pending_joints_.push_back(rounded(j));
    }
    if (status == SourceStatus::kEnd) {
      stop_reason_ = "the source ended";
      break;
    }
    sourceHealth(status);
    if (status == SourceStatus::kFrame) {
      onFrame(frame, arrival(frame));
    } else {
      fireTicksUpTo(now());
      heartbeat(now());
    }
    report(false);
  }
  return shutdown();
}

void LiveLoop::sourceHealth(SourceStatus status) {
  const bool lost = status == SourceStatus::kDisconnected;
  if (status == SourceStatus::kTimeout || lost == source_lost_) return;
  source_lost_ = lost;
  const LinkHealth h = source_.health();
  const std::string what =
      lost ? "camera lost: " + h.name + (h.detail.empty() ? "" : " (" + h.detail + ")")
           : "camera back: " + h.name + "; HALT until ENABLE+GO";
  std::cerr << "monitor: " << what << "\n";
  dataset::LiveInput in;
  in.kind = dataset::LiveInput::Kind::kFault;
  in.after_frame = last_frame_;
  in.time = dataset::roundMicro(now());
  in.command.source = what;
  if (recorder_) recorder_->input(in);
  runner_->fault(last_frame_ < 0 ? 0 : static_cast<std::uint64_t>(last_frame_), in.time, what);
  if (lost) {  // whatever the watchdog says by the time it is back, the robot restarts by hand
    const perception::Command stop{perception::CommandKind::kStop, what};
    applyInput(&stop, now());
  }
}

SteadyTime LiveLoop::arrival(const perception::DepthFrame& frame) const {
  if (!source_.timestampIsArrival()) return std::chrono::steady_clock::now();
  return clock_.start() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(frame.timestamp));
}

bool LiveLoop::finished(double t) {
  if (options_.stop && options_.stop->load()) {
    stop_reason_ = "stopped by a signal";
    return true;
  }
  if (!options_.duration) return false;
  const double elapsed =
      source_.unpaced() ? (have_frame_ ? t - first_frame_time_ + period_ : 0.0) : t;
  if (elapsed + 1e-9 < *options_.duration) return false;
  stop_reason_ = "--duration reached";
  return true;
}

void LiveLoop::pollLinks() {
  std::string hold;
  for (auto& link : links_) {
    LinkInput in = link->poll();
    if (link.get() == joint_link_ && !in.joints.empty()) {
      source_.followRobot(in.joints);
      for (const auto& j : in.joints) pending_joints_.push_back(rounded(j));
    }
    for (const perception::Command& c : in.commands) applyInput(&c, now());
    if (hold.empty() && !in.hold.empty()) hold = in.hold;
  }
  if (options_.views) {
    for (const perception::Command& c : options_.views->takeCommands()) applyInput(&c, now());
  }
  if (hold != hold_) {
    std::cerr << "monitor: "
              << (hold.empty() ? "robot links fine again (restart with ENABLE+GO)"
                               : "robot may not move: " + hold)
              << "\n";
  }
  hold_ = hold;
  const SafetyState s = runner_->monitor().state();
  if (!hold_.empty() && s != SafetyState::kStop && s != SafetyState::kFault) {
    const perception::Command stop{perception::CommandKind::kStop, hold_};
    applyInput(&stop, now());
  }
}

void LiveLoop::applyInput(const perception::Command* command, double time) {
  dataset::LiveInput in;
  in.kind = command ? dataset::LiveInput::Kind::kCommand : dataset::LiveInput::Kind::kTick;
  in.after_frame = last_frame_;
  in.time = dataset::roundMicro(time);
  if (command) in.command = *command;
  if (recorder_) recorder_->input(in);
  if (command) {
    runner_->command(*command, in.time);
  } else {
    runner_->tick(in.time);
  }
  heartbeat(in.time);
}

void LiveLoop::fireTicksUpTo(double time) {
  while (have_frame_ && next_tick_ <= time) {
    applyInput(nullptr, next_tick_);
    next_tick_ += period_;
  }
}

void LiveLoop::onFrame(perception::DepthFrame& frame, SteadyTime arrived) {
  frame.timestamp = dataset::roundMicro(frame.timestamp);
  frame.camera = 0;
  if (have_frame_) {
    while (next_tick_ < frame.timestamp) {  // the watchdog periods this frame comes after
      applyInput(nullptr, next_tick_);
      next_tick_ += period_;
    }
  } else {
    first_frame_time_ = frame.timestamp;
  }
  pollLinks();  // the readings that arrived while the source waited for this frame
  feedJoints(frame.timestamp);
  arrived_ = arrived;
  const perception::FrameSet& more = source_.moreFrames();
  const size_t others = cell_.cameras.size() - 1;  // the source may have more than the cell
  if (others == 0) {
    runner_->process(frame, latest_joint_);  // deliver() keeps the result's reasons and distance
  } else {
    set_.assign(1, frame);
    const size_t n = std::min(others, more.size());
    set_.insert(set_.end(), more.begin(), more.begin() + static_cast<std::ptrdiff_t>(n));
    for (perception::DepthFrame& f : set_) f.timestamp = dataset::roundMicro(f.timestamp);
    runner_->process(set_, latest_joint_);
  }
  fps_.add(clock_.now());
  ++frames_;
  if (recorder_ && others == 0) recorder_->frame(frame);
  if (recorder_ && others > 0) recorder_->frames(set_);
  last_frame_ = static_cast<std::int64_t>(frame.index);
  last_frame_time_ = frame.timestamp;
  have_frame_ = true;
  next_tick_ = frame.timestamp + 1.5 * period_;
  source_.decided(mayMove());
}

void LiveLoop::feedJoints(double up_to) {
  while (!pending_joints_.empty() && pending_joints_.front().timestamp <= up_to) {
    const perception::RobotState& j = pending_joints_.front();
    // Arrived after a newer frame was processed, or in the same microsecond as the reading
    // before it (a controller's burst at connection): the monitor never sees it, so that the
    // readings it sees, and joints.csv, stay in strictly increasing time.
    if ((have_frame_ && j.timestamp <= last_frame_time_) || j.timestamp <= last_joint_time_) {
      ++late_joints_;
    } else {
      if (recorder_) recorder_->joint(j);
      runner_->addJoint(j);
      latest_joint_ = j;
      last_joint_time_ = j.timestamp;
    }
    pending_joints_.pop_front();
  }
}

bool LiveLoop::mayMove() const {
  return hold_.empty() && !source_lost_ && runner_->monitor().state() == SafetyState::kRun;
}

SafetyState LiveLoop::state() const {
  return source_lost_ ? SafetyState::kFault : runner_->monitor().state();
}

Decision LiveLoop::decision(double time, double speed_fraction) {
  Decision d;
  d.seq = ++seq_;
  d.frame = last_frame_ < 0 ? 0 : static_cast<std::uint64_t>(last_frame_);
  d.time = time;
  d.frame_time = have_frame_ ? last_frame_time_ : -1.0;
  d.state = state();
  d.may_move = mayMove();
  d.speed_fraction = d.may_move ? speed_fraction : 0.0;
  d.min_distance = last_min_distance_;
  d.reason_list = last_reasons_;
  for (perception::Reason r : last_reasons_) d.reasons |= reasonBit(r);
  d.monitor = &runner_->monitor();
  return d;
}

double LiveLoop::deliver(const perception::FrameResult& r, SteadyTime arrived) {
  // The decision is about this frame (deliver runs inside Runner::process).
  last_frame_ = static_cast<std::int64_t>(r.frame);
  last_frame_time_ = r.timestamp;
  have_frame_ = true;
  last_reasons_ = r.halt_reasons;
  last_min_distance_ = std::isfinite(r.min_distance) ? r.min_distance : -1.0;
  last_speed_fraction_ = r.speed_fraction;
  SteadyTime sent = std::chrono::steady_clock::now();
  const Decision d = decision(r.timestamp, r.speed_fraction);
  for (auto& link : links_) {
    const SteadyTime t = link->send(d);
    if (t != SteadyTime{} && t > sent) sent = t;
  }
  const double ms = std::chrono::duration<double, std::milli>(sent - arrived).count();
  latency_.add(ms);
  last_latency_ms_ = ms;
  return ms;
}

void LiveLoop::heartbeat(double time) {
  source_.decided(mayMove());
  const Decision d = decision(time, last_speed_fraction_);
  for (auto& link : links_) link->send(d);
}

ui::UiContext LiveLoop::viewContext() {
  ui::UiContext c;
  c.frame = last_frame_ < 0 ? 0 : static_cast<std::uint64_t>(last_frame_);
  c.time = have_frame_ ? last_frame_time_ : now();
  c.state = state();
  for (perception::Reason r : last_reasons_) c.reasons.push_back(perception::toString(r));
  if (!hold_.empty()) c.reasons.push_back(hold_);
  if (source_lost_) c.reasons.push_back("camera lost");
  c.min_distance = last_min_distance_;
  c.speed_fraction = mayMove() ? last_speed_fraction_ : 0.0;
  const run::Stats lat = latency_.stats();
  c.latency_ms = last_latency_ms_;
  c.latency_p50_ms = lat.median;
  c.latency_p99_ms = lat.p99;
  c.fps = fps_.rate(clock_.now());
  c.camera = source_.health();
  for (const auto& link : links_) c.links.push_back(link->health());
  return c;
}

LiveStatus LiveLoop::status() {
  LiveStatus s;
  s.time = now();
  s.unix_time =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  s.state = perception::toString(state());
  for (perception::Reason r : last_reasons_) s.reasons.push_back(perception::toString(r));
  if (!hold_.empty()) s.reasons.push_back(hold_);
  s.learning = runner_->monitor().learning();
  s.fps = fps_.rate(clock_.now());
  s.frames = frames_;
  s.halts = runner_->counts().halts;
  s.faults = runner_->counts().faults;
  s.latency_ms = latency_.stats();
  s.speed_fraction = mayMove() ? last_speed_fraction_ : 0.0;
  s.min_distance = last_min_distance_;
  s.rss_mb = residentMemoryMb();
  s.source = source_.health();
  for (const auto& link : links_) s.links.push_back(link->health());
  if (options_.views) s.views = options_.views->health();
  return s;
}

void LiveLoop::report(bool force) {
  const SteadyTime t = std::chrono::steady_clock::now();
  if (!force && t - last_report_ < std::chrono::seconds(1)) return;
  last_report_ = t;
  const LiveStatus s = status();
  if (!options_.status.empty() && !writeStatusFile(options_.status, s) && !status_warned_) {
    status_warned_ = true;
    std::cerr << "monitor: cannot write " << options_.status.string() << "\n";
  }
  if (options_.progress) std::cerr << progressLine(s) << "\n";
}

LiveResult LiveLoop::shutdown() {
  for (auto& link : links_) link->close();   // the robot is told to stop first
  if (options_.views) runner_->showViews();  // the state the robot was left in
  LiveResult result;
  result.stop_reason = stop_reason_;
  result.late_joints = late_joints_;
  result.latency_ms = latency_.stats();
  report(true);
  runner_->setLatency(result.latency_ms);
  result.summary = runner_->finish({});
  if (recorder_) recorder_->finish(result.summary.duration_s);
  return result;
}

}  // namespace cellguard::live
