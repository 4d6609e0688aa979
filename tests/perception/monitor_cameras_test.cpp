// Several cameras, one workspace: the monitor fuses their frames into one raster (a cell is seen
// when any camera sees it), and each camera's health is its own (docs/monitor.md, "Several
// cameras"). The scenes are exact renders of the engine cell from two cameras: the shipped
// ceiling camera and either a second one at the operator's side looking at the table, or a copy
// of the ceiling camera (which then sees everything the first one sees).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <optional>

#include "tests/perception/monitor_fixture.hpp"

namespace cellguard::perception {
namespace {

using test::AlignedBox;
using test::Scene;

// The operator's side of the table, 2 m up, looking at the robot's base.
geometry::CameraConfig sideCamera(const MonitorSetup& s) {
  return test::lookingAt(s.camera, "side", {0.0, 1.6, 2.0}, {0.0, 0.2, 0.0});
}

geometry::CameraConfig ceilingCopy(const MonitorSetup& s) {
  geometry::CameraConfig c = s.camera;
  c.name = "ceiling_copy";
  return c;
}

// What to do with one camera's frame of a set.
struct Shot {
  std::function<void(DepthFrame&)> edit;  // applied after rendering
  bool drop = false;                      // the camera delivers nothing
  bool repeat = false;                    // the camera sends its previous frame again
  double dt = 0.0;                        // its capture time relative to the set's [s]
  const test::Renderer* from = nullptr;   // render from this camera instead (a bumped one)
};

class TwoCameras {
 public:
  explicit TwoCameras(const geometry::CameraConfig& second)
      : setup_(withSecond(second)),
        grid_(setup_.grid),
        robot_(setup_.robot),
        renderers_{test::Renderer(geometry::PinholeCamera(setup_.camera), Scene{}),
                   test::Renderer(geometry::PinholeCamera(second), Scene{})} {
    const std::vector<float> table(static_cast<size_t>(grid_.size()),
                                   static_cast<float>(setup_.table_height));
    monitor_ = std::make_unique<Monitor>(
        setup_, BackgroundModel::fromHeights(grid_, setup_.table_height, setup_.max_height, table));
  }

  /// Renders `dynamic` plus the robot at q from both cameras at the next frame time.
  FrameResult step(const Scene& dynamic, const geometry::JointVector& q,
                   const std::array<Shot, 2>& shots = {}) {
    time_ += 1.0 / setup_.camera.rate_hz;
    FrameSet set;
    for (int k = 0; k < 2; ++k) {
      const Shot& shot = shots[static_cast<size_t>(k)];
      if (shot.drop) continue;
      if (shot.repeat && last_[static_cast<size_t>(k)]) {
        // The same image again, stamped anew (a driver that hands out its last buffer).
        set.push_back(*last_[static_cast<size_t>(k)]);
        set.back().index = index_;
        set.back().timestamp = time_ + shot.dt;
        continue;
      }
      Scene scene = dynamic;
      scene.addRobot(robot_.bodyAt(q));
      const test::Renderer& r = shot.from ? *shot.from : renderers_[static_cast<size_t>(k)];
      DepthFrame f = r.render(scene, index_, time_ + shot.dt, 1.0, 7 + 31 * k);
      f.camera = k;
      if (shot.edit) shot.edit(f);
      last_[static_cast<size_t>(k)] = f;
      set.push_back(std::move(f));
    }
    ++index_;
    RobotState state;
    state.timestamp = time_;
    state.q = q;
    state.valid = true;
    return monitor_->process(set, state);
  }

  /// The first frames (the cameras learn what they see), then ENABLE+GO from another input.
  void startRunning(const geometry::JointVector& q) {
    for (int i = 0; i < setup_.monitor.background.frames; ++i) step({}, q);
    monitor_->command({CommandKind::kResume, "test"}, time_);
    ASSERT_EQ(monitor_->state(), SafetyState::kRun);
  }

  Monitor& monitor() { return *monitor_; }
  double time() const { return time_; }
  const MonitorSetup& setup() const { return setup_; }
  const geometry::WorkspaceGrid& grid() const { return grid_; }
  const test::Renderer& renderer(int k) const { return renderers_[static_cast<size_t>(k)]; }

