#include "app/ros2/ros2_convert.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace cellguard::ros2 {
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

std::string text(const char* s) { return s == nullptr ? std::string() : std::string(s); }

}  // namespace

std::string convertDepth(const Image& image, int width, int height, perception::DepthFrame& frame) {
  const std::string encoding = text(image.encoding);
  const bool mm = encoding == "16UC1";
  if (!mm && encoding != "32FC1") {
    return "encoding '" + encoding + "' refused (REP 118: 16UC1 [mm] or 32FC1 [m])";
  }
  if (static_cast<int>(image.width) != width || static_cast<int>(image.height) != height) {
    return "image " + std::to_string(image.width) + "x" + std::to_string(image.height) +
           " refused: the camera is " + std::to_string(width) + "x" + std::to_string(height);
  }
  const std::size_t pixel = mm ? 2 : 4;
  const std::size_t step = image.step;
  const std::size_t size = image.data._length;
  if (step < image.width * pixel || size < step * image.height || image.data._buffer == nullptr) {
    return "image refused: step " + std::to_string(step) + " and " + std::to_string(size) +
           " bytes do not hold its pixels";
  }
  const bool swap = (image.is_bigendian != 0) != hostIsBigEndian();
  frame.width = width;
  frame.height = height;
  frame.depth_mm.resize(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = image.data._buffer + static_cast<std::size_t>(y) * step;
    std::uint16_t* out = frame.depth_mm.data() + static_cast<std::size_t>(y) * width;
    for (int x = 0; x < width; ++x) {
      out[x] = mm ? readValue<std::uint16_t>(row + x * pixel, swap)
                  : metresToMm(readValue<float>(row + x * pixel, swap));
    }
  }
  return {};
}

std::string checkCameraInfo(const CameraInfo& info, const geometry::Intrinsics& cell) {
  std::string problems;
  const auto add = [&](const std::string& what) {
    problems += (problems.empty() ? "" : "; ") + what;
  };
  if (static_cast<int>(info.width) != cell.width || static_cast<int>(info.height) != cell.height) {
    add("size " + std::to_string(info.width) + "x" + std::to_string(info.height) + " vs " +
        std::to_string(cell.width) + "x" + std::to_string(cell.height));
  }
  const double fx = info.k[0], fy = info.k[4], cx = info.k[2], cy = info.k[5];
  const auto near = [](double a, double b, double tolerance) {
    return std::abs(a - b) <= tolerance;
  };
  if (!near(fx, cell.fx, 0.005 * cell.fx) || !near(fy, cell.fy, 0.005 * cell.fy)) {
    add("focal " + std::to_string(fx) + "/" + std::to_string(fy) + " vs " +
        std::to_string(cell.fx) + "/" + std::to_string(cell.fy));
  }
  if (!near(cx, cell.cx, 2.0) || !near(cy, cell.cy, 2.0)) {
    add("centre " + std::to_string(cx) + "/" + std::to_string(cy) + " vs " +
        std::to_string(cell.cx) + "/" + std::to_string(cell.cy));
  }
  return problems.empty() ? "" : "camera_info differs from the cell's camera: " + problems;
}

std::string mapJoints(const JointState& message, const std::vector<std::string>& names,
                      perception::RobotState& state) {
  const std::uint32_t count_names = message.name._length;
  if (message.position._length != count_names) {
    return "joint_states: " + std::to_string(count_names) + " names but " +
           std::to_string(message.position._length) + " positions";
  }
  std::string missing;
  const std::size_t count = std::min(names.size(), state.q.size());
  for (std::size_t j = 0; j < count; ++j) {
    std::uint32_t k = 0;
    while (k < count_names && text(message.name._buffer[k]) != names[j]) ++k;
    if (k == count_names) {
      missing += (missing.empty() ? "" : ", ") + names[j];
    } else {
      state.q[j] = message.position._buffer[k];
    }
  }
  if (names.size() != state.q.size()) {
    return "joint_names must list " + std::to_string(state.q.size()) + " joints";
  }
  if (!missing.empty()) return "joint_states lacks " + missing;
  state.valid = true;
  return {};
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

OccupancyGrid gridMessage(std::vector<std::int8_t>& cells, const geometry::GridConfig& grid,
                          std::int64_t stamp_ns) {
  OccupancyGrid m{};
  m.header.stamp.sec = static_cast<std::int32_t>(stamp_ns / 1000000000);
  m.header.stamp.nanosec = static_cast<std::uint32_t>(stamp_ns % 1000000000);
  m.header.frame_id = const_cast<char*>("base");  // DDS only reads it
  m.info.map_load_time = m.header.stamp;
  m.info.resolution = static_cast<float>(grid.cell_size);
  m.info.width = static_cast<std::uint32_t>(grid.width);
  m.info.height = static_cast<std::uint32_t>(grid.height);
  m.info.origin.position.x = grid.origin_x;
  m.info.origin.position.y = grid.origin_y;
  m.info.origin.orientation.w = 1.0;
  m.data._buffer = cells.data();
  m.data._length = m.data._maximum = static_cast<std::uint32_t>(cells.size());
  m.data._release = false;
  return m;
}

}  // namespace cellguard::ros2
