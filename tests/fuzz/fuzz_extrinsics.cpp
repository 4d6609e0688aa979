// Fuzzes the extrinsics file (OpenCV FileStorage YAML, T_robot_camera and its metadata):
// loadExtrinsicsFile() (config/extrinsics_file.cpp).
#include <cstdlib>

#include "config/config_error.hpp"
#include "config/extrinsics_file.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

CELLGUARD_FUZZ_TARGET(extrinsics) {
  using namespace cellguard;
  const auto path = fuzz::scratchFile("extrinsics.yaml", data, size);
  try {
    const config::ExtrinsicsFile f = config::loadExtrinsicsFile(path);
    if (!f.transform.matrix().allFinite()) std::abort();  // an accepted transform is usable
  } catch (const config::ConfigError&) {
  }
  return 0;
}
