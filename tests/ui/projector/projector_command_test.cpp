// `cellguard monitor ... --projector png:DIR` as a user runs it: the simulated engine cell at
// full speed for 5 s of monitor time, the projector PNGs checked against the zone the
// calibration puts on the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "app/ui/projector/projector_calibration.hpp"
#include "app/ui/projector/projector_renderer.hpp"
#include "config/cell_config.hpp"
#include "geometry/robot_body.hpp"
#include "geometry/zones.hpp"
#include "tests/support/data.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/ui/projector/border_check.hpp"
#include "tests/ui/projector/projector_fixture.hpp"

namespace cellguard::ui::projector {
namespace {

namespace fs = std::filesystem;
using test::sourcePath;

fs::path freshDir(const std::string& name) { return test::scratchDir("projector_cmd_" + name); }

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string tail(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line)) last += line + "\n";
  return last.size() > 2000 ? last.substr(last.size() - 2000) : last;
}

TEST(ProjectorCommand, MonitorWritesPngsWithTheBorderWhereTheCalibrationPutsIt) {
  const fs::path dir = freshDir("monitor");
  const calib::ProjectorResult cal = testing::engineProjector();
  saveProjectorCalibration(dir / "projector.yaml", cal);
  const std::string cell = sourcePath("config/cells/engine_assembly.yaml").string();
  const std::string cmd =
      std::string(CELLGUARD_EXE) + " monitor " + cell +
      " --source sim:" + sourcePath("datasets/scenarios/intrusions.yaml").string() +
      "@max --duration 5 --quiet --record " + (dir / "rec").string() +
      " --projector png:" + (dir / "png").string() + " --projector-calibration " +
      (dir / "projector.yaml").string() + " 2>" + (dir / "log.txt").string();
  ASSERT_EQ(run(cmd), 0) << tail(dir / "log.txt");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir / "png")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 3u) << tail(dir / "log.txt");
  // The robot's pose at the last PNG's frame, from the recording the run made: the arm stands
  // still from 3.6 s on (the scenario's dwell), so the pose of that frame is its zone's.
  const std::uint64_t frame = std::stoull(files.back().stem().string());
  ASSERT_GE(frame, 110u) << "the last PNG should come from the dwell";
  const double time = frame / 30.0;
  geometry::JointVector q{};
  {
    std::ifstream in(dir / "rec" / "joints.csv");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string field;
      std::getline(ss, field, ',');
      if (std::stod(field) > time + 1e-6) break;
      for (double& v : q) {
        std::getline(ss, field, ',');
        v = std::stod(field);
      }
    }
  }
  const config::CellConfig c = config::loadCellConfig(cell);
  const geometry::WorkspaceGrid grid(c.workspace.grid);
  const geometry::Zones zones =
      geometry::computeZones(grid, geometry::RobotModel(c.robot).bodyAt(q), c.zones);
  // The border goes around Z_d and the robot zone it surrounds.
  geometry::Mask zone = zones.danger;
  for (int i = 0; i < zone.size(); ++i)
    if (zones.robot.at(i)) zone.setAt(i);
  const ProjectorRenderer renderer(cal);
  const double centre = renderer.dangerCentreOffset(c.workspace.grid);
  const cv::Mat img = cv::imread(files.back().string());
  ASSERT_EQ(img.cols, 1920);
  ASSERT_EQ(img.rows, 1080);
  // Never inside Z_d, at least the outset out, and on the border: within its width.
  const testing::RedPixels red = testing::redPixels(img, cal, zone, c.workspace.grid);
  EXPECT_GT(red.red, 5000) << files.back();
  EXPECT_GE(red.nearest, renderer.options().danger_outset - 0.002)
      << "pixel " << red.worst_near << " of " << files.back();
  EXPECT_LE(red.farthest, 2 * centre) << "pixel " << red.worst_far << " of " << files.back();
  // Across the line, where the calibration puts the border.
  const testing::BorderFit fit =
      testing::borderFit(img, renderer.model(), zone, c.workspace.grid, centre);
  EXPECT_GT(fit.checked, 200);
  EXPECT_EQ(fit.missing, 0);
  EXPECT_LE(fit.worst_px, 2.0) << "at " << fit.worst_at.transpose() << " of " << files.back();
  std::cout << "border: " << fit.checked << " points, worst " << fit.worst_px << " px off; "
            << red.red << " red pixels " << red.nearest << "-" << red.farthest << " m out\n";

  // `process --projector png:DIR` renders every frame of the recording.
  const std::string process = std::string(CELLGUARD_EXE) + " process " + (dir / "rec").string() +
                              " --no-video --out " + (dir / "process").string() +
                              " --projector png:" + (dir / "process_png").string() +
                              " --projector-calibration " + (dir / "projector.yaml").string() +
                              " 2>" + (dir / "process_log.txt").string();
  ASSERT_EQ(run(process), 0) << tail(dir / "process_log.txt");
  size_t rendered = 0;
  for (const auto& e : fs::directory_iterator(dir / "process_png"))
    rendered += e.path().extension() == ".png";
  EXPECT_EQ(rendered, 150u) << "one PNG per frame of the 5 s at 30 Hz";
}

TEST(ProjectorCommand, DemoRendersEveryFrame) {
  const fs::path dir = freshDir("demo");
  saveProjectorCalibration(dir / "projector.yaml", testing::engineProjector());
  const std::string cmd = std::string(CELLGUARD_EXE) + " demo --duration 1 --no-video --out " +
                          (dir / "out").string() + " --projector png:" + (dir / "png").string() +
                          " --projector-calibration " + (dir / "projector.yaml").string() +
                          " >/dev/null 2>" + (dir / "log.txt").string();
  ASSERT_EQ(run(cmd), 0) << tail(dir / "log.txt");
  size_t rendered = 0;
  for (const auto& e : fs::directory_iterator(dir / "png"))
    rendered += e.path().extension() == ".png";
  EXPECT_EQ(rendered, 30u) << "one PNG per frame of 1 s at 30 Hz";
}

TEST(ProjectorCommand, MissingCalibrationSaysWhatIsMissing) {
  const fs::path dir = freshDir("nocal");
  const std::string cell = sourcePath("config/cells/engine_assembly.yaml").string();
  const std::string base = std::string(CELLGUARD_EXE) + " monitor " + cell + " --source sim:" +
                           sourcePath("datasets/scenarios/empty_cell.yaml").string() +
                           " --duration 1 --quiet --out " + (dir / "out").string() +
                           " --projector png:" + (dir / "png").string();
  EXPECT_EQ(run(base + " 2>" + (dir / "log.txt").string()), 1);
  EXPECT_NE(tail(dir / "log.txt").find("--projector needs --projector-calibration FILE"),
            std::string::npos)
      << tail(dir / "log.txt");
  EXPECT_EQ(run(base + " --projector-calibration " + (dir / "none.yaml").string() + " 2>" +
                (dir / "log.txt").string()),
            1);
  EXPECT_NE(tail(dir / "log.txt").find("none.yaml"), std::string::npos) << tail(dir / "log.txt");
}

}  // namespace
}  // namespace cellguard::ui::projector
