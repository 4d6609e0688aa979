// The live recorder: its own thread writes the depth PNGs and CSVs, in order, and a write
// failure there reaches the caller.
#include "app/live/recorder.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "app/dataset/dataset_reader.hpp"
#include "config/cell_config.hpp"
#include "tests/live/live_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::live {
namespace {

namespace fs = std::filesystem;

config::CellConfig cell() {
  return config::loadCellConfig(test::sourcePath("config/cells/engine_assembly.yaml"));
}

perception::DepthFrame frameAt(const config::CellConfig& c, std::uint64_t k) {
  perception::DepthFrame f;
  f.index = k;
  f.timestamp = 0.5 + static_cast<double>(k) / 30.0;
  f.width = c.cameras.at(0).intrinsics.width;
  f.height = c.cameras.at(0).intrinsics.height;
  // A value per frame and pixel, so that a frame written in the wrong slot is seen.
  f.depth_mm.resize(static_cast<size_t>(f.width) * f.height);
  for (size_t i = 0; i < f.depth_mm.size(); ++i) {
    f.depth_mm[i] = static_cast<std::uint16_t>(1000 + (i * 7 + k * 13) % 1500);
  }
  return f;
}

TEST(Recorder, WritesEveryFrameAndReadingInOrderFromItsOwnThread) {
  const config::CellConfig c = cell();
  const fs::path dir = test::freshDir("recorder_order");
  constexpr int kFrames = 60;
  {
    Recorder rec(dir, c, "recorder test", true);
    for (int k = 0; k < kFrames; ++k) {
      perception::RobotState j;
      j.timestamp = 0.5 + k / 30.0 - 0.004;
      j.q[0] = 0.01 * k;
      j.valid = true;
      rec.joint(j);
      const perception::DepthFrame f = frameAt(c, static_cast<std::uint64_t>(k));
      rec.frame(f);
    }
    rec.finish(kFrames / 30.0);
  }
  const dataset::DatasetListing listing = dataset::listDataset(dir);
  ASSERT_EQ(listing.frames.size(), static_cast<size_t>(kFrames));
  ASSERT_EQ(listing.joints.size(), static_cast<size_t>(kFrames));
  for (int k = 0; k < kFrames; k += 17) {
    const perception::DepthFrame back =
        dataset::readFrame(listing.frames[static_cast<size_t>(k)], c.cameras[0].intrinsics.width,
                           c.cameras[0].intrinsics.height);
    EXPECT_EQ(back.depth_mm, frameAt(c, static_cast<std::uint64_t>(k)).depth_mm) << "frame " << k;
    EXPECT_NEAR(listing.joints[static_cast<size_t>(k)].q[0], 0.01 * k, 1e-6);
  }
}

TEST(Recorder, AFailedWriteOnItsThreadIsThrownOnTheCallersNamingTheFile) {
  const config::CellConfig c = cell();
  const fs::path dir = test::freshDir("recorder_fail");
  Recorder rec(dir, c, "recorder test", true);
  // The depth folder becomes a file: the thread cannot write depth/000000.png.
  fs::remove_all(dir / "depth");
  std::ofstream(dir / "depth") << "not a folder";
  try {
    for (int k = 0; k < 200; ++k) {
      rec.frame(frameAt(c, static_cast<std::uint64_t>(k)));
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    rec.finish(1.0);
    FAIL() << "no error reached the caller";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("depth"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cellguard::live
