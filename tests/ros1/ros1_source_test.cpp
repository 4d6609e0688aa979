// The ros1 source against a real roscore, fed by a roscpp publisher in the test.
#include "app/ros1/ros1_source.hpp"

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>

#include <cstring>
#include <opencv2/imgcodecs.hpp>

#include "tests/ros1/ros1_test_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::ros1 {
namespace {

const char* const kTopic = "/test_cam/depth/image_rect_raw";

using test::waitFor;

/// A depth image in mm: the TUM RGB-D frame when the shared data is there (its PNG stores
/// 5000 units per metre), else a synthetic ramp with holes.
perception::DepthFrame referenceDepth() {
  perception::DepthFrame frame;
  const auto tum = test::dataPath("tum_rgbd_single_frame/TUM_depth.png");
  const cv::Mat png =
      std::filesystem::exists(tum) ? cv::imread(tum.string(), cv::IMREAD_UNCHANGED) : cv::Mat();
  if (!png.empty() && png.type() == CV_16UC1) {
    frame.width = png.cols;
    frame.height = png.rows;
    for (int y = 0; y < png.rows; ++y) {
      for (int x = 0; x < png.cols; ++x) {
        frame.depth_mm.push_back(static_cast<std::uint16_t>(png.at<std::uint16_t>(y, x) / 5));
      }
    }
    return frame;
  }
  frame.width = 80;
  frame.height = 60;
  for (int i = 0; i < frame.width * frame.height; ++i) {
    frame.depth_mm.push_back(i % 97 == 0 ? 0 : static_cast<std::uint16_t>(500 + i));
  }
  return frame;
}

sensor_msgs::Image toImage(const perception::DepthFrame& depth, bool metres, std::uint16_t mark) {
  sensor_msgs::Image image;
  image.width = depth.width;
  image.height = depth.height;
  image.encoding = metres ? "32FC1" : "16UC1";
  image.step = depth.width * (metres ? 4 : 2);
  image.data.resize(image.step * image.height);
  for (std::size_t i = 0; i < depth.depth_mm.size(); ++i) {
    const std::uint16_t mm = i == 0 ? mark : depth.depth_mm[i];
    if (metres) {
      const float m = mm == 0 ? std::numeric_limits<float>::quiet_NaN() : mm / 1000.0f;
      std::memcpy(&image.data[i * 4], &m, 4);
    } else {
      std::memcpy(&image.data[i * 2], &mm, 2);
    }
  }
  return image;
}

class Ros1SourceTest : public test::RosCoreTest {
 protected:
  void SetUp() override {
    test::RosCoreTest::SetUp();
    if (HasFatalFailure()) return;
    depth_ = referenceDepth();
    camera_.intrinsics.width = depth_.width;
    camera_.intrinsics.height = depth_.height;
    source_ = makeRos1Source(kTopic, camera_, live_, clock_);
    advertise();
  }
  void advertise() {
    ros::NodeHandle nh;
    images_ = nh.advertise<sensor_msgs::Image>(kTopic, 10);
    infos_ = nh.advertise<sensor_msgs::CameraInfo>("/test_cam/depth/camera_info", 1);
    joints_ = nh.advertise<sensor_msgs::JointState>("/joint_states", 10);
    ASSERT_TRUE(waitFor([&] { return images_.getNumSubscribers() > 0; }, 5.0));
    ASSERT_TRUE(waitFor([&] { return joints_.getNumSubscribers() > 0; }, 5.0));
    ASSERT_TRUE(waitFor([&] { return infos_.getNumSubscribers() > 0; }, 5.0));
  }
  live::SourceStatus next(perception::DepthFrame& frame, double wait = 2.0) {
    joints_seen_.clear();
    return source_->next(clock_.now() + wait, frame, joints_seen_);
  }

