#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <ostream>

#include "calib/steps.hpp"
#include "calib/steps_io.hpp"
#include "config/cell_config.hpp"
#include "config/extrinsics_file.hpp"

namespace cellguard::calib {
namespace {

// The cell's camera named `name` (the first when empty).
geometry::CameraConfig cellCamera(const config::CellConfig& cell, const std::string& name) {
  const int k = name.empty() ? 0 : config::cameraIndex(cell, name);
  if (k < 0) {
    throw CalibrationError("--camera-name: the cell has no camera '" + name +
                           "' (its cameras: " + config::cameraNames(cell) + ")");
  }
  return cell.cameras.at(static_cast<size_t>(k));
}

// The camera to check: the files given, else the cell config's camera.
geometry::CameraConfig checkedCamera(const CheckStep& s, const config::CellConfig* cell) {
  if ((s.camera.empty() || s.extrinsics.empty()) && cell == nullptr)
    throw CalibrationError("give --camera and --extrinsics, or --cell");
  if (!s.camera_name.empty() && cell == nullptr)
    throw CalibrationError("--camera-name needs --cell");
  geometry::CameraConfig cam = cell ? cellCamera(*cell, s.camera_name) : geometry::CameraConfig{};
  if (!s.camera.empty()) cam.intrinsics = loadIntrinsics(s.camera);
  if (!s.extrinsics.empty()) cam.T_robot_camera = config::loadExtrinsics(s.extrinsics);
  return cam;
}

std::vector<uint16_t> loadDepth(const std::string& path, const geometry::Intrinsics& k) {
  const cv::Mat depth = detail::readImage(path, cv::IMREAD_ANYDEPTH, /*depth=*/true);
  if (depth.type() != CV_16UC1) throw CalibrationError(path + ": not a 16-bit depth PNG (mm)");
  if (depth.cols != k.width || depth.rows != k.height)
    throw CalibrationError(path + ": depth is " + std::to_string(depth.cols) + "x" +
                           std::to_string(depth.rows) + " but the camera is " +
                           std::to_string(k.width) + "x" + std::to_string(k.height));
  return {depth.begin<uint16_t>(), depth.end<uint16_t>()};
}

bool checkRobot(const CheckStep& s, const config::CellConfig* cell,
                const geometry::CameraConfig& cam, const std::vector<uint16_t>& depth,
                std::ostream& log) {
  if (s.joints.size() != 6) throw CalibrationError("--joints takes 6 joint angles q1,...,q6 [rad]");
  if (cell == nullptr) throw CalibrationError("--joints needs --cell for the robot model");
  geometry::JointVector q;
  for (size_t i = 0; i < 6; ++i) q[i] = s.joints[i];
  RobotCheckOptions o = s.robot;
  // The base stands on the table: table points next to it are not robot points.
  if (!std::isfinite(o.min_z)) o.min_z = s.table.table_height + 0.02;
  const geometry::RobotBody body = geometry::RobotModel(cell->robot).bodyAt(q);
  const RobotCheckResult r = checkRobotSurface(depth, cam, body, o);
  log << r.summary << "\n";
  return r.pass;
}

}  // namespace

bool runCheckStep(const CheckStep& s, std::ostream& log) {
  std::optional<config::CellConfig> cell;
  if (!s.cell.empty()) cell = config::loadCellConfig(s.cell);
  const config::CellConfig* c = cell ? &*cell : nullptr;
  const geometry::CameraConfig cam = checkedCamera(s, c);
  const std::vector<uint16_t> depth = loadDepth(s.depth, cam.intrinsics);
  TableCheckOptions o = s.table;
  if (s.workspace.size() == 4) {
    o.workspace_min = {s.workspace[0], s.workspace[1]};
    o.workspace_max = {s.workspace[2], s.workspace[3]};
  }
  const TableCheckResult t = checkTable(depth, cam, o);
  log << t.summary << "\n";
  const bool robot_ok = s.joints.empty() || checkRobot(s, c, cam, depth, log);
  return t.pass && robot_ok;
}

}  // namespace cellguard::calib
