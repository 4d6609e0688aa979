#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "app/sim/simulator.hpp"
#include "tests/app/sim_support.hpp"

namespace cellguard::sim {
namespace {

// FNV-1a over 16-bit values, byte by byte.
void hashValues(const std::vector<std::uint16_t>& values, std::uint64_t& h) {
  for (std::uint16_t v : values)
    for (int b = 0; b < 2; ++b) h = (h ^ ((v >> (8 * b)) & 0xffu)) * 1099511628211ull;
}

std::uint64_t runChecksum(config::ScenarioConfig s) {
  Simulator sim(s);
  std::uint64_t h = 1469598103934665603ull;
  while (!sim.done()) {
    const SimFrame f = sim.step();
    hashValues(f.depth.depth_mm, h);
    hashValues(f.ir, h);
    hashValues({static_cast<std::uint16_t>(f.delivered),
                static_cast<std::uint16_t>(f.truth.person_visible_cells)},
               h);
  }
  return h;
}

// The faults scenario with every camera fault moved into its first second.
config::ScenarioConfig earlyFaults() {
  config::ScenarioConfig s = test::scenario("faults");
  s.duration = 1.0;
  for (auto& f : s.faults) {
    if (f.type == "dropped_frames") f.start = 0.1, f.duration = 0.1;
    if (f.type == "frozen_frames") f.start = 0.3, f.duration = 0.1;
    if (f.type == "invalid_depth") f.start = 0.5, f.duration = 0.1;
    if (f.type == "camera_bump") f.start = 0.7;
  }
  return s;
}

// Camera 0 of a one-camera cell renders exactly what it rendered before cameras were many (the
// numbers were taken from the one-camera simulator).
TEST(SimulatorMultiCamera, OneCameraFramesAreUnchanged) {
  config::ScenarioConfig intrusion = test::scenario("intrusions");
  intrusion.duration = 1.0;
  config::ScenarioConfig calibration = test::scenario("calibration");
  calibration.duration = 0.2;
  EXPECT_EQ(runChecksum(earlyFaults()), 12488242130115366508ull);
  EXPECT_EQ(runChecksum(intrusion), 8565077748189882772ull);
  EXPECT_EQ(runChecksum(calibration), 10267015209067615953ull);
}

}  // namespace
}  // namespace cellguard::sim
