// The IDL in app/ros2/idl against ROS 2's published message definitions: the DDS type names
// that rmw_cyclonedds_cpp uses, and the bytes on the wire. A sample is written through real
// Cyclone DDS (in-process, on the loopback configuration), taken back serialized (dds_takecdr),
// and compared with an encoding of the reference field list below by the CDR rules ROS 2 uses
// (XCDR1, little endian: each primitive aligned to its size counted from the end of the 4-byte
// encapsulation header, strings as uint32 length with the NUL + bytes + NUL, sequences as uint32
// count + elements). A field missing, added or out of order changes the bytes.
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <sstream>

#include "app/ros2/ros2_convert.hpp"
#include "app/ros2/ros2_names.hpp"
#include "app/ros2/ros2_participant.hpp"
#include "config/live_config.hpp"
#include "tests/ros2/loopback_dds.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard::ros2 {
namespace {

struct Field {
  std::string type, name;
};

// The reference definitions, field by field as published (comments and constants left out):
// https://github.com/ros2/rcl_interfaces/blob/humble/builtin_interfaces/msg/Time.msg
// https://github.com/ros2/common_interfaces/blob/humble/std_msgs/msg/Header.msg
// https://github.com/ros2/common_interfaces/blob/humble/sensor_msgs/msg/Image.msg
// https://github.com/ros2/common_interfaces/blob/humble/sensor_msgs/msg/JointState.msg
const std::map<std::string, std::vector<Field>> kReference = {
    {"builtin_interfaces/Time", {{"int32", "sec"}, {"uint32", "nanosec"}}},
    {"std_msgs/Header", {{"builtin_interfaces/Time", "stamp"}, {"string", "frame_id"}}},
    {"sensor_msgs/Image",
     {{"std_msgs/Header", "header"},
      {"uint32", "height"},
      {"uint32", "width"},
      {"string", "encoding"},
      {"uint8", "is_bigendian"},
      {"uint32", "step"},
      {"uint8[]", "data"}}},
    {"sensor_msgs/JointState",
     {{"std_msgs/Header", "header"},
      {"string[]", "name"},
      {"float64[]", "position"},
      {"float64[]", "velocity"},
      {"float64[]", "effort"}}},
};

/// CDR (XCDR1, little endian) of `type` from the reference, values by field path
/// ("header.stamp.sec"; sequences as space-separated elements).
class ReferenceCdr {
 public:
  explicit ReferenceCdr(std::map<std::string, std::string> values) : values_(std::move(values)) {
    bytes_ = {0x00, 0x01, 0x00, 0x00};  // encapsulation: CDR_LE, options 0
  }
  void encode(const std::string& type, const std::string& path = "") {
    for (const Field& f : kReference.at(type)) {
      const std::string p = path + f.name;
      if (kReference.count(f.type)) {
        encode(f.type, p + ".");
      } else if (f.type.size() > 2 && f.type.compare(f.type.size() - 2, 2, "[]") == 0) {
        std::istringstream in(values_.at(p));
        std::vector<std::string> items;
        for (std::string item; in >> item;) items.push_back(item);
        put<std::uint32_t>(static_cast<std::uint32_t>(items.size()));
        for (const std::string& item : items) primitive(f.type.substr(0, f.type.size() - 2), item);
      } else {
        primitive(f.type, values_.at(p));
      }
    }
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void primitive(const std::string& type, const std::string& v) {
    if (type == "int32") return put<std::int32_t>(std::stoi(v));
    if (type == "uint32") return put<std::uint32_t>(static_cast<std::uint32_t>(std::stoul(v)));
    if (type == "uint8") return put<std::uint8_t>(static_cast<std::uint8_t>(std::stoul(v)));
    if (type == "float64") return put<double>(std::stod(v));
    ASSERT_EQ(type, "string");
    put<std::uint32_t>(static_cast<std::uint32_t>(v.size() + 1));
    bytes_.insert(bytes_.end(), v.begin(), v.end());
    bytes_.push_back(0);
  }
  template <class T>
  void put(T value) {
    while ((bytes_.size() - 4) % sizeof(T) != 0) bytes_.push_back(0);
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));  // little-endian host (x86, arm64)
    bytes_.insert(bytes_.end(), raw, raw + sizeof(T));
  }

