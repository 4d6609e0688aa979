// cellguard_ros2_peer: the other side of the ROS 2 tests, a plain Cyclone DDS program built from
// the same IDL (app/ros2/idl) but not from cellguard_ros2, as a ROS 2 camera driver, robot driver
// and subscriber would be. It plays a recorded dataset as ROS 2 topics, paced at its recorded
// times: sensor_msgs/msg/Image (16UC1 mm, or 32FC1 m with --metres) on --depth-topic, its
// camera_info beside it, sensor_msgs/msg/JointState on /joint_states (UR joint names), and
// records what cellguard's ros2 link publishes under /NODE/ (state, safe_to_move, min_distance,
// zones), one line per message: "<seconds since start> <topic> <value>".
//
//   cellguard_ros2_peer --dataset DIR --depth-topic /camera/depth/image_raw --log FILE
//                       [--node cellguard] [--metres] [--wait 10] [--linger 1.5]
//
// It starts publishing once a reader matched the depth topic (at most --wait s), and exits
// --linger s after the last frame. Domain from ROS_DOMAIN_ID, network from CYCLONEDDS_URI.
// Exit status: 0 done, 1 bad arguments or data, 2 no reader of the depth topic in time.
#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "app/dataset/dataset_reader.hpp"
#include "config/cell_config.hpp"
#include "nav_msgs/msg/OccupancyGrid.h"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"
#include "sensor_msgs/msg/JointState.h"
#include "std_msgs/msg/Bool.h"
#include "std_msgs/msg/Float32.h"
#include "std_msgs/msg/String.h"

namespace {

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

struct Options {
  std::string dataset, depth_topic, log, node = "cellguard";
  bool metres = false;
  double wait = 10.0, linger = 1.5;
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--metres") {
      o.metres = true;
    } else if (a == "--dataset" && has_value) {
      o.dataset = argv[++i];
    } else if (a == "--depth-topic" && has_value) {
      o.depth_topic = argv[++i];
    } else if (a == "--log" && has_value) {
      o.log = argv[++i];
    } else if (a == "--node" && has_value) {
      o.node = argv[++i];
    } else if (a == "--wait" && has_value) {
      o.wait = std::atof(argv[++i]);
    } else if (a == "--linger" && has_value) {
      o.linger = std::atof(argv[++i]);
    } else {
      return false;
    }
  }
  return !o.dataset.empty() && !o.depth_topic.empty() && !o.log.empty();
}

dds_qos_t* qos(bool reliable, bool latched, int depth) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(q, latched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  return q;
}

dds_entity_t endpoint(dds_entity_t participant, bool writer, const std::string& ros_topic,
                      const dds_topic_descriptor_t* type, dds_qos_t* q) {
  const std::string name = "rt" + ros_topic;  // ROS 2's mapping of /a/b
  const dds_entity_t topic = dds_create_topic(participant, type, name.c_str(), nullptr, nullptr);
  const dds_entity_t e = topic < 0 ? topic
                         : writer  ? dds_create_writer(participant, topic, q, nullptr)
                                   : dds_create_reader(participant, topic, q, nullptr);
  dds_delete_qos(q);
  if (e < 0) {
    std::cerr << "ros2_peer: " << name << ": " << dds_strretcode(e) << "\n";
    std::exit(1);
  }
  return e;
}

/// The dataset's frame as a ROS 2 Image; `bytes` holds its data.
sensor_msgs_msg_dds__Image_ image(const cellguard::perception::DepthFrame& f, bool metres,
                                  std::vector<std::uint8_t>& bytes) {
  const std::size_t pixel = metres ? 4 : 2;
  bytes.resize(f.depth_mm.size() * pixel);
  for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
    if (metres) {
      const float m = f.depth_mm[i] == 0 ? NAN : f.depth_mm[i] / 1000.0f;
      std::memcpy(&bytes[i * 4], &m, 4);
    } else {
      std::memcpy(&bytes[i * 2], &f.depth_mm[i], 2);
    }
  }
  sensor_msgs_msg_dds__Image_ m{};
  m.header.frame_id = const_cast<char*>("camera_depth_optical_frame");
  m.height = static_cast<std::uint32_t>(f.height);
  m.width = static_cast<std::uint32_t>(f.width);
  m.encoding = const_cast<char*>(metres ? "32FC1" : "16UC1");
  m.is_bigendian = 0;  // x86
  m.step = static_cast<std::uint32_t>(f.width * pixel);
  m.data._buffer = bytes.data();
  m.data._length = m.data._maximum = static_cast<std::uint32_t>(bytes.size());
  return m;
}

