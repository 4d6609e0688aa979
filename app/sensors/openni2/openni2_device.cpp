#include "app/sensors/openni2/openni2_device.hpp"

#include <OpenNI.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace cellguard::sensors {
namespace {

// OpenNI's process-wide state: initialised on the first device, shut down at exit (after every
// device, which the sources destroy before main returns).
struct Runtime {
  Runtime() : status(openni::OpenNI::initialize()), error(openni::OpenNI::getExtendedError()) {}
  ~Runtime() {
    if (status == openni::STATUS_OK) openni::OpenNI::shutdown();
  }
  openni::Status status;
  std::string error;
};

void ensureRuntime() {
  static Runtime runtime;
  if (runtime.status != openni::STATUS_OK) {
    throw std::runtime_error("openni2: cannot initialise OpenNI: " + runtime.error);
  }
}

const char* formatName(openni::PixelFormat format) {
  switch (format) {
    case openni::PIXEL_FORMAT_DEPTH_1_MM:
      return "1mm";
    case openni::PIXEL_FORMAT_DEPTH_100_UM:
      return "100um";
    case openni::PIXEL_FORMAT_SHIFT_9_2:
      return "shift9.2";
    case openni::PIXEL_FORMAT_SHIFT_9_3:
      return "shift9.3";
    default:
      return "other";
  }
}

std::string modeName(const openni::VideoMode& mode) {
  return std::to_string(mode.getResolutionX()) + "x" + std::to_string(mode.getResolutionY()) + "@" +
         std::to_string(mode.getFps()) + "fps " + formatName(mode.getPixelFormat());
}

bool sameMode(const openni::VideoMode& a, const openni::VideoMode& b) {
  return a.getResolutionX() == b.getResolutionX() && a.getResolutionY() == b.getResolutionY() &&
         a.getFps() == b.getFps() && a.getPixelFormat() == b.getPixelFormat();
}

// OpenNI's extended error text, without the tabs and newlines it carries.
std::string lastError() {
  std::string text = openni::OpenNI::getExtendedError();
  for (char& c : text) {
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  }
  const auto first = text.find_first_not_of(' ');
  const auto last = text.find_last_not_of(' ');
  return first == std::string::npos ? "(no detail)" : text.substr(first, last - first + 1);
}

}  // namespace

struct OpenNi2Device::Handles {
  openni::Device device;
  openni::VideoStream stream;
  bool created = false;
  bool started = false;
};

OpenNi2Device::OpenNi2Device(const std::string& uri, int width, int height, double rate_hz)
    : handles_(std::make_unique<Handles>()) {
  ensureRuntime();
  const std::string name = uri.empty() ? "(any)" : uri;
  Handles& h = *handles_;
  if (h.device.open(uri.empty() ? openni::ANY_DEVICE : uri.c_str()) != openni::STATUS_OK) {
    throw std::runtime_error("openni2: cannot open device '" + name + "': " + lastError());
  }
  const openni::SensorInfo* info = h.device.getSensorInfo(openni::SENSOR_DEPTH);
  if (!info) throw std::runtime_error("openni2: device '" + name + "' has no depth sensor");
  const openni::Array<openni::VideoMode>& modes = info->getSupportedVideoModes();
  int best = -1;
  std::string listed;
  for (int i = 0; i < modes.getSize(); ++i) {
    const openni::VideoMode& m = modes[i];
    listed += (i ? ", " : "") + modeName(m);
    if (m.getResolutionX() != width || m.getResolutionY() != height ||
        m.getPixelFormat() != openni::PIXEL_FORMAT_DEPTH_1_MM) {
      continue;
    }
    if (best < 0 || std::abs(m.getFps() - rate_hz) < std::abs(modes[best].getFps() - rate_hz)) {
      best = i;
    }
  }
  const std::string wanted = std::to_string(width) + "x" + std::to_string(height);
  if (best < 0) {
    throw std::runtime_error("openni2: device '" + name + "' has no 1mm depth mode at " + wanted +
                             " (the camera's intrinsics); its depth modes: " + listed);
  }
  if (h.stream.create(h.device, openni::SENSOR_DEPTH) != openni::STATUS_OK) {
    throw std::runtime_error("openni2: cannot create the depth stream of '" + name +
                             "': " + lastError());
  }
  h.created = true;
  h.stream.setMirroringEnabled(false);  // not every device supports it; its default may differ
  // Some drivers (Dummy) refuse setVideoMode even for the mode they already stream in.
  if ((!sameMode(h.stream.getVideoMode(), modes[best]) &&
       h.stream.setVideoMode(modes[best]) != openni::STATUS_OK) ||
      h.stream.start() != openni::STATUS_OK) {
    throw std::runtime_error("openni2: cannot start " + modeName(modes[best]) + " on '" + name +
                             "': " + lastError());
  }
  h.started = true;
  mode_ = modeName(modes[best]);
  fps_ = modes[best].getFps() > 0 ? modes[best].getFps() : 30.0;
}

OpenNi2Device::~OpenNi2Device() {
  Handles& h = *handles_;
  if (h.started) {
    h.stream.stop();
    const int period_ms = static_cast<int>(std::ceil(1000.0 / fps_));
    std::this_thread::sleep_for(std::chrono::milliseconds(std::max(200, 2 * period_ms)));
  }
  if (h.created) h.stream.destroy();
  h.device.close();
}

OpenNi2Device::Read OpenNi2Device::read(int timeout_ms, perception::DepthFrame& frame) {
  openni::VideoStream* streams[] = {&handles_->stream};
  int ready = -1;
  const openni::Status waited = openni::OpenNI::waitForAnyStream(streams, 1, &ready, timeout_ms);
  if (waited == openni::STATUS_TIME_OUT) return Read::kTimeout;
  openni::VideoFrameRef ref;
  if (waited != openni::STATUS_OK || handles_->stream.readFrame(&ref) != openni::STATUS_OK ||
      !ref.isValid()) {
    error_ = "read failed: " + lastError();
    return Read::kError;
  }
  const int width = ref.getWidth();
  const int height = ref.getHeight();
  const int stride = ref.getStrideInBytes();
  if (width <= 0 || height <= 0 || stride < width * 2 || ref.getDataSize() < stride * height) {
    error_ = "read failed: a frame of " + std::to_string(width) + "x" + std::to_string(height) +
             " with " + std::to_string(ref.getDataSize()) + " bytes";
    return Read::kError;
  }
  frame.width = width;
  frame.height = height;
  frame.depth_mm.resize(static_cast<std::size_t>(width) * height);
  const auto* bytes = static_cast<const unsigned char*>(ref.getData());
  for (int y = 0; y < height; ++y) {
    std::memcpy(&frame.depth_mm[static_cast<std::size_t>(y) * width], bytes + y * stride,
                static_cast<std::size_t>(width) * 2);
  }
  return Read::kFrame;
}

}  // namespace cellguard::sensors
