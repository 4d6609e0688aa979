// Fuzzes the camera intrinsics files, OpenCV FileStorage YAML and ROS camera_info YAML:
// loadCameraFile() (config/camera_file.cpp) recognises the layout by its keys.
#include <cmath>
#include <cstdlib>

#include "config/camera_file.hpp"
#include "config/config_error.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

CELLGUARD_FUZZ_TARGET(camera_file) {
  using namespace cellguard;
  const auto path = fuzz::scratchFile("camera.yaml", data, size);
  try {
    const config::CameraFile f = config::loadCameraFile(path);
    const auto& k = f.intrinsics;
    if (!std::isfinite(k.fx) || !std::isfinite(k.fy) || !std::isfinite(k.cx) ||
        !std::isfinite(k.cy)) {
      std::abort();  // an accepted file has usable numbers
    }
  } catch (const config::ConfigError&) {
  }
  return 0;
}
