#include "app/ui/projector/projector_sink.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "app/ui/projector/projector_calibration.hpp"
#include "config/config_error.hpp"
#include "config/extrinsics_file.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/ui/projector/projector_fixture.hpp"

namespace cellguard::ui::projector {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

fs::path freshDir(const std::string& name) { return test::scratchDir("projector_" + name); }

std::vector<fs::path> pngs(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::shared_ptr<const UiFrame> frameNumber(std::uint64_t n) {
  auto f = std::make_shared<UiFrame>(testing::knownFrame());
  f->frame = n;
  return f;
}

TEST(ProjectorSink, EveryFrameModeWritesOnePngPerSnapshot) {
  const fs::path dir = freshDir("every") / "png";
  SinkOptions o;
  o.every_frame = true;
  ProjectorSink sink(testing::syntheticProjector(), {}, std::make_unique<PngOutput>(dir), o);
  EXPECT_TRUE(std::isinf(sink.maxRateHz()));
  for (std::uint64_t i = 1; i <= 12; ++i) sink.publish(frameNumber(i));
  sink.close();
  const auto files = pngs(dir);
  ASSERT_EQ(files.size(), 12u);
  EXPECT_EQ(files.front().filename(), "000001.png");
  EXPECT_EQ(files.back().filename(), "000012.png");
  const cv::Mat img = cv::imread(files.back().string());
  EXPECT_EQ(img.cols, 1280);
  EXPECT_EQ(img.rows, 800);
  EXPECT_TRUE(sink.health().connected);
}

TEST(ProjectorSink, PacedModeNeverBlocksAndTheNewestSnapshotWins) {
  const fs::path dir = freshDir("paced") / "png";
  SinkOptions o;
  o.rate_hz = 20;
  ProjectorSink sink(testing::syntheticProjector(), {}, std::make_unique<PngOutput>(dir), o);
  EXPECT_EQ(sink.maxRateHz(), 20.0);
  std::vector<double> publish_ms;
  const Clock::time_point start = Clock::now();
  for (std::uint64_t i = 1; i <= 2000; ++i) {
    const Clock::time_point t = Clock::now();
    sink.publish(frameNumber(i));
    publish_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t).count());
    if (i % 100 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  sink.close();
  // A publish() that waited for the render thread would take a render's time (tens of ms) each
  // time the thread is busy; the 99th percentile leaves room for a rare preemption of this
  // thread on a busy machine, which is not the sink's doing.
  std::sort(publish_ms.begin(), publish_ms.end());
#ifndef __SANITIZE_ADDRESS__  // the sanitizers' allocator makes single calls slow
  EXPECT_LT(publish_ms[publish_ms.size() * 99 / 100], 5.0) << "publish() waited for the renderer";
#endif
  const auto files = pngs(dir);
  ASSERT_GE(files.size(), 1u);
  // At 20 Hz over the run and the 200 ms after it, give or take two ticks.
  EXPECT_LE(double(files.size()), (seconds + 0.2) * 20 + 2);
  EXPECT_EQ(files.back().filename(), "002000.png") << "the newest snapshot is shown";
}

TEST(ProjectorSink, AnUnwritableFolderShowsInHealth) {
  const fs::path file = freshDir("unwritable") / "file";
  std::ofstream(file) << "x";
  SinkOptions o;
  o.every_frame = true;
  ProjectorSink sink(testing::syntheticProjector(), {}, std::make_unique<PngOutput>(file / "png"),
                     o);
  // Nothing renders, so publish() must not wait for a free place in the queue.
  for (std::uint64_t i = 1; i <= 10; ++i) sink.publish(frameNumber(i));
  sink.close();
  EXPECT_FALSE(sink.health().connected);
  EXPECT_NE(sink.health().detail.find("cannot create the folder"), std::string::npos)
      << sink.health().detail;
}

TEST(ProjectorCalibrationFile, RoundTripAndStrictErrors) {
  const fs::path dir = freshDir("calibration");
  const calib::ProjectorResult c = testing::syntheticProjector();
  saveProjectorCalibration(dir / "projector.yaml", c);
  ASSERT_TRUE(fs::exists(dir / "projector_pose.yaml"));
  const calib::ProjectorResult back = loadProjectorCalibration(dir / "projector.yaml");
  EXPECT_EQ(back.intrinsics.width, 1280);
  EXPECT_EQ(back.intrinsics.height, 800);
  EXPECT_NEAR(back.intrinsics.fx, c.intrinsics.fx, 1e-9);
  EXPECT_TRUE(back.T_robot_projector.isApprox(c.T_robot_projector, 1e-12));
  EXPECT_TRUE(back.H_projector_table.isApprox(c.H_projector_table, 1e-12));

  auto error = [](const fs::path& f) {
    try {
      loadProjectorCalibration(f);
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // No pose file beside the intrinsics.
  fs::copy_file(dir / "projector.yaml", dir / "lonely.yaml");
  EXPECT_NE(error(dir / "lonely.yaml").find("lonely_pose.yaml: T_robot_projector: missing file"),
            std::string::npos)
      << error(dir / "lonely.yaml");
  // A pose file without the homography (e.g. a camera's extrinsics under the wrong name).
  fs::copy_file(dir / "projector.yaml", dir / "nohomography.yaml");
  config::saveExtrinsics(dir / "nohomography_pose.yaml", c.T_robot_projector, {},
                         "T_robot_projector");
  EXPECT_NE(error(dir / "nohomography.yaml").find("H_projector_table: missing"), std::string::npos)
      << error(dir / "nohomography.yaml");
  // A camera's extrinsics (T_robot_camera) are not a projector's pose.
  fs::copy_file(dir / "projector.yaml", dir / "camera.yaml");
  config::saveExtrinsics(dir / "camera_pose.yaml", c.T_robot_projector, {}, "T_robot_camera",
                         c.H_projector_table);
  EXPECT_NE(error(dir / "camera.yaml").find("T_robot_camera: unknown key"), std::string::npos)
      << error(dir / "camera.yaml");
  // Intrinsics without the projector's resolution.
  std::ofstream(dir / "nosize.yaml") << "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n"
                                        "   rows: 3\n   cols: 3\n   dt: d\n"
                                        "   data: [ 1000, 0, 640, 0, 1000, 400, 0, 0, 1 ]\n"
                                        "distortion_coefficients: !!opencv-matrix\n"
                                        "   rows: 1\n   cols: 5\n   dt: d\n"
                                        "   data: [ 0, 0, 0, 0, 0 ]\n";
  EXPECT_NE(error(dir / "nosize.yaml").find("image_width: missing"), std::string::npos)
      << error(dir / "nosize.yaml");
  EXPECT_NE(error(dir / "absent.yaml").find("absent.yaml"), std::string::npos);
}

}  // namespace
}  // namespace cellguard::ui::projector