/// Everything cellguard's link publishes, logged as it arrives.
class Recorder {
 public:
  Recorder(dds_entity_t participant, const std::string& node, const std::string& log)
      : out_(log), start_(Clock::now()) {
    const std::string ns = "/" + node + "/";
    state_ = endpoint(participant, false, ns + "state", &std_msgs_msg_dds__String__desc,
                      qos(true, true, 100));
    safe_ = endpoint(participant, false, ns + "safe_to_move", &std_msgs_msg_dds__Bool__desc,
                     qos(true, true, 1000));
    distance_ = endpoint(participant, false, ns + "min_distance", &std_msgs_msg_dds__Float32__desc,
                         qos(true, false, 1000));
    zones_ = endpoint(participant, false, ns + "zones", &nav_msgs_msg_dds__OccupancyGrid__desc,
                      qos(true, true, 10));
  }

  void poll() {
    take<std_msgs_msg_dds__String_>(state_, [&](const auto& m) { line("state", m.data); });
    take<std_msgs_msg_dds__Bool_>(
        safe_, [&](const auto& m) { line("safe_to_move", m.data ? "true" : "false"); });
    take<std_msgs_msg_dds__Float32_>(
        distance_, [&](const auto& m) { line("min_distance", std::to_string(m.data)); });
    take<nav_msgs_msg_dds__OccupancyGrid_>(zones_, [&](const auto& m) {
      int danger = 0, robot = 0;
      for (std::uint32_t i = 0; i < m.data._length; ++i) {
        danger += m.data._buffer[i] == 100 ? 1 : 0;
        robot += m.data._buffer[i] == 50 ? 1 : 0;
      }
      line("zones", std::to_string(m.info.width) + "x" + std::to_string(m.info.height) + " " +
                        std::to_string(m.info.resolution) + " " + m.header.frame_id + " " +
                        std::to_string(danger) + " " + std::to_string(robot));
    });
    out_.flush();
  }

 private:
  template <class Message, class Use>
  void take(dds_entity_t reader, Use use) {
    for (;;) {
      void* samples[1] = {nullptr};
      dds_sample_info_t info;
      const dds_return_t n = dds_take(reader, samples, &info, 1, 1);
      if (n <= 0) return;
      if (info.valid_data) use(*static_cast<const Message*>(samples[0]));
      dds_return_loan(reader, samples, n);
    }
  }
  void line(const char* topic, const std::string& value) {
    out_ << std::chrono::duration<double>(Clock::now() - start_).count() << " " << topic << " "
         << value << "\n";
  }

