#include "perception/monitor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/robot_hull.hpp"
#include "perception/lap_timer.hpp"
#include "perception/monitor_impl.hpp"

namespace cellguard::perception {

namespace {

const geometry::ObjectConfig* findObject(const MonitorSetup& s, const std::string& name) {
  for (const auto& o : s.objects) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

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

}  // namespace

Monitor::Impl::Impl(const MonitorSetup& s)
    : setup(checked(s)),
      grid(s.grid),
      camera(s.camera),
      robot_model(s.robot),
      guard(s.monitor.fail_safe, 1.0 / s.camera.rate_hz, camera.width(), camera.height()),
      self_filter(grid, perception::selfFilterPadding(s.monitor.self_filter, s.monitor.fail_safe)),
      rasteriser(grid, camera, s.table_height, s.max_height, s.monitor.depth.mixed_pixel_gap),
      clusterer(grid.width(), grid.height(), grid.cellSize(), s.detection),
      panel(grid, {}, {}),
      builder(grid.size(), s.monitor.background, s.table_height),
      blind_danger(s.monitor.fail_safe.invalid_frames),
      camera_moved(s.monitor.fail_safe.camera_moved_frames),
      wide_square(static_cast<int>(std::lround(s.detection.min_change_width / s.grid.cell_size))) {
  std::vector<std::string> names;
  std::vector<ButtonConfig> buttons;
  for (const auto& b : s.buttons) {
    names.push_back(b.name);
    buttons.push_back(b.button);
  }
  panel = ButtonPanel(grid, names, buttons);
  geometry::computeZones(grid, robot_model.bodyAt({}), s.zones);  // validates the zone config
  const size_t cells = static_cast<size_t>(grid.size());
  still_ref.assign(cells, 0.0f);
  still_since.assign(cells, NAN);
  background_run.assign(cells, 0);
  human_changes.assign(cells, 0);
  unseen_danger.assign(cells, 0);
  current.height.assign(cells, NAN);
  current.hidden.assign(cells, 0);
  current.occluded.assign(cells, 0);
}

bool Monitor::Impl::poseForFrame(double t, FrameResult& r) {
  pose = joints.at(t);
  r.joint_skew = pose.skew;
  const auto& fs = setup.monitor.fail_safe;
  if (!pose.valid || (!pose.carried_object.empty() && !findObject(setup, pose.carried_object))) {
    r.halt_reasons.push_back(Reason::kUnknownPose);
    machine.onFrame(
        {false, true, Reason::kUnknownPose, false,
         pose.valid ? "unknown object '" + pose.carried_object + "'" : "no valid joint reading"},
        r.frame, t, r.events);
    return false;
  }
  if (pose.skew > fs.max_joint_skew) {
    r.halt_reasons.push_back(Reason::kStaleJointState);
    machine.onFrame({false, true, Reason::kStaleJointState, false,
                     "joint reading " + std::to_string(pose.skew) + " s from the frame"},
                    r.frame, t, r.events);
    return false;
  }
  return true;
}

void Monitor::Impl::updateZones(double t) {
  const geometry::ObjectConfig* object =
      pose.carried_object.empty() ? nullptr : findObject(setup, pose.carried_object);
  body = robot_model.bodyAt(pose.q, object);
  // Where an object was picked up or set down stays in Z_r, so that the model takes the surface
  // it leaves or the object itself, instead of reading them as changes in Z_d.
  const bool picked = object && carried.empty(), released = !object && !carried.empty();
  if ((picked || released) && (picked ? body.object : carried_box)) {
    geometry::RobotBody box;
    box.object = picked ? body.object : carried_box;
    footprints.push_back(
        {geometry::objectMask(grid, box, setup.zones.robot_margin, setup.zones.disk_segments),
         t + setup.monitor.confirm.release_settle});
  }
  carried = pose.carried_object;
  carried_box = body.object;
  geometry::computeZones(grid, body, setup.zones, zones);
  for (Footprint& f : footprints) {
    if (f.area.intersects(zones.robot)) f.until = t + setup.monitor.confirm.release_settle;
  }
  footprints.erase(std::remove_if(footprints.begin(), footprints.end(),
                                  [t](const Footprint& f) { return f.until <= t; }),
                   footprints.end());
  // The union is rebuilt only while there are footprints, and cleared once after the last.
  if (footprint_cells.size() != grid.size()) {
    footprint_cells = geometry::Mask(grid.width(), grid.height());
  } else if (!footprints.empty() || !footprint_box.empty()) {
    footprint_cells.fill(false);
  }
  for (const Footprint& f : footprints) footprint_cells |= f.area;
  footprint_box = footprints.empty() ? geometry::CellBox{} : footprint_cells.bounds();
  if (!footprint_box.empty()) {
    zones.robot |= footprint_cells;
    zones.danger -= footprint_cells;
    zones.human -= footprint_cells;
    zones.bounds.extend(footprint_box);
  }
  self_filter.setBody(body, zones.robot);
}

void Monitor::Impl::learn(double t, FrameResult& r) {
  builder.add(current.height, current.hidden);
  if (!builder.complete()) return;
  model = BackgroundModel::fromHeights(grid, setup.table_height, setup.max_height,
                                       builder.heights(), builder.observed());
  rasteriser.setBackground(model->heights());
  geometry::Mask rest(grid.width(), grid.height());
  rest.data() = builder.robotHidden();
  if (rest.any()) {
    footprints.push_back({rest.dilated(setup.zones.robot_margin / grid.cellSize()),
                          t + setup.monitor.confirm.release_settle});
  }
  machine.note(Reason::kLearning, r.frame, r.timestamp,
               "background learnt from " + std::to_string(builder.frames()) + " frames", r.events);
}

void Monitor::Impl::updateModel(FrameResult& r) {
  accept_cells.clear();
  accept_heights.clear();
  // Changes in Z_r are the robot's doing (a part put down, the place a part was picked from)
  // only in a frame where nothing else is going on. Not tied to RUN: a recording may show the
  // robot working while this monitor says HALT, and a person cannot reach into Z_r without
  // passing through Z_d, which halts.
  if (r.halt_reasons.empty()) {
    for (int k = 0; k < clusters.count; ++k) {
      const ClusterSummary& c = r.clusters[static_cast<size_t>(k)];
      if (!c.robot_zone_only || c.press || c.unseen_danger) continue;
      for (int i = clusters.start[static_cast<size_t>(k)];
           i < clusters.start[static_cast<size_t>(k) + 1]; ++i) {
        const int cell = clusters.cells[static_cast<size_t>(i)];
        accept_cells.push_back(cell);
        accept_heights.push_back(current.height[static_cast<size_t>(cell)]);
      }
    }
  }
  if (accept_cells.empty()) return;
  acceptIntoModel();
  r.model_cells_updated += static_cast<int>(accept_cells.size());
}

void Monitor::Impl::acceptIntoModel() {
  model->acceptColumns(accept_cells, accept_heights);
  rendered.clear();
  for (const int c : accept_cells) rendered.push_back(model->heights()[static_cast<size_t>(c)]);
  rasteriser.updateBackground(accept_cells, rendered);
}

void Monitor::Impl::measureDistance(FrameResult& r) {
  cluster_points.clear();
  for (const int cell : clusters.cells) {
    cluster_points.push_back(current.point[static_cast<size_t>(cell)].cast<double>());
  }
  if (cluster_points.empty()) return;
  r.min_distance = geometry::RobotHull(body).distance(cluster_points);
}

bool Monitor::Impl::admit(const DepthFrame& frame, const RobotState& robot, FrameResult& r) {
  if (!announced) {
    machine.note(Reason::kStartup, frame.index, frame.timestamp, "halted until ENABLE+GO",
                 r.events);
    announced = true;
  }
  const FrameGuard::Admission admission = guard.admit(frame);
  joints.add(robot);
  if (admission.halt) {
    r.halt_reasons.push_back(*admission.halt);
    machine.onFrame({false, true, *admission.halt, false, admission.detail}, frame.index,
                    frame.timestamp, r.events);
  }
  return admission.fresh;
}

Monitor::Monitor(const MonitorSetup& setup, std::optional<BackgroundModel> background)
    : impl_(std::make_unique<Impl>(setup)) {
  if (background) {
    if (background->heights().size() != static_cast<size_t>(impl_->grid.size())) {
      throw std::invalid_argument("monitor: background model does not match the grid");
    }
    impl_->model = std::move(background);
    impl_->rasteriser.setBackground(impl_->model->heights());
  }
}

Monitor::~Monitor() = default;

FrameResult Monitor::process(const DepthFrame& frame, const RobotState& robot) {
  Impl& m = *impl_;
  FrameResult r;
  r.frame = frame.index;
  r.timestamp = frame.timestamp;
  LapTimer lap;
  const bool fresh = m.admit(frame, robot, r);
  r.times.admit = lap();
  if (fresh && m.poseForFrame(frame.timestamp, r)) {
    m.updateZones(frame.timestamp);
    r.times.zones = lap();
    m.rasteriser.rasterise(frame, m.self_filter, m.current);
    r.times.self_filter_rasterise = lap();
    if (!m.model) {
      m.learn(frame.timestamp, r);
    } else {
      const float tau = static_cast<float>(m.setup.detection.change_threshold);
      markChanges(m.model->heights(), m.current.height, tau, m.changed, &m.model->observed());
      m.wide_changes = m.changed;
      r.changed_cells = keepWideChanges(m.wide_changes, m.grid.width(), m.grid.height(),
                                        m.wide_square, m.scratch);
      r.times.compare = lap();
      m.rasteriser.fillPoints(frame, m.wide_changes, m.current);
      m.clusterer.cluster(m.wide_changes, m.current.point, m.clusters);
      r.times.cluster = lap();
      m.decide(frame, r);
      r.times.decide = lap();
      m.updateModel(r);
      r.times.model_update = lap();
      m.measureDistance(r);
      r.times.distance = lap();
    }
  }
  if (!r.evaluated) m.last_evaluated = false;
  r.state = m.machine.state();
  const StepTimes& t = r.times;
  r.times.total = t.admit + t.zones + t.deproject + t.self_filter_rasterise + t.compare +
                  t.cluster + t.decide + t.model_update + t.distance;
  return r;
}

void Monitor::addRobotState(const RobotState& robot) { impl_->joints.add(robot); }

std::vector<Event> Monitor::tick(double now) {
  std::vector<Event> events;
  Impl& m = *impl_;
  if (m.guard.expired(now)) {
    m.last_evaluated = false;
    m.machine.onFrame({false, true, Reason::kWatchdog, false,
                       "no frame for more than " + std::to_string(m.guard.limit()) + " s"},
                      m.last_frame, now, events);
  }
  return events;
}

std::vector<Event> Monitor::command(const Command& command, double now) {
  std::vector<Event> events;
  Impl& m = *impl_;
  if (m.guard.expired(now)) m.last_evaluated = false;
  m.applyCommand(command, now, events);
  return events;
}

SafetyState Monitor::state() const { return impl_->machine.state(); }
bool Monitor::learning() const { return !impl_->model; }

const BackgroundModel& Monitor::background() const {
  if (!impl_->model) throw std::logic_error("monitor: the background is still being learnt");
  return *impl_->model;
}

void Monitor::saveBackground(const std::filesystem::path& path) const { background().save(path); }

const geometry::Zones& Monitor::zones() const { return impl_->zones; }
const std::vector<float>& Monitor::currentHeights() const { return impl_->current.height; }
const std::vector<std::uint8_t>& Monitor::robotHidden() const { return impl_->current.hidden; }
const std::vector<std::uint8_t>& Monitor::humanChanges() const { return impl_->human_changes; }
const ChangeClusters& Monitor::clusters() const { return impl_->clusters; }
const std::vector<ButtonStatus>& Monitor::buttons() const { return impl_->panel.status(); }
double Monitor::selfFilterPadding() const { return impl_->self_filter.padding(); }

}  // namespace cellguard::perception
