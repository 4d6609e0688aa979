// `cellguard calibrate cameras DATASET` as a user runs it: on a short simulated recording of the
// two-camera engine cell (the arm moving, nobody in the cell) with the cell as simulated, and
// with camera 1's pose 3 cm off.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "config/cell_config.hpp"
#include "tests/support/data.hpp"

namespace cellguard {
namespace {

namespace fs = std::filesystem;
using test::sourcePath;

struct Result {
  int code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// One folder per process (CTest runs each test as a process of its own, maybe at once), removed
// when the process ends.
struct WorkDir {
  fs::path path =
      fs::temp_directory_path() / ("cellguard_cameras_cmd_" + std::to_string(::getpid()));
  WorkDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~WorkDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

const fs::path& workDir() {
  static const WorkDir dir;
  return dir.path;
}

Result run(const std::string& args) {
  const fs::path& dir = workDir();
  const std::string cmd = std::string(CELLGUARD_EXE) + " " + args + " >" +
                          (dir / "out.txt").string() + " 2>" + (dir / "err.txt").string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out.txt"),
          slurp(dir / "err.txt")};
}

// A scenario of `cell` in which the arm moves from the first frame on: the tool to the motor
// frame's fixture and across to the shaft rest, nobody in the cell.
std::string scenarioText(const std::string& cell) {
  return "name: cameras_check\n"
         "cell: " +
         sourcePath("config/cells/" + cell + ".yaml").string() +
         "\n"
         "seed: 3\n"
         "duration: 3\n"
         "mode: open_loop\n"
         "table: {center: [0.0, 0.40], size: [2.4, 1.9], thickness: 0.05, floor_z: -0.75}\n"
         "objects:\n"
         "  - {name: engine_block, shape: box, pose: {xyz: [0.35, 0.45, 0.10], rpy: [0, 0, 0]},\n"
         "     size: [0.40, 0.25, 0.20], material: matte}\n"
         "robot:\n"
         "  start: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]\n"
         "  trajectory:\n"
         "    - {tool: [-0.50, 0.10, 0.35], duration: 1.5}\n"
         "    - {tool: [0.10, -0.45, 0.40], duration: 1.5}\n";
}

// Simulates the scenario of `cell` for `seconds` into workDir()/name once.
fs::path simulated(const std::string& name, const std::string& cell, double seconds) {
  const fs::path out = workDir() / name;
  if (fs::exists(out / "dataset.yaml")) return out;
  const fs::path scenario = workDir() / (name + ".yaml");
  std::ofstream(scenario) << scenarioText(cell);
  const Result r = run("simulate " + scenario.string() + " --out " + out.string() + " --duration " +
                       std::to_string(seconds));
  EXPECT_EQ(r.code, 0) << r.err;
  return out;
}

fs::path twoCameraDataset() { return simulated("two_cameras", "engine_assembly_2cam", 3.0); }

TEST(CamerasCommand, PassesOnARecordingWithTheTrueCalibrations) {
  const fs::path data = twoCameraDataset();
  const Result r = run("calibrate cameras " + data.string() + " --frames 12");
  std::printf("%s%s", r.out.c_str(), r.err.c_str());
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("12 frame sets of 90"), std::string::npos);
  EXPECT_NE(r.out.find("pair kinect_ceiling / kinect_second: PASS"), std::string::npos);
  EXPECT_NE(r.out.find("PASS: the cameras agree"), std::string::npos);
}

TEST(CamerasCommand, FailsNamingThePairWhenACameraIsThreeCentimetresOff) {
  const fs::path data = twoCameraDataset();
  config::CellConfig cell = config::loadCellConfig(data / "cell.yaml");
  cell.cameras[1].T_robot_camera.translation().x() += 0.03;
  const fs::path moved = workDir() / "cell_moved.yaml";
  std::ofstream(moved) << config::toYaml(cell);
  const Result r =
      run("calibrate cameras " + data.string() + " --frames 12 --cell " + moved.string());
  std::printf("%s%s", r.out.c_str(), r.err.c_str());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("pair kinect_ceiling / kinect_second: FAIL"), std::string::npos);
  EXPECT_NE(r.out.find("FAIL: the cameras disagree"), std::string::npos);
}

TEST(CamerasCommand, RefusesARecordingOfOneCamera) {
  const fs::path data = simulated("one_camera", "engine_assembly", 0.1);
  const Result r = run("calibrate cameras " + data.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("needs at least 2"), std::string::npos) << r.err;
}

TEST(CamerasCommand, NamesAMissingDataset) {
  const Result r = run("calibrate cameras " + (workDir() / "nothing").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("nothing"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace cellguard
