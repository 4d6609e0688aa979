#include "app/ros_common/ros_convert.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace cellguard::rosmsg {
namespace {

bool hostIsBigEndian() {
  const std::uint16_t one = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &one, 1);
  return first == 0;
}

template <class T>
T readValue(const std::uint8_t* bytes, bool swap) {
  std::uint8_t copy[sizeof(T)];
  for (std::size_t i = 0; i < sizeof(T); ++i) copy[i] = bytes[swap ? sizeof(T) - 1 - i : i];
  T value;
  std::memcpy(&value, copy, sizeof(T));
  return value;
}

std::uint16_t metresToMm(float metres) {
  if (!std::isfinite(metres) || metres <= 0.0f) return 0;
  const double mm = std::round(static_cast<double>(metres) * 1000.0);
  return mm > 65535.0 ? 0 : static_cast<std::uint16_t>(mm);
}

}  // namespace

std::string convertDepth(const ImageView& image, int width, int height,
                         perception::DepthFrame& frame) {
  const bool mm = image.encoding == "16UC1";
  if (!mm && image.encoding != "32FC1") {
    return "encoding '" + image.encoding + "' refused (REP 118: 16UC1 [mm] or 32FC1 [m])";
  }
  if (static_cast<int>(image.width) != width || static_cast<int>(image.height) != height) {
    return "image " + std::to_string(image.width) + "x" + std::to_string(image.height) +
           " refused: the camera is " + std::to_string(width) + "x" + std::to_string(height);
  }
  const std::size_t pixel = mm ? 2 : 4;
  const std::size_t step = image.step;
  if (step < image.width * pixel || image.size < step * image.height || image.data == nullptr) {
    return "image refused: step " + std::to_string(step) + " and " + std::to_string(image.size) +
           " bytes do not hold its pixels";
  }
  const bool swap = image.big_endian != hostIsBigEndian();
  frame.width = width;
  frame.height = height;
  frame.depth_mm.resize(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = image.data + static_cast<std::size_t>(y) * step;
    std::uint16_t* out = frame.depth_mm.data() + static_cast<std::size_t>(y) * width;
    for (int x = 0; x < width; ++x) {
      out[x] = mm ? readValue<std::uint16_t>(row + x * pixel, swap)
                  : metresToMm(readValue<float>(row + x * pixel, swap));
    }
  }
  return {};
}

std::string checkCameraInfo(const CameraInfoView& info, const geometry::Intrinsics& cell) {
  std::string problems;
  const auto add = [&](const std::string& what) {
    problems += (problems.empty() ? "" : "; ") + what;
  };
  if (static_cast<int>(info.width) != cell.width || static_cast<int>(info.height) != cell.height) {
    add("size " + std::to_string(info.width) + "x" + std::to_string(info.height) + " vs " +
        std::to_string(cell.width) + "x" + std::to_string(cell.height));
  }
  const auto near = [](double a, double b, double tolerance) {
    return std::abs(a - b) <= tolerance;
  };
  if (!near(info.fx, cell.fx, 0.005 * cell.fx) || !near(info.fy, cell.fy, 0.005 * cell.fy)) {
    add("focal " + std::to_string(info.fx) + "/" + std::to_string(info.fy) + " vs " +
        std::to_string(cell.fx) + "/" + std::to_string(cell.fy));
  }
  if (!near(info.cx, cell.cx, 2.0) || !near(info.cy, cell.cy, 2.0)) {
    add("centre " + std::to_string(info.cx) + "/" + std::to_string(info.cy) + " vs " +
        std::to_string(cell.cx) + "/" + std::to_string(cell.cy));
  }
  return problems.empty() ? "" : "camera_info differs from the cell's camera: " + problems;
}

std::string mapJoints(const std::vector<std::string>& message_names,
                      const std::vector<double>& positions, const std::vector<std::string>& names,
                      perception::RobotState& state) {
  if (positions.size() != message_names.size()) {
    return "joint_states: " + std::to_string(message_names.size()) + " names but " +
           std::to_string(positions.size()) + " positions";
  }
  std::string missing;
  const std::size_t count = std::min(names.size(), state.q.size());
  for (std::size_t j = 0; j < count; ++j) {
    const auto k = std::find(message_names.begin(), message_names.end(), names[j]);
    if (k == message_names.end()) {
      missing += (missing.empty() ? "" : ", ") + names[j];
    } else {
      state.q[j] = positions[static_cast<std::size_t>(k - message_names.begin())];
    }
  }
  if (names.size() != state.q.size()) {
    return "joint_names must list " + std::to_string(state.q.size()) + " joints";
  }
  if (!missing.empty()) return "joint_states lacks " + missing;
  state.valid = true;
  return {};
}

std::string cameraInfoTopic(const std::string& image_topic) {
  const std::size_t slash = image_topic.find_last_of('/');
  return slash == std::string::npos ? "camera_info"
                                    : image_topic.substr(0, slash + 1) + "camera_info";
}

bool topicFresh(double last_message, double now) {
  return last_message >= 0.0 && now - last_message < 1.0;
}

std::string topicDetail(const std::string& topic, double last_message, double now,
                        const std::vector<std::string>& problems) {
  std::string detail;
  for (const std::string& p : problems) {
    if (!p.empty()) detail += (detail.empty() ? "" : "; ") + p;
  }
  if (!detail.empty()) return detail;
  if (topicFresh(last_message, now)) return "receiving " + topic;
  return last_message < 0.0 ? "waiting for " + topic : "no frame on " + topic + " for over 1 s";
}

std::vector<std::int8_t> zoneCells(const geometry::Zones& zones, const geometry::GridConfig& grid) {
  const int cells = grid.width * grid.height;
  if (zones.danger.size() != cells || zones.robot.size() != cells) return {};
  // Both are row-major from the min corner (cell (0,0) at the origin), so indices carry over.
  std::vector<std::int8_t> data(static_cast<std::size_t>(cells), 0);
  for (int i = 0; i < cells; ++i) {
    if (zones.danger.at(i)) {
      data[static_cast<std::size_t>(i)] = 100;
    } else if (zones.robot.at(i)) {
      data[static_cast<std::size_t>(i)] = 50;
    }
  }
  return data;
}

}  // namespace cellguard::rosmsg
