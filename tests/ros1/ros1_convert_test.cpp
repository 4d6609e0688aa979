#include "app/ros1/ros1_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace cellguard::ros1 {
namespace {

sensor_msgs::Image floatImage(const std::vector<float>& metres, int width, int height) {
  sensor_msgs::Image image;
  image.encoding = "32FC1";
  image.width = width;
  image.height = height;
  image.step = width * 4;
  image.data.resize(metres.size() * 4);
  for (std::size_t i = 0; i < metres.size(); ++i) std::memcpy(&image.data[i * 4], &metres[i], 4);
  return image;
}

TEST(Ros1Convert, MetresBecomeMillimetresAndInvalidBecomesZero) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const auto image = floatImage({1.2345f, nan, inf, -1.0f, 0.0f, 70.0f}, 3, 2);
  perception::DepthFrame frame;
  ASSERT_EQ(convertDepth(image, 3, 2, frame), "");
  EXPECT_EQ(frame.depth_mm, (std::vector<std::uint16_t>{1235, 0, 0, 0, 0, 0}));
}

TEST(Ros1Convert, HonoursStepAndByteOrder) {
  sensor_msgs::Image image;
  image.encoding = "16UC1";
  image.width = 2;
  image.height = 2;
  image.step = 6;  // 2 bytes of padding per row
  image.is_bigendian = 1;
  image.data = {0x03, 0xe8, 0x07, 0xd0, 0xaa, 0xaa, 0x00, 0x01, 0xff, 0xff, 0xbb, 0xbb};
  perception::DepthFrame frame;
  ASSERT_EQ(convertDepth(image, 2, 2, frame), "");
  EXPECT_EQ(frame.depth_mm, (std::vector<std::uint16_t>{1000, 2000, 1, 65535}));
  image.data.resize(11);
  EXPECT_NE(convertDepth(image, 2, 2, frame).find("do not hold"), std::string::npos);
}

TEST(Ros1Convert, RefusesOtherEncodingsAndSizes) {
  sensor_msgs::Image image;
  image.encoding = "mono16";
  image.width = 2;
  image.height = 1;
  image.step = 4;
  image.data.resize(4);
  perception::DepthFrame frame;
  EXPECT_EQ(convertDepth(image, 2, 1, frame),
            "encoding 'mono16' refused (REP 118: 16UC1 [mm] or 32FC1 [m])");
  image.encoding = "16UC1";
  EXPECT_EQ(convertDepth(image, 4, 1, frame), "image 2x1 refused: the camera is 4x1");
}

TEST(Ros1Convert, CameraInfoAgainstTheCell) {
  geometry::Intrinsics cell;
  sensor_msgs::CameraInfo info;
  info.width = cell.width;
  info.height = cell.height;
  info.K = {cell.fx, 0, cell.cx, 0, cell.fy, cell.cy, 0, 0, 1};
  EXPECT_EQ(checkCameraInfo(info, cell), "");
  info.K[0] = cell.fx * 1.02;
  info.height = 480;
  const std::string problem = checkCameraInfo(info, cell);
  EXPECT_NE(problem.find("size 512x480 vs 512x424"), std::string::npos) << problem;
  EXPECT_NE(problem.find("focal"), std::string::npos) << problem;
  EXPECT_EQ(problem.find("centre"), std::string::npos) << problem;
}

TEST(Ros1Convert, JointsByName) {
  const std::vector<std::string> names = {"a", "b", "c", "d", "e", "f"};
  sensor_msgs::JointState message;
  message.name = {"f", "extra", "e", "d", "c", "b", "a"};
  message.position = {6, 99, 5, 4, 3, 2, 1};
  perception::RobotState state;
  ASSERT_EQ(mapJoints(message, names, state), "");
  EXPECT_TRUE(state.valid);
  EXPECT_EQ(state.q, (geometry::JointVector{1, 2, 3, 4, 5, 6}));
  message.name = {"a", "b", "c", "d"};
  message.position = {1, 2, 3, 4};
  perception::RobotState partial;
  EXPECT_EQ(mapJoints(message, names, partial), "joint_states lacks e, f");
  EXPECT_FALSE(partial.valid);
  message.position.pop_back();
  EXPECT_NE(mapJoints(message, names, partial).find("4 names but 3 positions"), std::string::npos);
}

TEST(Ros1Convert, CameraInfoTopicBesideTheImage) {
  EXPECT_EQ(cameraInfoTopic("/kinect2/sd/image_depth_rect"), "/kinect2/sd/camera_info");
  EXPECT_EQ(cameraInfoTopic("/camera/depth/image_rect_raw"), "/camera/depth/camera_info");
  EXPECT_EQ(cameraInfoTopic("depth"), "camera_info");
}

}  // namespace
}  // namespace cellguard::ros1