 private:
  static MonitorSetup withSecond(const geometry::CameraConfig& second) {
    MonitorSetup s = test::fastLearningSetup();
    s.more_cameras = {second};
    return s;
  }

  MonitorSetup setup_;
  geometry::WorkspaceGrid grid_;
  geometry::RobotModel robot_;
  std::array<test::Renderer, 2> renderers_;
  std::unique_ptr<Monitor> monitor_;
  std::array<std::optional<DepthFrame>, 2> last_;
  std::uint64_t index_ = 0;
  double time_ = 10.0;
};

// Pixels of `r`'s camera whose ray meets the table within `size` of (x, y).
std::function<void(DepthFrame&)> blindOver(const test::Renderer& r, double x, double y,
                                           double size) {
  const auto& rays = r.camera().robotRays();
  const Eigen::Vector3d o = r.camera().origin();
  std::vector<int> pixels;
  for (size_t i = 0; i < rays.size(); ++i) {
    const Eigen::Vector3d d = rays[i].cast<double>();
    if (d.z() > -1e-9) continue;
    const Eigen::Vector3d p = o - o.z() / d.z() * d;
    if (std::abs(p.x() - x) <= size && std::abs(p.y() - y) <= size) {
      pixels.push_back(static_cast<int>(i));
    }
  }
  return [pixels](DepthFrame& f) {
    for (const int i : pixels) f.depth_mm[static_cast<size_t>(i)] = 0;
  };
}

bool hasCameraEvent(const FrameResult& r, const std::string& text) {
  for (const Event& e : r.events) {
    if (e.reason == Reason::kCameraFault && e.detail.find(text) != std::string::npos) return true;
  }
  return false;
}

const geometry::JointVector kPose = test::reachPose(0.3);

TEST(MonitorCameras, AnEmptyCellRunsWithoutAFalseHaltAndUsesBothCameras) {
  TwoCameras rig(sideCamera(test::fastLearningSetup()));
  rig.startRunning(kPose);
  for (int i = 0; i < 30; ++i) {
    const FrameResult r = rig.step({}, kPose);
    ASSERT_TRUE(r.evaluated);
    EXPECT_TRUE(r.halt_reasons.empty()) << toString(r.halt_reasons.front());
    ASSERT_EQ(r.cameras.size(), 2u);
    EXPECT_TRUE(r.cameras[0].used && r.cameras[1].used);
    EXPECT_EQ(r.cameras[1].name, "side");
  }
  EXPECT_EQ(rig.monitor().state(), SafetyState::kRun);
}

TEST(MonitorCameras, AHandOnlyTheSecondCameraSeesHaltsAsAnIntrusion) {
  TwoCameras rig(sideCamera(test::fastLearningSetup()));
  rig.startRunning(kPose);
  // A spot in Z_d toward the operator, where the ceiling camera goes blind (a black sleeve).
  const FrameResult first = rig.step({}, kPose);
  const geometry::Zones& zones = rig.monitor().zones();
  int spot = -1;
  for (int c = 0; c < rig.grid().size(); ++c) {
    if (zones.danger.at(c) && (spot < 0 || rig.grid().cellAt(c).iy > rig.grid().cellAt(spot).iy))
      spot = c;
  }
  ASSERT_GE(spot, 0);
  const Eigen::Vector2d p = rig.grid().center(rig.grid().cellAt(spot));
  Scene hand;
  hand.boxes.push_back(test::handBox(p.x(), p.y() - 0.03, 0.08, 0.12));
  std::array<Shot, 2> shots;
  shots[0].edit = blindOver(rig.renderer(0), p.x(), p.y() - 0.03, 0.10);
  const FrameResult r = rig.step(hand, kPose, shots);
  ASSERT_TRUE(r.evaluated);
  EXPECT_THAT(r.halt_reasons, testing::Contains(Reason::kIntrusion));
  EXPECT_FALSE(std::isnan(rig.monitor().currentHeights()[static_cast<size_t>(spot)]));
  EXPECT_EQ(r.state, SafetyState::kHalt);
}

TEST(MonitorCameras, CellsNoCameraSeesStayUnseen) {
  TwoCameras rig(sideCamera(test::fastLearningSetup()));
  rig.startRunning(kPose);
  const double x = -0.6, y = 0.3;
  std::array<Shot, 2> shots;
  shots[0].edit = blindOver(rig.renderer(0), x, y, 0.05);
  shots[1].edit = blindOver(rig.renderer(1), x, y, 0.05);
  rig.step({}, kPose, shots);
  const int cell = rig.grid().index(*rig.grid().cellOf(x, y));
  EXPECT_TRUE(std::isnan(rig.monitor().currentHeights()[static_cast<size_t>(cell)]));
  // Either camera alone makes it seen.
  shots[1].edit = {};
  rig.step({}, kPose, shots);
  EXPECT_FALSE(std::isnan(rig.monitor().currentHeights()[static_cast<size_t>(cell)]));
}

TEST(MonitorCameras, AFrozenCameraIsLeftOutWhileTheOtherSeesAllOfTheDangerZone) {
  TwoCameras rig(ceilingCopy(test::fastLearningSetup()));
  rig.startRunning(kPose);
  std::array<Shot, 2> frozen;
  frozen[1].repeat = true;
  bool failed = false;
  for (int i = 0; i < rig.setup().monitor.fail_safe.frozen_frames + 1; ++i) {
    const FrameResult r = rig.step({}, kPose, frozen);
    failed |= hasCameraEvent(r, "'ceiling_copy' failed");
  }
  EXPECT_TRUE(failed);
  FrameResult r = rig.step({}, kPose, frozen);
  ASSERT_TRUE(r.evaluated);
  EXPECT_TRUE(r.cameras[1].fault);
  EXPECT_EQ(r.cameras[1].reason, Reason::kFrozenFrame);
  EXPECT_TRUE(r.halt_reasons.empty());
  EXPECT_EQ(r.state, SafetyState::kRun);
  // Fresh frames again: back in the fusion after as many good frames as make a frozen camera.
  bool back = false;
  for (int i = 0; i < rig.setup().monitor.fail_safe.frozen_frames + 1; ++i) {
    r = rig.step({}, kPose);
    back |= hasCameraEvent(r, "back in the fusion");
  }
  EXPECT_TRUE(back);
  EXPECT_TRUE(r.cameras[1].used);
  EXPECT_FALSE(r.cameras[1].fault);
}

TEST(MonitorCameras, ACameraThatStopsIsAFaultAndHaltsWhenNoOtherSeesItsDangerZone) {
  TwoCameras rig(sideCamera(test::fastLearningSetup()));
  rig.startRunning(kPose);
  std::array<Shot, 2> ceiling_gone;
  ceiling_gone[0].drop = true;
  // A set without a working camera's frame is not evaluated; the state holds.
  FrameResult r = rig.step({}, kPose, ceiling_gone);
  EXPECT_FALSE(r.evaluated);
  EXPECT_TRUE(r.halt_reasons.empty());
  EXPECT_EQ(r.state, SafetyState::kRun);
  // Past the watchdog limit the ceiling camera is out, and the side camera alone does not see
  // all of Z_d: HALT.
  bool failed = false;
  for (int i = 0; i < 3; ++i) {
    r = rig.step({}, kPose, ceiling_gone);
    failed |= hasCameraEvent(r, "'kinect_ceiling' failed (watchdog");
  }
  EXPECT_TRUE(failed);
  EXPECT_TRUE(r.cameras[0].fault);
  EXPECT_EQ(r.cameras[0].reason, Reason::kWatchdog);
  EXPECT_THAT(r.halt_reasons, testing::Contains(Reason::kCameraFault));
  EXPECT_EQ(r.state, SafetyState::kHalt);
}

TEST(MonitorCameras, ACameraThatStopsWhileAnotherSeesEverythingIsOnlyReported) {
  TwoCameras rig(ceilingCopy(test::fastLearningSetup()));
  rig.startRunning(kPose);
  std::array<Shot, 2> copy_gone;
  copy_gone[1].drop = true;
  FrameResult r;
  for (int i = 0; i < 4; ++i) r = rig.step({}, kPose, copy_gone);
  ASSERT_TRUE(r.evaluated);
  EXPECT_TRUE(r.cameras[1].fault);
  EXPECT_TRUE(r.halt_reasons.empty());
  EXPECT_EQ(r.state, SafetyState::kRun);
}

TEST(MonitorCameras, AMovedCameraStaysOutUntilARestart) {
  TwoCameras rig(ceilingCopy(test::fastLearningSetup()));
  rig.startRunning(kPose);
  // Bumped up by 15 cm: it sees the table 15 cm too low (the fused raster keeps the other's).
  geometry::CameraConfig bumped = ceilingCopy(rig.setup());
  bumped.T_robot_camera.translation().z() += 0.15;
  const test::Renderer from(geometry::PinholeCamera(bumped), Scene{});
  std::array<Shot, 2> shots;
  shots[1].from = &from;
  FrameResult r;
  bool failed = false;
  for (int i = 0; i < rig.setup().monitor.fail_safe.camera_moved_frames + 1; ++i) {
    r = rig.step({}, kPose, shots);
    failed |= hasCameraEvent(r, "'ceiling_copy' failed (camera moved");
  }
  EXPECT_TRUE(failed);
  EXPECT_TRUE(r.cameras[1].fault && r.cameras[1].lasting);
  EXPECT_NE(r.state, SafetyState::kFault);  // the other camera still sees all of Z_d
  // Until it was found out, its arm in the wrong place may have halted the robot; the operator
  // resumes, and the monitor goes on with the ceiling camera alone.
  rig.monitor().command({CommandKind::kResume, "test"}, rig.time());
  for (int i = 0; i < 5; ++i) r = rig.step({}, kPose);  // good frames do not bring it back
  EXPECT_TRUE(r.cameras[1].fault);
  EXPECT_FALSE(r.cameras[1].used);
  EXPECT_TRUE(r.halt_reasons.empty());
  EXPECT_EQ(r.state, SafetyState::kRun);
}

TEST(MonitorCameras, EachFrameIsRasterisedWithTheRobotWhereItWasAtItsOwnTime) {
  // The arm swings fast; the second camera's frame is taken 25 ms before the set's. Filtered
  // with the pose at its own time, the arm it shows leaves no ghost; stamped with the set's
  // time instead, the same frames' arm lies outside the body the filter expects, and its
  // points become changes.
  std::array<int, 2> changed{0, 0};
  for (const bool honest : {true, false}) {
    TwoCameras rig(ceilingCopy(test::fastLearningSetup()));
    const double rate = 3.0;  // base joint [rad/s]
    geometry::JointVector q = kPose;
    rig.startRunning(q);
    const geometry::RobotModel model(rig.setup().robot);
    for (int i = 0; i < 10; ++i) {
      q[0] += rate / 30.0;
      // Readings every 8 ms up to the set's time (the harness adds the one at it).
      const double t = 10.0 + (rig.setup().monitor.background.frames + i + 1) / 30.0;
      for (int j = 5; j >= 1; --j) {
        RobotState s;
        s.timestamp = t - 0.008 * j;
        s.q = q;
        s.q[0] -= rate * 0.008 * j;
        s.valid = true;
        rig.monitor().addRobotState(s);
      }
      geometry::JointVector earlier = q;
      earlier[0] -= rate * 0.025;
      Scene then;
      then.addRobot(model.bodyAt(earlier));
      const DepthFrame frame1 = rig.renderer(1).render(then, 0, 0.0, 1.0, 38);
      std::array<Shot, 2> shots;
      shots[1].edit = [&](DepthFrame& f) { f.depth_mm = frame1.depth_mm; };
      shots[1].dt = honest ? -0.025 : 0.0;
      const FrameResult r = rig.step({}, q, shots);
      ASSERT_TRUE(r.evaluated) << (r.halt_reasons.empty() ? "" : toString(r.halt_reasons[0]));
      changed[honest ? 0 : 1] += r.changed_cells;
    }
  }
  EXPECT_LT(3 * changed[0], changed[1])
      << "own time " << changed[0] << ", set's time " << changed[1];
}

}  // namespace
}  // namespace cellguard::perception
