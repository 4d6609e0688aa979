#include "perception/monitor.hpp"

#include <cmath>
#include <stdexcept>

#include "geometry/identity.hpp"
#include "geometry/robot_hull.hpp"
#include "perception/lap_timer.hpp"
#include "perception/monitor_impl.hpp"

namespace cellguard::perception {

namespace {

MonitorSetup checked(const MonitorSetup& s) {
  const double padding = selfFilterPadding(s.monitor.self_filter, s.monitor.fail_safe);
  if (!(padding <= s.zones.robot_margin)) {
    throw std::invalid_argument(
        "monitor: self-filter padding " + std::to_string(padding) +
        " m (base_padding + max_body_speed * max_joint_skew) exceeds zones.robot_margin " +
        std::to_string(s.zones.robot_margin) + " m; padded body parts would leave Z_r");
  }
  if (!(s.camera.rate_hz > 0.0)) throw std::invalid_argument("monitor: camera rate must be > 0");
  return s;
}

// The speed-and-separation terms that do not change from frame to frame.
std::optional<SpeedSeparationInput> ssmInput(const MonitorSetup& s) {
  if (s.separation.mode != ZoneMode::kSpeedSeparation) return std::nullopt;
  SeparationInputs in;
  in.robot = s.robot;
  in.detection = s.detection;
  in.cell_size = s.grid.cell_size;
  in.frame_period = 1.0 / s.camera.rate_hz;
  in.robot_margin = s.zones.robot_margin;
  in.danger_margin = s.zones.danger_margin;
  const SeparationReport report = requiredSeparation(s.separation, in);
  SpeedSeparationInput pair;
  pair.human_speed = s.separation.approach_speed;
  pair.reaction_time = report.reaction_time;
  pair.deceleration = s.separation.deceleration;
  pair.intrusion = report.intrusion;
  pair.uncertainty = s.separation.position_uncertainty;
  return pair;
}

ButtonPanel makePanel(const geometry::WorkspaceGrid& grid, const MonitorSetup& s) {
  std::vector<std::string> names;
  std::vector<ButtonConfig> buttons;
  for (const auto& b : s.buttons) {
    names.push_back(b.name);
    buttons.push_back(b.button);
  }
  return ButtonPanel(grid, names, buttons);
}

}  // namespace

Monitor::Impl::Impl(const MonitorSetup& s, std::optional<BackgroundModel> background)
    : setup(checked(s)),
      grid(setup.grid),
      cameras(setup, grid),
      self_filter(
          grid, perception::selfFilterPadding(setup.monitor.self_filter, setup.monitor.fail_safe)),
      panel(makePanel(grid, setup)),
      robot(setup, grid),
      changes(setup, grid),
      scene(setup, grid),
      regions(setup, grid),
      model(setup, grid, std::move(background)),
      ssm(ssmInput(setup)) {
  // Validates the zone config before the first frame.
  geometry::computeZones(grid, geometry::RobotModel(setup.robot).bodyAt({}), setup.zones);
  const size_t cells = static_cast<size_t>(grid.size());
  current.height.assign(cells, NAN);
  current.hidden.assign(cells, 0);
  current.occluded.assign(cells, 0);
  if (model.ready()) cameras.setBackground(model.model());
}

bool Monitor::Impl::admit(const DepthFrame* const* frames, std::size_t n, const RobotState& reading,
                          FrameFacts& facts, FrameResult& r) {
  robot.addReading(reading);
  const bool fused = cameras.admit(frames, n, facts, machine, r);
  if (!memory.announced) {
    machine.note(Reason::kStartup, r.frame, r.timestamp, "halted until ENABLE+GO", r.events);
    memory.announced = true;
  }
  if (!fused) return false;
  std::string detail;
  if (const std::optional<Reason> why = robot.poseAt(r.timestamp, detail)) {
    facts.not_evaluated = why;
    facts.not_evaluated_detail = "frame " + std::to_string(r.frame) + ": " + detail;
    return false;
  }
  r.joint_skew = robot.skew();
  return cameras.posesAt(robot, facts);
}

void Monitor::Impl::learn(FrameResult& r) {
  const std::optional<geometry::Mask> rest =
      model.learn(current, robot.movedLastFrame(), r.frame, r.timestamp, machine, r);
  if (!model.ready()) return;
  cameras.setBackground(model.model());
  if (rest) robot.addRestFootprint(*rest, r.timestamp);
}

void Monitor::Impl::absorbRobotsDoing(FrameResult& r) {
  // Only in a frame where nothing else is going on: a HALT reason anywhere may mean a person.
  if (!memory.judgement.halt_reasons.empty()) return;
  accept_cells.clear();
  accept_heights.clear();
  const ChangeClusters& clusters = changes.clusters;
  for (int k = 0; k < clusters.count; ++k) {
    if (memory.judgement.outcomes[static_cast<size_t>(k)] != RegionOutcome::kRobotsDoing) continue;
    for (int i = clusters.start[static_cast<size_t>(k)];
         i < clusters.start[static_cast<size_t>(k) + 1]; ++i) {
      const int cell = clusters.cells[static_cast<size_t>(i)];
      accept_cells.push_back(cell);
      accept_heights.push_back(current.height[static_cast<size_t>(cell)]);
      robot.settle(cell);
    }
  }
  settleFootprints(r.timestamp);
  model.accept(accept_cells, accept_heights, cameras);
  r.model_cells_updated += static_cast<int>(accept_cells.size());
}

void Monitor::Impl::settleFootprints(double t) {
  // What the resting arm hid while learning, and where it set an object down or picked one up,
  // once the arm and its shadow have left it: each cell the camera now
  // sees at one height (within still_tolerance) for release_settle, outside the robot's own zone
  // and outside any cluster, has shown what is there, and the model takes it (the table the
  // model assumed, or a part the arm hid), as it takes a cluster there at once. This settles
  // pieces too thin to form a cluster (the edge of the arm's shadow, moving a cell at a time);
  // left alone, they grow into a cluster after the footprint has gone and halt the robot for a
  // change nobody made. Cells of a cluster are that cluster's to judge; cells in the robot's own
  // zone may be the arm itself. The footprint cell ends release_settle after it settled.
  const ChangeClusters& clusters = changes.clusters;
  const size_t cells = changes.changed.size();
  in_cluster.resize(cells, 0);
  uncovered_since.resize(cells, -1.0);
  uncovered_height.resize(cells, 0.0f);
  for (const int cell : clusters.cells) in_cluster[static_cast<size_t>(cell)] = 1;
  const ConfirmConfig& still = setup.monitor.confirm;
  for (const int cell : robot.footprintList()) {
    const size_t i = static_cast<size_t>(cell);
    if (!robot.waiting(cell)) continue;
    double& since = uncovered_since[i];
    const float h = current.height[i];
    if (!current.known(cell) || in_cluster[i] || robot.inOwnZone(cell)) {
      since = -1.0;
    } else if (since < 0.0 || std::abs(h - uncovered_height[i]) > still.still_tolerance) {
      since = t;
      uncovered_height[i] = h;
    } else if (t - since >= still.release_settle) {
      accept_cells.push_back(cell);
      accept_heights.push_back(h);
      robot.settle(cell);
      since = -1.0;
    }
  }
  for (const int cell : clusters.cells) in_cluster[static_cast<size_t>(cell)] = 0;
}

std::optional<SpeedSeparationInput> Monitor::Impl::ssmPair(const FrameResult& r) const {
  if (!ssm || !std::isfinite(r.min_distance)) return std::nullopt;
  SpeedSeparationInput pair = *ssm;
  pair.distance = r.min_distance;
  pair.robot_speed = robot.bodySpeed();
  return pair;
}

double Monitor::Impl::speedFraction(const FrameResult& r) const {
  if (!r.robotMayMove()) return 0.0;
  const std::optional<SpeedSeparationInput> pair = ssmPair(r);
  return pair ? allowedSpeedFraction(*pair) : 1.0;
}

void Monitor::Impl::measureDistance(FrameResult& r) {
  cluster_points.clear();
  for (const int cell : changes.clusters.cells) {
    cluster_points.push_back(current.point[static_cast<size_t>(cell)].cast<double>());
  }
  if (cluster_points.empty()) return;
  r.min_distance = geometry::RobotHull(robot.body()).distance(cluster_points);
}

Monitor::Monitor(const MonitorSetup& setup, std::optional<BackgroundModel> background) {
  if (background) {
    const geometry::WorkspaceGrid grid(setup.grid);
    if (background->heights().size() != static_cast<size_t>(grid.size())) {
      throw std::invalid_argument("monitor: background model does not match the grid");
    }
  }
  impl_ = std::make_unique<Impl>(setup, std::move(background));
}

Monitor::~Monitor() = default;

FrameResult Monitor::process(const DepthFrame& frame, const RobotState& reading) {
  const DepthFrame* one = &frame;
  return impl_->process(&one, 1, reading);
}

FrameResult Monitor::process(const FrameSet& frames, const RobotState& reading) {
  std::vector<const DepthFrame*> set;
  set.reserve(frames.size());
  for (const DepthFrame& f : frames) set.push_back(&f);
  return impl_->process(set.data(), set.size(), reading);
}

FrameResult Monitor::Impl::process(const DepthFrame* const* frames, std::size_t n,
                                   const RobotState& reading) {
  FrameResult r;
  LapTimer lap;
  FrameFacts facts;
  const bool fresh = admit(frames, n, reading, facts, r);  // sets r.frame and r.timestamp
  r.times.admit = lap();
  if (fresh) {
    robot.update(r.timestamp, self_filter);  // pose, body, zones, self-filter
    r.times.zones = lap();
    cameras.rasterise(robot, self_filter, current);  // steps 1-3, every camera, fused
    r.times.self_filter_rasterise = lap();
  }
  if (fresh && !model.ready()) {
    learn(r);
  } else if (fresh) {
    r.changed_cells = changes.compare(model.model(), current);  // step 4
    r.times.compare = lap();
    changes.cluster(cameras, current);  // step 5
    r.times.cluster = lap();
    measureDistance(r);  // changes ↔ robot body, for speed and separation
    r.times.distance = lap();
    std::string detail = facts.not_evaluated_detail;
    gatherFacts(r.timestamp, facts, detail, r);  // step 7: what the frame shows
    decide(facts, detail, r);                    // step 7: the decision, then commands
    r.times.decide = lap();
    absorbRobotsDoing(r);  // only after every region was judged
    r.times.model_update = lap();
  } else {
    decideUnevaluated(facts, r);
  }
  r.state = machine.state();
  r.speed_fraction = speedFraction(r);
  r.cameras = cameras.status();
  const StepTimes& t = r.times;
  r.times.total = t.admit + t.zones + t.deproject + t.self_filter_rasterise + t.compare +
                  t.cluster + t.decide + t.model_update + t.distance;
  return r;
}

void Monitor::addRobotState(const RobotState& robot) { impl_->robot.addReading(robot); }

std::vector<Event> Monitor::tick(double now) {
  std::vector<Event> events;
  Impl& m = *impl_;
  if (m.cameras.expired(now)) {
    m.memory.evaluated = false;
    FrameVerdict v;
    v.halt = true;
    v.halt_reason = Reason::kWatchdog;
    v.detail = "no frame for more than " + std::to_string(m.cameras.watchdogLimit()) + " s";
    m.machine.onFrame(v, m.memory.last_frame, now, events);
  }
  return events;
}

std::vector<Event> Monitor::command(const Command& command, double now) {
  std::vector<Event> events;
  Impl& m = *impl_;
  if (m.cameras.expired(now)) m.memory.evaluated = false;
  m.applyCommand(command, now, events);
  return events;
}

SafetyState Monitor::state() const { return impl_->machine.state(); }
bool Monitor::learning() const { return !impl_->model.ready(); }

const BackgroundModel& Monitor::background() const {
  if (!impl_->model.ready()) {
    throw std::logic_error("monitor: the background is still being learnt");
  }
  return impl_->model.model();
}

void Monitor::saveBackground(const std::filesystem::path& path) const {
  background().save(path, backgroundIdentity(impl_->setup));
}

std::string backgroundIdentity(const MonitorSetup& s) {
  std::vector<geometry::CameraConfig> cameras{s.camera};
  cameras.insert(cameras.end(), s.more_cameras.begin(), s.more_cameras.end());
  return geometry::backgroundIdentity(s.grid, s.table_height, s.max_height, cameras);
}

const geometry::Zones& Monitor::zones() const { return impl_->robot.zones(); }
const std::vector<float>& Monitor::currentHeights() const { return impl_->current.height; }
const std::vector<std::uint8_t>& Monitor::robotHidden() const { return impl_->current.hidden; }
const std::vector<std::uint8_t>& Monitor::humanChanges() const {
  return impl_->regions.humanChanges();
}
const ChangeClusters& Monitor::clusters() const { return impl_->changes.clusters; }
const std::vector<ButtonStatus>& Monitor::buttons() const { return impl_->panel.status(); }
double Monitor::selfFilterPadding() const { return impl_->self_filter.padding(); }

}  // namespace cellguard::perception