  perception::DepthFrame depth_;
  geometry::CameraConfig camera_;
  config::LiveConfig live_;
  live::MonitorClock clock_;
  std::unique_ptr<live::FrameSource> source_;
  ros::Publisher images_, infos_, joints_;
  std::vector<perception::RobotState> joints_seen_;
};

TEST_F(Ros1SourceTest, DeliversBothEncodingsConvertedAndInOrder) {
  for (std::uint16_t k = 0; k < 4; ++k) {
    images_.publish(toImage(depth_, k % 2 == 1, static_cast<std::uint16_t>(1000 + k)));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  double previous = -1.0;
  for (std::uint16_t k = 0; k < 4; ++k) {
    perception::DepthFrame frame;
    ASSERT_EQ(next(frame), live::SourceStatus::kFrame) << k;
    EXPECT_EQ(frame.index, k);
    EXPECT_GT(frame.timestamp, previous);
    previous = frame.timestamp;
    ASSERT_EQ(frame.width, depth_.width);
    ASSERT_EQ(frame.height, depth_.height);
    EXPECT_EQ(frame.depth_mm[0], 1000 + k);
    EXPECT_TRUE(
        std::equal(frame.depth_mm.begin() + 1, frame.depth_mm.end(), depth_.depth_mm.begin() + 1))
        << (k % 2 ? "32FC1" : "16UC1");
  }
  perception::DepthFrame none;
  EXPECT_EQ(next(none, 0.05), live::SourceStatus::kTimeout);
  const live::LinkHealth health = source_->health();
  EXPECT_TRUE(health.connected);
  EXPECT_EQ(health.name, std::string("ros1:") + kTopic);
  EXPECT_EQ(health.detail, std::string("receiving ") + kTopic);
}

TEST_F(Ros1SourceTest, DropsWrongEncodingAndWrongSize) {
  sensor_msgs::Image mono = toImage(depth_, false, 1);
  mono.encoding = "mono16";
  images_.publish(mono);
  perception::DepthFrame frame;
  EXPECT_EQ(next(frame, 0.3), live::SourceStatus::kTimeout);
  EXPECT_NE(source_->health().detail.find("encoding 'mono16' refused"), std::string::npos)
      << source_->health().detail;
  perception::DepthFrame small = depth_;
  small.width /= 2;
  small.height /= 2;
  small.depth_mm.resize(static_cast<std::size_t>(small.width) * small.height);
  images_.publish(toImage(small, false, 1));
  EXPECT_EQ(next(frame, 0.3), live::SourceStatus::kTimeout);
  EXPECT_NE(source_->health().detail.find("refused: the camera is"), std::string::npos)
      << source_->health().detail;
  images_.publish(toImage(depth_, false, 7));
  ASSERT_EQ(next(frame), live::SourceStatus::kFrame);
  EXPECT_EQ(frame.index, 0u);  // the dropped ones were never frames
  EXPECT_EQ(frame.depth_mm[0], 7);
}

TEST_F(Ros1SourceTest, ReportsACameraInfoThatDiffers) {
  sensor_msgs::CameraInfo info;
  info.width = depth_.width;
  info.height = depth_.height;
  const geometry::Intrinsics& k = camera_.intrinsics;
  info.K = {k.fx * 1.1, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  infos_.publish(info);
  ASSERT_TRUE(waitFor(
      [&] { return source_->health().detail.find("camera_info differs") != std::string::npos; },
      2.0));
  info.K[0] = k.fx;
  infos_.publish(info);
  ASSERT_TRUE(waitFor(
      [&] { return source_->health().detail.find("camera_info") == std::string::npos; }, 2.0));
}

TEST_F(Ros1SourceTest, MapsJointsByName) {
  sensor_msgs::JointState message;
  message.name = {"wrist_3_joint", "elbow_joint",   "shoulder_pan_joint", "wrist_1_joint",
                  "gripper",       "wrist_2_joint", "shoulder_lift_joint"};
  message.position = {0.6, 0.3, 0.1, 0.4, 9.0, 0.5, 0.2};
  joints_.publish(message);
  message.name.pop_back();  // no shoulder_lift_joint: dropped
  message.position.pop_back();
  joints_.publish(message);
  std::vector<perception::RobotState> all;
  ASSERT_TRUE(waitFor(
      [&] {
        perception::DepthFrame frame;
        source_->next(clock_.now() + 0.02, frame, all);
        return source_->health().detail.find("lacks shoulder_lift_joint") != std::string::npos;
      },
      2.0));
  ASSERT_EQ(all.size(), 1u);
  EXPECT_TRUE(all[0].valid);
  EXPECT_EQ(all[0].q, (geometry::JointVector{0.1, 0.2, 0.3, 0.4, 0.5, 0.6}));
  EXPECT_GT(all[0].timestamp, 0.0);
  EXPECT_LE(all[0].timestamp, clock_.now());
}

TEST_F(Ros1SourceTest, MasterLostIsDisconnectedAndComesBack) {
  images_.publish(toImage(depth_, false, 1));
  perception::DepthFrame frame;
  ASSERT_EQ(next(frame), live::SourceStatus::kFrame);
  test::RosCore::instance().stop();
  ASSERT_TRUE(waitFor([&] { return next(frame, 0.05) == live::SourceStatus::kDisconnected; }, 5.0));
  EXPECT_FALSE(source_->health().connected);
  EXPECT_NE(source_->health().detail.find("master not reachable"), std::string::npos);
  // A new roscore knows nobody: the source subscribes again, and so must the test's publisher.
  ASSERT_TRUE(test::RosCore::instance().start());
  images_.shutdown();
  infos_.shutdown();
  joints_.shutdown();
  std::this_thread::sleep_for(std::chrono::milliseconds(700));  // one master check
  advertise();
  images_.publish(toImage(depth_, false, 2));
  ASSERT_EQ(next(frame), live::SourceStatus::kFrame);
  EXPECT_EQ(frame.depth_mm[0], 2);
  EXPECT_GE(source_->health().reconnects, 1u);
}

}  // namespace
}  // namespace cellguard::ros1