  std::ofstream out_;
  Clock::time_point start_;
  dds_entity_t state_, safe_, distance_, zones_;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::cerr << "usage: cellguard_ros2_peer --dataset DIR --depth-topic TOPIC --log FILE "
                 "[--node NAME] [--metres] [--wait S] [--linger S]\n";
    return 1;
  }
  namespace ds = cellguard::dataset;
  ds::DatasetListing listing;
  cellguard::geometry::Intrinsics k;
  try {
    listing = ds::listDataset(o.dataset);
    k = cellguard::config::loadCellConfig(listing.cell_file).cameras.at(0).intrinsics;
  } catch (const std::exception& e) {
    std::cerr << "ros2_peer: " << e.what() << "\n";
    return 1;
  }
  const char* domain_text = std::getenv("ROS_DOMAIN_ID");
  const int domain = domain_text ? std::atoi(domain_text) : 0;
  const dds_entity_t participant = dds_create_participant(domain, nullptr, nullptr);
  if (participant < 0) {
    std::cerr << "ros2_peer: participant: " << dds_strretcode(participant) << "\n";
    return 1;
  }
  const std::string info_topic = o.depth_topic.substr(0, o.depth_topic.rfind('/')) + "/camera_info";
  const dds_entity_t images = endpoint(participant, true, o.depth_topic,
                                       &sensor_msgs_msg_dds__Image__desc, qos(true, false, 5));
  const dds_entity_t infos = endpoint(participant, true, info_topic,
                                      &sensor_msgs_msg_dds__CameraInfo__desc, qos(true, false, 1));
  const dds_entity_t joints =
      endpoint(participant, true, "/joint_states", &sensor_msgs_msg_dds__JointState__desc,
               qos(true, false, 10));
  Recorder recorder(participant, o.node, o.log);

  const Clock::time_point wait_end = Clock::now() + seconds(o.wait);
  dds_publication_matched_status_t matched{};
  while (dds_get_publication_matched_status(images, &matched) == 0 && matched.current_count == 0) {
    if (Clock::now() >= wait_end) {
      std::cerr << "ros2_peer: no reader of " << o.depth_topic << " within " << o.wait << " s\n";
      dds_delete(participant);
      return 2;
    }
    recorder.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the other readers match too

  sensor_msgs_msg_dds__CameraInfo_ info{};
  info.header.frame_id = const_cast<char*>("camera_depth_optical_frame");
  info.width = static_cast<std::uint32_t>(k.width);
  info.height = static_cast<std::uint32_t>(k.height);
  info.distortion_model = const_cast<char*>("plumb_bob");
  const double kk[9] = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  std::memcpy(info.k, kk, sizeof kk);
  info.r[0] = info.r[4] = info.r[8] = 1.0;
  const double pp[12] = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
  std::memcpy(info.p, pp, sizeof pp);

  const char* names[6] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                          "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  const Clock::time_point start = Clock::now();
  const double t0 = listing.frames.empty() ? 0.0 : listing.frames.front().timestamp;
  const auto waitUntil = [&](double t) {
    const Clock::time_point due = start + seconds(t - t0);
    for (Clock::time_point now = Clock::now(); now < due; now = Clock::now()) {
      recorder.poll();
      std::this_thread::sleep_until(std::min(due, now + std::chrono::milliseconds(2)));
    }
  };
  // Joint readings at their own times (a robot driver publishes them continuously), frames at
  // theirs, each frame read from disk before it is due.
  std::size_t next_joint = 0, published = 0;
  std::vector<std::uint8_t> bytes;
  for (const ds::FrameRef& ref : listing.frames) {
    cellguard::perception::DepthFrame frame;
    try {
      frame = ds::readFrame(ref, k.width, k.height);
    } catch (const std::exception& e) {
      std::cerr << "ros2_peer: " << e.what() << "\n";
      return 1;
    }
    for (; next_joint < listing.joints.size() &&
           listing.joints[next_joint].timestamp <= ref.timestamp;
         ++next_joint) {
      const cellguard::perception::RobotState& reading = listing.joints[next_joint];
      waitUntil(reading.timestamp);
      double q[6];
      for (std::size_t j = 0; j < 6; ++j) q[j] = reading.q[j];
      sensor_msgs_msg_dds__JointState_ js{};
      js.name._buffer = const_cast<char**>(names);
      js.name._length = js.name._maximum = 6;
      js.position._buffer = q;
      js.position._length = js.position._maximum = 6;
      dds_write(joints, &js);
    }
    waitUntil(ref.timestamp);
    const auto m = image(frame, o.metres, bytes);
    dds_write(images, &m);
    dds_write(infos, &info);
    ++published;
  }
  const Clock::time_point end = Clock::now() + seconds(o.linger);
  while (Clock::now() < end) {
    recorder.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  recorder.poll();
  std::cout << "ros2_peer: published " << published << " frames on " << o.depth_topic << "\n";
  dds_delete(participant);
  return 0;
}
