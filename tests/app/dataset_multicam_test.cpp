// Datasets of several cameras: the simulator's writer and the dataset reader.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "app/dataset/dataset_reader.hpp"
#include "app/sim/sim_dataset_writer.hpp"
#include "tests/app/sim_support.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

config::FaultConfig dropped(double start, const std::string& camera) {
  config::FaultConfig f;
  f.type = "dropped_frames";
  f.start = start;
  f.duration = 0.02;
  f.camera = camera;
  return f;
}

// Simulates `s` into `dir`, returning the frames as simulated.
std::vector<sim::SimFrame> simulate(const config::ScenarioConfig& s, const fs::path& dir,
                                    bool clouds, bool one_camera_writer = false) {
  sim::Simulator sim(s);
  fs::remove_all(dir);
  std::unique_ptr<sim::SimDatasetWriter> writer =
      one_camera_writer ? std::make_unique<sim::SimDatasetWriter>(
                              dir, s.cell, sim.camera(), dataset::DatasetWriterOptions{clouds, 1})
                        : std::make_unique<sim::SimDatasetWriter>(
                              dir, s.cell, dataset::DatasetWriterOptions{clouds, 1});
  std::vector<sim::SimFrame> frames;
  while (!sim.done()) {
    frames.push_back(sim.step());
    writer->write(frames.back());
  }
  config::DatasetInfo info;
  info.name = s.name;
  writer->finish(info);
  return frames;
}

