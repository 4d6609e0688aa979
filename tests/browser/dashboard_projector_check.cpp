// The projector half of issue 16's combined "Done when" run: DashboardBrowserTest runs
// `cellguard monitor` on sim:intrusions at real time with --http AND --projector png:DIR
// --projector-calibration config/cells/engine_assembly_projector.yaml; this checks the PNGs of
// that run (CTest runs it after the browser test, on its output folder in
// $CELLGUARD_DASHBOARD_OUT): the danger border within 2 projector px of where the calibration
// puts Z_d's border, no red inside Z_d, and the four registration markers the dashboard sent
// drawn where the calibration puts them. Skips, saying why, when the browser test did not run
// the monitor (no Chromium, node or playwright-core).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "app/sim/robot_motion.hpp"
#include "app/sim/scripted_trajectory.hpp"
#include "app/ui/projector/projector_calibration.hpp"
#include "app/ui/projector/projector_renderer.hpp"
#include "app/ui/registration_markers.hpp"
#include "config/scenario.hpp"
#include "geometry/zones.hpp"
#include "tests/support/data.hpp"
#include "tests/ui/projector/border_check.hpp"

namespace cellguard::ui::projector {
namespace {

namespace fs = std::filesystem;
using test::sourcePath;

// frames.csv of the monitor run: frame index -> timestamp [s].
std::map<std::uint64_t, double> frameTimes(const fs::path& csv) {
  std::map<std::uint64_t, double> out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string index, time;
    std::getline(ss, index, ',');
    std::getline(ss, time, ',');
    out[std::stoull(index)] = std::stod(time);
  }
  return out;
}

// The scripted arm's joints at `time` [s]: the scenario runs open loop (its arm never stops).
geometry::JointVector jointsAt(const config::ScenarioConfig& scenario, double time) {
  sim::RobotMotion motion(
      sim::resolveTrajectory(scenario, geometry::RobotModel(scenario.cell.robot)));
  const double dt = 0.002;
  for (double t = 0; t + dt / 2 < time; t += dt) motion.advance(dt, true);
  return motion.q();
}

TEST(DashboardProjector, PngsOfTheCombinedRunShowTheBorderAndMarkersWhereTheCalibrationPutsThem) {
  const char* out_env = std::getenv("CELLGUARD_DASHBOARD_OUT");
  ASSERT_TRUE(out_env) << "set CELLGUARD_DASHBOARD_OUT to DashboardBrowserTest's output folder";
  const fs::path out = out_env;
  const fs::path png_dir = out / "projector";
  if (!fs::is_directory(png_dir))
    GTEST_SKIP() << "no " << png_dir << ": DashboardBrowserTest did not run the monitor (it "
                 << "skips without node, Chromium or tests/browser/node_modules; see its output)";
  const config::ScenarioConfig scenario =
      config::loadScenario(sourcePath("datasets/scenarios/intrusions.yaml"));
  const config::CellConfig& cell = scenario.cell;
  const calib::ProjectorResult cal =
      loadProjectorCalibration(sourcePath("config/cells/engine_assembly_projector.yaml"));
  const std::map<std::uint64_t, double> times = frameTimes(out / "monitor" / "frames.csv");
  // The arm dwells at its first tool waypoint from 3.6 s on (the scenario's script): PNGs from
  // 4 s on show that pose's zone whatever the render thread's timing.
  std::vector<std::pair<double, fs::path>> dwell;
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(png_dir)) {
    if (e.path().extension() != ".png") continue;
    ++pngs;
    const auto t = times.find(std::stoull(e.path().stem().string()));
    if (t != times.end() && t->second >= 4.0) dwell.emplace_back(t->second, e.path());
  }
  std::sort(dwell.begin(), dwell.end());
  // 14 s at --projector-rate 5: the render thread kept up with the run.
  EXPECT_GE(pngs, 40u) << "PNGs in " << png_dir;
  ASSERT_GE(dwell.size(), 10u) << "PNGs of frames after 4 s in " << png_dir;

  const geometry::WorkspaceGrid grid(cell.workspace.grid);
  const geometry::Zones zones = geometry::computeZones(
      grid, geometry::RobotModel(cell.robot).bodyAt(jointsAt(scenario, dwell.front().first)),
      cell.zones);
  geometry::Mask zone = zones.danger;  // the border goes around Z_d and the Z_r it surrounds
  for (int i = 0; i < zone.size(); ++i)
    if (zones.robot.at(i)) zone.setAt(i);
  const ProjectorRenderer renderer(cal);
  const double centre = renderer.dangerCentreOffset(cell.workspace.grid);
  const ProjectorImage image = projectorImage(cal);
  const std::vector<Eigen::Vector3d> markers =
      registrationMarkers(cell.workspace.grid, cell.workspace.table_height, &image);
  // The markers the dashboard sent the page (saved by dashboard_test.mjs) are the projector's.
  std::ifstream markers_file(out / "markers.json");
  ASSERT_TRUE(markers_file) << out / "markers.json";
  const nlohmann::json sent = nlohmann::json::parse(markers_file, nullptr, false);
  ASSERT_TRUE(sent.is_array() && sent.size() == markers.size()) << sent.dump();
  for (size_t i = 0; i < markers.size(); ++i)
    EXPECT_LT((Eigen::Vector3d(sent[i].value("x", 1e9), sent[i].value("y", 1e9),
                               sent[i].value("z", 1e9)) -
               markers[i])
                  .norm(),
              1e-9)
        << "marker " << i + 1 << " the page got: " << sent[i].dump();
  // The first, a middle and the last PNG of the dwell.
  for (const std::size_t k : {std::size_t(0), dwell.size() / 2, dwell.size() - 1}) {
    const fs::path& file = dwell[k].second;
    const cv::Mat img = cv::imread(file.string());
    ASSERT_EQ(img.cols, 1920) << file;
    ASSERT_EQ(img.rows, 1080) << file;
    const testing::RedPixels red = testing::redPixels(img, cal, zone, cell.workspace.grid);
    EXPECT_GT(red.red, 5000) << file;
    EXPECT_GE(red.nearest, renderer.options().danger_outset - 0.002)
        << "red inside or too near Z_d at pixel " << red.worst_near << " of " << file;
    EXPECT_LE(red.farthest, 2 * centre)
        << "red off the border at " << red.worst_far << " of " << file;
    const testing::BorderFit fit =
        testing::borderFit(img, renderer.model(), zone, cell.workspace.grid, centre);
    EXPECT_GT(fit.checked, 200) << file;
    EXPECT_EQ(fit.missing, 0) << file;
    EXPECT_LE(fit.worst_px, 2.0) << "at " << fit.worst_at.transpose() << " of " << file;
    std::cout << file.filename().string() << " (" << dwell[k].first << " s): border at "
              << fit.checked << " points, worst " << fit.worst_px << " px off; " << red.red
              << " red pixels " << red.nearest << "-" << red.farthest << " m out of Z_d\n";
    // The markers: white where their cross-hairs' lines cross.
    for (size_t i = 0; i < markers.size(); ++i) {
      const Eigen::Vector2d px = *renderer.model().point(markers[i]);
      const cv::Vec3b c = img.at<cv::Vec3b>(int(std::lround(px.y())), int(std::lround(px.x())));
      EXPECT_TRUE(c[0] > 200 && c[0] == c[1] && c[1] == c[2])
          << "marker " << i + 1 << " at pixel " << px.transpose() << " of " << file << ": " << c;
    }
  }
}

}  // namespace
}  // namespace cellguard::ui::projector
