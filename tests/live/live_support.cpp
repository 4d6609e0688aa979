#include "tests/live/live_support.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "config/extrinsics_file.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard::test {

live::LinkInput ScriptedLink::poll() {
  live::LinkInput in;
  if (decisions.empty()) return in;
  const double t = decisions.back().time;
  in.hold = hold_(t);
  if (stop_at_ >= 0 && t >= stop_at_ && !stopped_) {
    stopped_ = true;
    in.commands.push_back({perception::CommandKind::kStop, "scripted PLC"});
  }
  return in;
}

std::filesystem::path freshDir(const std::string& name) { return scratchDir("live_" + name); }

std::vector<std::string> lines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> decisionRows(const std::filesystem::path& frames_csv) {
  std::vector<std::string> out;
  for (const std::string& line : lines(frames_csv)) {
    std::stringstream ss(line);
    std::string field, row;
    // index..min_distance_m are the first 13 columns (skipped excluded: always 0 live).
    for (int k = 0; k < 13 && std::getline(ss, field, ','); ++k) {
      if (k != 2) row += field + ",";
    }
    out.push_back(row);
  }
  return out;
}

int runCommand(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

void expectCalibrationWithinLimits(const std::filesystem::path& report_json) {
  const auto report = nlohmann::json::parse(std::ifstream(report_json));
  ASSERT_TRUE(report.contains("truth")) << report.dump(2);
  const nlohmann::json& t = report["truth"];
  EXPECT_LT(t["fx_error_rel"].get<double>(), 0.005);
  EXPECT_LT(t["fy_error_rel"].get<double>(), 0.005);
  EXPECT_LT(t["cx_error_px"].get<double>(), 1.0);
  EXPECT_LT(t["cy_error_px"].get<double>(), 1.0);
  EXPECT_LT(t["camera_position_error_m"].get<double>(), 0.005);
  EXPECT_LT(t["camera_rotation_error_deg"].get<double>(), 0.2);
  // The projector: calibrated from placements spread over its image, its table homography puts
  // Z_d's border within 2 projector pixels of where the true projector lights it.
  ASSERT_TRUE(t["projector_border_error_px"].is_number()) << report.dump(2);
  EXPECT_LT(t["projector_border_error_px"].get<double>(), 2.0);
  EXPECT_GE(report["projector"]["placements"].get<int>(), 10);
  const std::filesystem::path dir = report_json.parent_path();
  for (const char* f : {"projector.yaml", "projector_pose.yaml", "check_projector.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // The pose belongs to this cell: it names the camera it came through and the table it maps.
  const config::ExtrinsicsFile pose =
      config::loadExtrinsicsFile(dir / "projector_pose.yaml", "T_robot_projector");
  EXPECT_EQ(pose.metadata.camera, "kinect_ceiling");
  ASSERT_TRUE(pose.table_plane.has_value());
  EXPECT_LT(std::abs(pose.table_plane->w()), 0.01);  // the engine cell's table, at z = 0
  EXPECT_GT(pose.table_plane->z(), 0.9999);
  EXPECT_TRUE(report["check"]["passed"].get<bool>());
  EXPECT_GE(report["capture"]["views"].get<int>(), 15);
}

}  // namespace cellguard::test