TEST(MultiCameraDataset, RoundTripsEveryCameraWithItsOwnFolderAndTimestamps) {
  config::ScenarioConfig s = test::twoCameraScenario("empty_cell");
  s.duration = 0.2;
  s.faults = {dropped(0.09, "side"), dropped(0.125, "kinect_ceiling"), dropped(0.16, "")};
  const fs::path dir = test::scratchFile("multicam_dataset");
  const std::vector<sim::SimFrame> frames = simulate(s, dir, true);
  ASSERT_EQ(frames.size(), 6u);  // frame 3: side dropped, 4: top dropped, 5: both

  const config::DatasetInfo info = config::loadDatasetInfo(dir / "dataset.yaml");
  ASSERT_EQ(info.cameras.size(), 2u);
  EXPECT_EQ(info.frame_count, 5);
  EXPECT_EQ(info.cameras[0].depth_dir, "depth");
  EXPECT_EQ(info.cameras[0].cloud_dir, "clouds");
  EXPECT_EQ(info.cameras[1].name, "side");
  EXPECT_EQ(info.cameras[1].depth_dir, "depth_side");
  EXPECT_EQ(info.cameras[1].cloud_dir, "clouds_side");
  std::istringstream csv(slurp(dir / "frames.csv"));
  std::vector<std::string> rows;
  for (std::string line; std::getline(csv, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0], "index,timestamp,timestamp_side");
  EXPECT_EQ(rows[1], "0,0.000000,0.000000");
  EXPECT_EQ(rows[4], "3,0.100000,");
  EXPECT_EQ(rows[5], "4,,0.133333");
  EXPECT_TRUE(fs::exists(dir / "depth_side/000002.png"));
  EXPECT_TRUE(fs::exists(dir / "clouds_side/000002.pcd"));
  EXPECT_FALSE(fs::exists(dir / "depth_side/000003.png"));
  EXPECT_FALSE(fs::exists(dir / "depth/000004.png"));

  const dataset::DatasetListing listing = dataset::listDataset(dir);
  EXPECT_TRUE(listing.issues.empty());
  ASSERT_EQ(listing.frames.size(), 5u);
  EXPECT_TRUE(listing.frames[3].more.at(0).file.empty());
  EXPECT_TRUE(listing.frames[4].file.empty());
  EXPECT_NEAR(listing.frames[4].timestamp, 4 / 30.0, 1e-6);
  for (size_t n = 0; n < listing.frames.size(); ++n) {
    SCOPED_TRACE(n);
    const auto set = dataset::readFrameSet(listing.frames[n], info.cameras);
    ASSERT_EQ(set.size(), 2u);
    EXPECT_EQ(set[0].depth_mm, frames[n].depth.depth_mm);
    EXPECT_EQ(set[1].depth_mm, frames[n].more_cameras[0].depth_mm);
    EXPECT_EQ(set[1].camera, 1);
    EXPECT_EQ(set[1].width, 512);
    EXPECT_EQ(set[1].index, n);
    EXPECT_NEAR(set[1].timestamp, frames[n].more_cameras[0].timestamp, 1e-6);
  }
  EXPECT_EQ(dataset::readFrame(listing.frames[0], 512, 424).depth_mm, frames[0].depth.depth_mm);

  dataset::ListOptions clouds;
  clouds.clouds = true;
  const dataset::DatasetListing cloud_listing = dataset::listDataset(dir, clouds);
  const auto cloud_set = dataset::readFrameSet(cloud_listing.frames[2], info.cameras);
  EXPECT_EQ(cloud_set[1].depth_mm.size(), frames[2].more_cameras[0].depth_mm.size());

  fs::remove(dir / "depth_side/000002.png");
  try {
    dataset::readFrameSet(listing.frames[2], info.cameras);
    ADD_FAILURE() << "a missing file of camera 1 must be an error";
  } catch (const dataset::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("depth_side/000002.png (frame 2): missing file"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(dataset::readFrameSet(listing.frames[2], {info.cameras[0]}), dataset::InputError);
  fs::remove_all(dir);
}

TEST(MultiCameraDataset, BadRowsOfSeveralCamerasAreIssues) {
  config::ScenarioConfig s = test::twoCameraScenario("empty_cell");
  s.duration = 0.1;
  const fs::path dir = test::scratchFile("multicam_rows");
  simulate(s, dir, false);
  std::ofstream(dir / "frames.csv") << "index,timestamp,timestamp_side\n0,0.0,0.0\n1,,\n"
                                    << "2,0.066667\n3,0.1,x\n";
  const dataset::DatasetListing listing = dataset::listDataset(dir);
  EXPECT_EQ(listing.frames.size(), 1u);
  ASSERT_EQ(listing.issues.size(), 3u);
  EXPECT_NE(listing.issues[0].message.find("frames.csv:3: bad row '1,,'"), std::string::npos)
      << listing.issues[0].message;
  std::ofstream(dir / "frames.csv") << "index,timestamp\n0,0.0\n";
  EXPECT_THROW(dataset::listDataset(dir), dataset::InputError);  // the header lacks a camera
  fs::remove_all(dir);
}

TEST(MultiCameraDataset, OneCameraDatasetIsAsItWas) {
  config::ScenarioConfig s = test::scenario("empty_cell");
  s.duration = 0.1;
  s.faults = {dropped(0.03, "")};  // frame 1
  const fs::path a = test::scratchFile("onecam_dataset_a");
  const fs::path b = test::scratchFile("onecam_dataset_b");
  simulate(s, a, true);
  simulate(s, b, true, true);  // the one-camera writer, as the simulator wrote datasets before
  EXPECT_EQ(slurp(a / "frames.csv"), "index,timestamp\n0,0.000000\n2,0.066667\n");
  const config::DatasetInfo info = config::loadDatasetInfo(a / "dataset.yaml");
  ASSERT_EQ(info.cameras.size(), 1u);
  EXPECT_EQ(info.cameras[0].depth_dir, "depth");
  EXPECT_EQ(info.cameras[0].cloud_dir, "clouds");
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    ++files;
    const fs::path rel = fs::relative(e.path(), a);
    EXPECT_EQ(slurp(e.path()), slurp(b / rel)) << rel;
  }
  EXPECT_EQ(files, 2 + 2 + 6 + 5);  // depth, clouds, truth masks, csv and yaml files
  for (const auto& e : fs::directory_iterator(a))
    EXPECT_EQ(e.path().filename().string().find('_'), std::string::npos) << e.path();
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(MultiCameraDataset, WriterTakesASetPerRow) {
  config::ScenarioConfig s = test::twoCameraScenario("empty_cell");
  s.duration = 0.1;
  sim::Simulator sim(s);
  const fs::path dir = test::scratchFile("multicam_writer");
  dataset::DatasetWriter writer(dir, s.cell);
  ASSERT_EQ(writer.cameraCount(), 2);
  sim::SimFrame f = sim.step();
  writer.writeFrames(sim::takeFrames(f));
  f = sim.step();
  writer.writeFrame(f.depth);  // camera 0 only: the side camera delivered nothing
  EXPECT_THROW(writer.writeFrames(std::vector<perception::DepthFrame>(1)), std::invalid_argument);
  writer.finish({});
  EXPECT_EQ(writer.framesWritten(), 2);
  EXPECT_EQ(slurp(dir / "frames.csv"),
            "index,timestamp,timestamp_side\n0,0.000000,0.000000\n1,0.033333,\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cellguard
