#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "app/sim/simulator.hpp"
#include "tests/app/sim_support.hpp"

namespace cellguard::sim {
namespace {

// FNV-1a over 16-bit values, byte by byte.
void hashValues(const std::vector<std::uint16_t>& values, std::uint64_t& h) {
  for (std::uint16_t v : values)
    for (int b = 0; b < 2; ++b) h = (h ^ ((v >> (8 * b)) & 0xffu)) * 1099511628211ull;
}

std::uint64_t runChecksum(config::ScenarioConfig s) {
  Simulator sim(s);
  std::uint64_t h = 1469598103934665603ull;
  while (!sim.done()) {
    const SimFrame f = sim.step();
    hashValues(f.depth.depth_mm, h);
    hashValues(f.ir, h);
    hashValues({static_cast<std::uint16_t>(f.delivered),
                static_cast<std::uint16_t>(f.truth.person_visible_cells)},
               h);
  }
  return h;
}

// The faults scenario with every camera fault moved into its first second.
config::ScenarioConfig earlyFaults() {
  config::ScenarioConfig s = test::scenario("faults");
  s.duration = 1.0;
  for (auto& f : s.faults) {
    if (f.type == "dropped_frames") f.start = 0.1, f.duration = 0.1;
    if (f.type == "frozen_frames") f.start = 0.3, f.duration = 0.1;
    if (f.type == "invalid_depth") f.start = 0.5, f.duration = 0.1;
    if (f.type == "camera_bump") f.start = 0.7;
  }
  return s;
}

// Camera 0 of a one-camera cell renders exactly what it rendered before cameras were many (the
// numbers were taken from the one-camera simulator).
TEST(SimulatorMultiCamera, OneCameraFramesAreUnchanged) {
  config::ScenarioConfig intrusion = test::scenario("intrusions");
  intrusion.duration = 1.0;
  config::ScenarioConfig calibration = test::scenario("calibration");
  calibration.duration = 0.2;
  EXPECT_EQ(runChecksum(earlyFaults()), 12488242130115366508ull);
  EXPECT_EQ(runChecksum(intrusion), 8565077748189882772ull);
  EXPECT_EQ(runChecksum(calibration), 10267015209067615953ull);
}

TEST(SimulatorMultiCamera, SecondCameraSeesTheSceneFromItsOwnPose) {
  config::ScenarioConfig two = test::twoCameraScenario("empty_cell");
  two.duration = 0.1;
  config::ScenarioConfig one = test::scenario("empty_cell");
  one.duration = 0.1;
  Simulator sim(two), alone(one);
  ASSERT_EQ(sim.cameraCount(), 2);
  EXPECT_EQ(sim.camera(1).config().name, "side");
  EXPECT_EQ(&sim.camera(), &sim.camera(0));
  SimFrame f = sim.step();
  const SimFrame g = alone.step();
  EXPECT_EQ(f.depth.depth_mm, g.depth.depth_mm);  // the other camera changes nothing of camera 0
  ASSERT_EQ(f.more_cameras.size(), 1u);
  const perception::DepthFrame& side = f.more_cameras[0];
  EXPECT_EQ(side.camera, 1);
  EXPECT_EQ(side.index, f.depth.index);
  EXPECT_EQ(side.timestamp, f.depth.timestamp);
  ASSERT_EQ(side.depth_mm.size(), static_cast<size_t>(side.width) * side.height);
  EXPECT_NE(side.depth_mm, f.depth.depth_mm);

  // The engine block's top (centre (0.35, 0.45), z 0.2) lies where camera 1's projection of it
  // says, at the depth along its optical axis, and not so in camera 0's image.
  const Eigen::Vector3d top(0.35, 0.45, 0.20);
  const auto uv = sim.camera(1).project(top);
  ASSERT_TRUE(uv);
  const int u = static_cast<int>(std::lround(uv->x())), v = static_cast<int>(std::lround(uv->y()));
  ASSERT_TRUE(u >= 0 && v >= 0 && u < side.width && v < side.height);
  const double z = (sim.camera(1).config().T_robot_camera.inverse() * top).z();
  const size_t i = static_cast<size_t>(v * side.width + u);
  EXPECT_NEAR(side.depth_mm[i] * 0.001, z, 0.02);
  EXPECT_GT(std::abs(f.depth.depth_mm[i] * 0.001 - z), 0.1);
  EXPECT_EQ(sim.lastScene().info(sim.lastRender(1).id[i]).name, "engine_block");

  const std::vector<perception::DepthFrame> set = takeFrames(f);
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set[0].camera, 0);
  EXPECT_EQ(set[1].camera, 1);
  EXPECT_EQ(set[0].depth_mm, g.depth.depth_mm);
  EXPECT_TRUE(f.more_cameras.empty());
  EXPECT_TRUE(f.depth.depth_mm.empty());
}

config::FaultConfig fault(const std::string& type, double start, double duration,
                          const std::string& camera) {
  config::FaultConfig f;
  f.type = type;
  f.start = start;
  f.duration = duration;
  f.camera = camera;
  return f;
}

TEST(SimulatorMultiCamera, DroppedFramesOnOneCameraLeaveItsSlotEmpty) {
  config::ScenarioConfig s = test::twoCameraScenario("empty_cell");
  s.duration = 0.3;
  s.faults = {fault("dropped_frames", 0.09, 0.05, "side"),            // frames 3 and 4
              fault("dropped_frames", 0.19, 0.02, "kinect_ceiling"),  // frame 6
              fault("dropped_frames", 0.23, 0.02, "")};               // frame 7, every camera
  Simulator sim(s);
  while (!sim.done()) {
    const SimFrame f = sim.step();
    const std::uint64_t n = f.depth.index;
    const bool side_dropped = n == 3 || n == 4 || n == 7, top_dropped = n == 6 || n == 7;
    SCOPED_TRACE(n);
    ASSERT_EQ(f.more_cameras.size(), 1u);
    const perception::DepthFrame& side = f.more_cameras[0];
    EXPECT_EQ(side.depth_mm.empty(), side_dropped);
    EXPECT_EQ(f.depth.depth_mm.empty(), top_dropped);
    EXPECT_EQ(f.delivered, n != 7);
    EXPECT_EQ(side.width, 512);
    EXPECT_EQ(side.height, 424);
    EXPECT_EQ(side.index, n);
    EXPECT_EQ(f.depth.width, 512);
  }
}

TEST(SimulatorMultiCamera, FrozenFramesOnOneCameraRepeatOnlyItsImage) {
  config::ScenarioConfig s = test::twoCameraScenario("empty_cell");
  s.duration = 0.2;
  s.faults = {fault("frozen_frames", 0.09, 0.05, "side")};  // frames 3 and 4
  Simulator sim(s);
  std::vector<SimFrame> frames;
  while (!sim.done()) frames.push_back(sim.step());
  ASSERT_EQ(frames.size(), 6u);
  for (size_t n = 1; n < frames.size(); ++n) {
    SCOPED_TRACE(n);
    const bool frozen = n == 3 || n == 4;
    EXPECT_EQ(frames[n].more_cameras[0].depth_mm == frames[n - 1].more_cameras[0].depth_mm, frozen);
    EXPECT_NE(frames[n].depth.depth_mm, frames[n - 1].depth.depth_mm);  // noise differs
  }
  EXPECT_EQ(frames[4].more_cameras[0].depth_mm, frames[2].more_cameras[0].depth_mm);
}

TEST(SimulatorMultiCamera, PersonSeenByAnyCameraCounts) {
  config::ScenarioConfig one = test::scenario("intrusions");
  config::ScenarioConfig two = test::twoCameraScenario("intrusions");
  for (config::ScenarioConfig* s : {&one, &two}) {
    s->duration = 0.2;
    s->person.start = {0.0, 1.5};  // at the table's edge, in both cameras' view
    s->person.actions.clear();
  }
  Simulator a(one), b(two);
  int more = 0;
  while (!a.done()) {
    const SimFrame fa = a.step(), fb = b.step();
    EXPECT_GE(fb.truth.person_visible_cells, fa.truth.person_visible_cells);
    more += fb.truth.person_visible_cells > fa.truth.person_visible_cells ? 1 : 0;
  }
  EXPECT_GT(more, 0);
}

}  // namespace
}  // namespace cellguard::sim