  std::map<std::string, std::string> values_;
  std::vector<std::uint8_t> bytes_;
};

class Ros2Types : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto dir = test::scratchDir("ros2_types");
    test::useLoopbackDds(dir);
  }

  /// `sample` written on `topic` and taken back serialized, as it goes on the wire.
  template <class Message>
  std::vector<std::uint8_t> wire(const std::string& topic, const dds_topic_descriptor_t* type,
                                 const Message& sample) {
    const auto participant = Participant::acquire();
    Entity reader = participant->reader(topic, type, Qos::kDefault, 1);
    Entity writer = participant->writer(topic, type, Qos::kDefault, 1);
    EXPECT_EQ(dds_write(writer.get(), &sample), DDS_RETCODE_OK);
    std::vector<std::uint8_t> bytes;
    for (int i = 0; i < 200 && bytes.empty(); ++i) {
      struct ddsi_serdata* data = nullptr;
      dds_sample_info_t info;
      if (dds_takecdr(reader.get(), &data, 1, &info, DDS_ANY_STATE) == 1) {
        bytes.resize(ddsi_serdata_size(data));
        ddsi_serdata_to_ser(data, 0, bytes.size(), bytes.data());
        ddsi_serdata_unref(data);
      } else {
        dds_sleepfor(DDS_MSECS(10));
      }
    }
    // Cyclone pads the serialized sample to a multiple of 4 (noted in the options bytes).
    return bytes;
  }
};

std::vector<std::uint8_t> unpadded(std::vector<std::uint8_t> bytes) {
  if (bytes.size() >= 4) bytes.resize(bytes.size() - (bytes[3] & 0x3));
  if (bytes.size() >= 4) bytes[3] = 0;
  return bytes;
}

TEST_F(Ros2Types, TypeNamesAreRos2s) {
  EXPECT_STREQ(sensor_msgs_msg_dds__Image__desc.m_typename, "sensor_msgs::msg::dds_::Image_");
  EXPECT_STREQ(sensor_msgs_msg_dds__JointState__desc.m_typename,
               "sensor_msgs::msg::dds_::JointState_");
  EXPECT_STREQ(sensor_msgs_msg_dds__CameraInfo__desc.m_typename,
               "sensor_msgs::msg::dds_::CameraInfo_");
  EXPECT_STREQ(nav_msgs_msg_dds__OccupancyGrid__desc.m_typename,
               "nav_msgs::msg::dds_::OccupancyGrid_");
}

TEST_F(Ros2Types, ImageOnTheWireIsTheReferenceLayout) {
  std::uint8_t pixels[] = {9, 8, 7, 6, 5};
  Image image{};
  image.header.stamp.sec = -3;
  image.header.stamp.nanosec = 123456789;
  image.header.frame_id = const_cast<char*>("cam");
  image.height = 1;
  image.width = 2;
  image.encoding = const_cast<char*>("16UC1");
  image.is_bigendian = 1;
  image.step = 4;
  image.data._buffer = pixels;
  image.data._length = image.data._maximum = 5;
  ReferenceCdr reference({{"header.stamp.sec", "-3"},
                          {"header.stamp.nanosec", "123456789"},
                          {"header.frame_id", "cam"},
                          {"height", "1"},
                          {"width", "2"},
                          {"encoding", "16UC1"},
                          {"is_bigendian", "1"},
                          {"step", "4"},
                          {"data", "9 8 7 6 5"}});
  reference.encode("sensor_msgs/Image");
  EXPECT_EQ(unpadded(wire("/types/image", &sensor_msgs_msg_dds__Image__desc, image)),
            reference.bytes());
}

