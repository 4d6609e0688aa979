// The OpenNI2 source against OpenNI2's real "Dummy" device (Debian's libopenni2-0 ships its
// driver; it streams 320x240 1 mm depth at 30 fps).
#include "app/sensors/openni2/openni2_source.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace cellguard::sensors {
namespace {

geometry::CameraConfig dummyCamera(int width = 320, int height = 240) {
  geometry::CameraConfig camera;
  camera.intrinsics.width = width;
  camera.intrinsics.height = height;
  camera.rate_hz = 30.0;
  return camera;
}

TEST(OpenNi2Source, DummyDeliversFramesInOrder) {
  live::MonitorClock clock;
  auto source = makeOpenNi2Source("Dummy", dummyCamera(), config::LiveConfig{}, clock);
  ASSERT_TRUE(source);
  perception::DepthFrame frame;
  std::vector<perception::RobotState> joints;
  double previous = -1.0;
  double first = 0.0;
  std::uint64_t previous_index = 0;
  for (int i = 0; i < 10; ++i) {
    const double asked = clock.now();
    ASSERT_EQ(source->next(asked + 1.0, frame, joints), live::SourceStatus::kFrame) << i;
    EXPECT_EQ(frame.width, 320);
    EXPECT_EQ(frame.height, 240);
    ASSERT_EQ(frame.depth_mm.size(), 320u * 240u);
    EXPECT_EQ(frame.camera, 0);
    EXPECT_GT(frame.timestamp, previous);
    EXPECT_LE(frame.timestamp, clock.now());
    if (i > 0) {
      EXPECT_GT(frame.index, previous_index);
    }
    if (i == 0) first = frame.timestamp;
    previous = frame.timestamp;
    previous_index = frame.index;
  }
  EXPECT_TRUE(joints.empty());
  EXPECT_GT(std::count_if(frame.depth_mm.begin(), frame.depth_mm.end(),
                          [](std::uint16_t d) { return d > 0; }),
            100);  // the Dummy device draws a pattern of 2000 mm pixels
  EXPECT_LE(*std::max_element(frame.depth_mm.begin(), frame.depth_mm.end()), 10000);
  EXPECT_GT(previous - first, 9 * 0.020);  // 10 frames 33 ms apart, timed on arrival
  EXPECT_LT(previous - first, 9 * 0.100);
  const live::LinkHealth health = source->health();
  EXPECT_EQ(health.name, "openni2:Dummy");
  EXPECT_TRUE(health.connected);
  EXPECT_EQ(health.detail, "320x240@30fps 1mm");
  EXPECT_GE(health.rate_hz, 5.0);
  EXPECT_GE(health.last_message, previous);
}

TEST(OpenNi2Source, NextHonoursItsDeadline) {
  live::MonitorClock clock;
  auto source = makeOpenNi2Source("Dummy", dummyCamera(), config::LiveConfig{}, clock);
  perception::DepthFrame frame;
  std::vector<perception::RobotState> joints;
  ASSERT_EQ(source->next(clock.now() + 1.0, frame, joints), live::SourceStatus::kFrame);
  // Drain what queued meanwhile, then ask with a deadline shorter than a frame period.
  while (source->next(clock.now(), frame, joints) == live::SourceStatus::kFrame) {
  }
  const double t0 = clock.now();
  const live::SourceStatus status = source->next(t0 + 0.002, frame, joints);
  EXPECT_LT(clock.now() - t0, 0.02);
  EXPECT_TRUE(status == live::SourceStatus::kTimeout || status == live::SourceStatus::kFrame);
}

TEST(OpenNi2Source, WrongSizeListsTheModes) {
  live::MonitorClock clock;
  try {
    makeOpenNi2Source("Dummy", dummyCamera(512, 424), config::LiveConfig{}, clock);
    FAIL() << "opened a 512x424 stream on a 320x240 device";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("512x424"), std::string::npos) << message;
    EXPECT_NE(message.find("320x240@30fps 1mm"), std::string::npos) << message;
  }
}

TEST(OpenNi2Source, UnknownDeviceIsAnError) {
  live::MonitorClock clock;
  EXPECT_THROW(makeOpenNi2Source("no-such-device-uri", dummyCamera(), config::LiveConfig{}, clock),
               std::runtime_error);
}

TEST(OpenNi2Source, OpensAndClosesTwice) {
  live::MonitorClock clock;
  for (int round = 0; round < 2; ++round) {
    auto source = makeOpenNi2Source("Dummy", dummyCamera(), config::LiveConfig{}, clock);
    perception::DepthFrame frame;
    std::vector<perception::RobotState> joints;
    ASSERT_EQ(source->next(clock.now() + 1.0, frame, joints), live::SourceStatus::kFrame);
    EXPECT_EQ(frame.index, 0u);  // every source counts its own frames
  }
}

}  // namespace
}  // namespace cellguard::sensors
