#include "tests/perception/monitor_fixture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "config/cell_config.hpp"

namespace cellguard::test {

perception::MonitorSetup engineSetup() {
  perception::MonitorSetup s = config::monitorSetup(
      config::loadCellConfig(config::shippedConfig("cells/engine_assembly.yaml")));
  // These tests exercise the decision logic on the paper's geometry: a 0.25 m danger ring
  // (ω = 0.10 m), the 15-cell noise floor and the buttons where they lay on the paper's table,
  // on a 3.0 × 2.7 m grid that holds the zones of the arm at the poses below (none reaches the
  // grid's edge). The shipped cell's zone is sized from its timing and stopping data instead
  // (docs/separation.md; tests/config/separation_config_test.cpp checks it).
  s.grid.origin_x = -1.5;
  s.grid.origin_y = -1.4;
  s.grid.width = 300;
  s.grid.height = 270;
  s.zones.robot_margin = 0.10;
  s.zones.danger_margin = 0.25;
  s.detection.min_cluster_size = 15;
  const std::map<std::string, std::array<double, 2>> centers{{"ENABLE", {-0.95, 0.55}},
                                                             {"GO", {-0.75, 0.55}},
                                                             {"CONFIRM", {-0.82, 0.37}},
                                                             {"STOP", {0.9, 0.55}}};
  for (perception::NamedButtonConfig& b : s.buttons) {
    b.button.x = centers.at(b.name)[0];
    b.button.y = centers.at(b.name)[1];
  }
  return s;
}

geometry::JointVector reachPose(double base) { return {base, -1.0, 1.3, -1.87, -1.57, 0.0}; }

AlignedBox handBox(double x, double y, double size, double top, double bottom) {
  return {{x - size / 2, y - size / 2, bottom}, {x + size / 2, y + size / 2, top}};
}

namespace {

// Building a camera undistorts every pixel's ray; the tests share the shipped one.
geometry::PinholeCamera cameraFor(const geometry::CameraConfig& config) {
  static const geometry::PinholeCamera shipped(engineSetup().camera);
  const auto& a = shipped.config();
  const bool same =
      a.T_robot_camera.matrix() == config.T_robot_camera.matrix() &&
      a.intrinsics.width == config.intrinsics.width &&
      a.intrinsics.height == config.intrinsics.height && a.intrinsics.fx == config.intrinsics.fx &&
      a.intrinsics.fy == config.intrinsics.fy && a.intrinsics.cx == config.intrinsics.cx &&
      a.intrinsics.cy == config.intrinsics.cy &&
      a.intrinsics.distortion == config.intrinsics.distortion && a.min_range == config.min_range &&
      a.max_range == config.max_range;
  return same ? shipped : geometry::PinholeCamera(config);
}

}  // namespace

MonitorHarness::MonitorHarness(perception::MonitorSetup setup, const Scene& static_scene,
                               bool learn)
    : setup_(std::move(setup)),
      grid_(setup_.grid),
      camera_(cameraFor(setup_.camera)),
      robot_(setup_.robot),
      renderer_(camera_, static_scene) {
  std::optional<perception::BackgroundModel> model;
  if (!learn) {
    // The exact static scene as the model: table everywhere, box tops where boxes are.
    std::vector<float> heights(static_cast<size_t>(grid_.size()),
                               static_cast<float>(setup_.table_height));
    for (int c = 0; c < grid_.size(); ++c) {
      const Eigen::Vector2d p = grid_.center(grid_.cellAt(c));
      for (const auto& b : static_scene.boxes) {
        if (p.x() >= b.min.x() && p.x() <= b.max.x() && p.y() >= b.min.y() && p.y() <= b.max.y())
          heights[static_cast<size_t>(c)] =
              std::max(heights[static_cast<size_t>(c)], static_cast<float>(b.max.z()));
      }
    }
    model = perception::BackgroundModel::fromHeights(grid_, setup_.table_height, setup_.max_height,
                                                     heights);
  }
  monitor_ = std::make_unique<perception::Monitor>(setup_, std::move(model));
}

perception::FrameResult MonitorHarness::step(
    const Scene& dynamic, const geometry::JointVector& q, const std::string& carried, double skew,
    const std::function<void(perception::DepthFrame&)>& edit) {
  time_ += period();
  const geometry::ObjectConfig* object = nullptr;
  for (const auto& o : setup_.objects) {
    if (o.name == carried) object = &o;
  }
  Scene scene = dynamic;
  scene.addRobot(robot_.bodyAt(q, object));
  perception::DepthFrame frame = renderer_.render(scene, index_++, time_, 1.0, 7);
  if (edit) edit(frame);
  perception::RobotState state;
  state.timestamp = time_ - skew;
  state.q = q;
  state.carried_object = carried;
  state.valid = true;
  return monitor_->process(frame, state);
}

perception::FrameResult MonitorHarness::stepWith(perception::DepthFrame frame,
                                                 const geometry::JointVector& q) {
  time_ += period();
  frame.index = index_++;
  frame.timestamp = time_;
  perception::RobotState state;
  state.timestamp = time_;
  state.q = q;
  state.valid = true;
  return monitor_->process(frame, state);
}

void MonitorHarness::startRunning(const geometry::JointVector& q) {
  step({}, q);
  // The table buttons have tests of their own; here the same command comes from "another input".
  monitor_->command({perception::CommandKind::kResume, "test harness"}, time_);
  ASSERT_EQ(monitor_->state(), perception::SafetyState::kRun);
}

Eigen::Vector2d MonitorHarness::dangerSpot() const {
  const auto& zones = monitor_->zones();
  const auto& heights = monitor_->currentHeights();
  int best = -1;
  for (int c = 0; c < grid_.size(); ++c) {
    if (zones.danger.at(c) && !std::isnan(heights[static_cast<size_t>(c)]) &&
        (best < 0 || grid_.cellAt(c).iy > grid_.cellAt(best).iy)) {
      best = c;
    }
  }
  EXPECT_GE(best, 0);
  return grid_.center(grid_.cellAt(std::max(best, 0)));
}

AlignedBox MonitorHarness::onButton(const std::string& name) const {
  for (const auto& b : setup_.buttons) {
    if (b.name == name) return handBox(b.button.x, b.button.y, 2.2 * b.button.radius, 0.08);
  }
  ADD_FAILURE() << "no button " << name;
  return {};
}

perception::FrameResult MonitorHarness::pressEnableWith(const char* button, const Scene& dynamic,
                                                        const geometry::JointVector& q) {
  Scene scene = dynamic;
  scene.boxes.push_back(onButton("ENABLE"));
  scene.boxes.push_back(onButton(button));
  perception::FrameResult last;
  std::vector<perception::Event> events;
  const int frames = static_cast<int>(0.3 * setup_.camera.rate_hz) + 2;
  for (int i = 0; i < frames; ++i) {
    last = step(scene, q);
    events.insert(events.end(), last.events.begin(), last.events.end());
  }
  last.events = events;
  return last;
}

bool hasTransition(const perception::FrameResult& r, perception::SafetyState to,
                   perception::Reason reason) {
  return std::any_of(r.events.begin(), r.events.end(), [&](const perception::Event& e) {
    return e.to == to && e.from != to && e.reason == reason;
  });
}

bool hasReason(const perception::FrameResult& r, perception::Reason reason) {
  return std::find(r.halt_reasons.begin(), r.halt_reasons.end(), reason) != r.halt_reasons.end();
}

std::vector<int> pixelsOverTable(const MonitorHarness& h,
                                 const std::function<bool(double, double)>& inside) {
  const auto& rays = h.camera().robotRays();
  const Eigen::Vector3d& o = h.camera().origin();
  std::vector<int> out;
  for (size_t i = 0; i < rays.size(); ++i) {
    const Eigen::Vector3d r = rays[i].cast<double>();
    if (r.z() > -1e-9) continue;
    const double t = -o.z() / r.z();
    const Eigen::Vector3d p = o + t * r;
    if (inside(p.x(), p.y())) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::function<void(perception::DepthFrame&)> noDepth(const std::vector<int>& pixels) {
  return [pixels](perception::DepthFrame& f) {
    for (const int i : pixels) f.depth_mm[static_cast<size_t>(i)] = 0;
  };
}

Eigen::Vector3d pointOf(const MonitorHarness& h, int pixel, std::uint16_t mm) {
  return h.camera().origin() +
         (mm * 0.001) * h.camera().robotRays()[static_cast<size_t>(pixel)].cast<double>();
}

geometry::Mask cellsIn(const geometry::WorkspaceGrid& g, double x0, double x1, double y0,
                       double y1) {
  geometry::Mask m(g.width(), g.height());
  for (int c = 0; c < g.size(); ++c) {
    const Eigen::Vector2d p = g.center(g.cellAt(c));
    if (p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1) m.setAt(c);
  }
  return m;
}

geometry::CameraConfig lookingAt(geometry::CameraConfig c, const std::string& name,
                                 const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  c.name = name;
  c.T_robot_camera = Eigen::Isometry3d::Identity();
  c.T_robot_camera.linear() << x, y, z;
  c.T_robot_camera.translation() = eye;
  return c;
}

perception::MonitorSetup fastLearningSetup() {
  perception::MonitorSetup setup = engineSetup();
  setup.monitor.background.frames = 10;
  return setup;
}

}  // namespace cellguard::test