TEST_F(Ros2Types, JointStateOnTheWireIsTheReferenceLayout) {
  const char* names[] = {"elbow_joint", "wrist_1_joint"};
  double position[] = {0.5, -1.25}, velocity[] = {2.0};
  JointState js{};
  js.header.stamp.sec = 7;
  js.header.frame_id = const_cast<char*>("");
  js.name._buffer = const_cast<char**>(names);
  js.name._length = js.name._maximum = 2;
  js.position._buffer = position;
  js.position._length = js.position._maximum = 2;
  js.velocity._buffer = velocity;
  js.velocity._length = js.velocity._maximum = 1;
  ReferenceCdr reference({{"header.stamp.sec", "7"},
                          {"header.stamp.nanosec", "0"},
                          {"header.frame_id", ""},
                          {"name", "elbow_joint wrist_1_joint"},
                          {"position", "0.5 -1.25"},
                          {"velocity", "2.0"},
                          {"effort", ""}});
  reference.encode("sensor_msgs/JointState");
  EXPECT_EQ(unpadded(wire("/types/joint_states", &sensor_msgs_msg_dds__JointState__desc, js)),
            reference.bytes());
}

TEST(Ros2Names, TopicsFollowRos2sMapping) {
  EXPECT_EQ(ddsTopic("/camera/depth/image_raw"), "rt/camera/depth/image_raw");
  EXPECT_EQ(ddsTopic("joint_states"), "rt/joint_states");
  EXPECT_THROW(ddsTopic("/a//b"), std::invalid_argument);
  EXPECT_THROW(ddsTopic("/"), std::invalid_argument);
  EXPECT_EQ(privateTopic("cellguard", "state"), "/cellguard/state");
  EXPECT_EQ(privateTopic("/cell_1", "zones"), "/cell_1/zones");
  EXPECT_EQ(cameraInfoTopic("/camera/depth/image_raw"), "/camera/depth/camera_info");
}

TEST(Ros2Convert, DepthInBothEncodingsAndRefusals) {
  std::uint16_t mm[] = {1000, 0, 65535, 1234};
  Image image{};
  image.width = 2;
  image.height = 2;
  image.step = 4;
  image.encoding = const_cast<char*>("16UC1");
  image.data._buffer = reinterpret_cast<std::uint8_t*>(mm);
  image.data._length = sizeof mm;
  perception::DepthFrame frame;
  ASSERT_EQ(convertDepth(image, 2, 2, frame), "");
  EXPECT_EQ(frame.depth_mm, (std::vector<std::uint16_t>{1000, 0, 65535, 1234}));
  float m[] = {1.0f, NAN, -1.0f, 70.0f};
  image.encoding = const_cast<char*>("32FC1");
  image.step = 8;
  image.data._buffer = reinterpret_cast<std::uint8_t*>(m);
  image.data._length = sizeof m;
  ASSERT_EQ(convertDepth(image, 2, 2, frame), "");
  EXPECT_EQ(frame.depth_mm, (std::vector<std::uint16_t>{1000, 0, 0, 0}));
  EXPECT_NE(convertDepth(image, 4, 2, frame).find("refused: the camera is 4x2"), std::string::npos);
  image.data._length = 8;
  EXPECT_NE(convertDepth(image, 2, 2, frame).find("do not hold its pixels"), std::string::npos);
  image.encoding = const_cast<char*>("mono16");
  EXPECT_NE(convertDepth(image, 2, 2, frame).find("'mono16' refused"), std::string::npos);
}

TEST(Ros2Convert, JointsByName) {
  const char* names[] = {"wrist_3_joint", "elbow_joint",   "shoulder_pan_joint", "wrist_1_joint",
                         "gripper",       "wrist_2_joint", "shoulder_lift_joint"};
  double position[] = {0.6, 0.3, 0.1, 0.4, 9.0, 0.5, 0.2};
  JointState js{};
  js.name._buffer = const_cast<char**>(names);
  js.name._length = 7;
  js.position._buffer = position;
  js.position._length = 7;
  perception::RobotState state;
  ASSERT_EQ(mapJoints(js, config::Ros2Config{}.joint_names, state), "");
  EXPECT_TRUE(state.valid);
  EXPECT_EQ(state.q, (geometry::JointVector{0.1, 0.2, 0.3, 0.4, 0.5, 0.6}));
  js.name._length = js.position._length = 6;
  perception::RobotState partial;
  EXPECT_EQ(mapJoints(js, config::Ros2Config{}.joint_names, partial),
            "joint_states lacks shoulder_lift_joint");
  EXPECT_FALSE(partial.valid);
}

}  // namespace
}  // namespace cellguard::ros2
