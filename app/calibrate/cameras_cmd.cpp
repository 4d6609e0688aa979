// cellguard calibrate cameras: do the cameras' calibrations agree with each other? Reads a
// recording (a dataset of several cameras with joints.csv), feeds calib::CameraAgreement.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "app/calibrate/calibrate_commands.hpp"
#include "app/dataset/dataset_reader.hpp"
#include "calib/camera_agreement.hpp"
#include "config/cell_config.hpp"
#include "geometry/grid.hpp"
#include "perception/joint_history.hpp"

namespace cellguard::app::calibrate {
namespace {

namespace fs = std::filesystem;

struct CamerasCheck {
  std::string dataset;
  std::string cell;  ///< empty: the dataset's cell.yaml
  int frames = 30;
  calib::CameraAgreementOptions options;
};

// The cell's cameras in the dataset's order, matched by name.
std::vector<geometry::CameraConfig> datasetCameras(const dataset::DatasetListing& d,
                                                   const config::CellConfig& cell,
                                                   const std::string& cell_label) {
  std::vector<geometry::CameraConfig> out;
  for (const auto& dc : d.info->cameras) {
    const geometry::CameraConfig* found = nullptr;
    for (const auto& c : cell.cameras)
      if (c.name == dc.name) found = &c;
    if (found == nullptr)
      throw dataset::InputError((d.dir / "dataset.yaml").string() + ": camera '" + dc.name +
                                "' is not in " + cell_label);
    if (found->intrinsics.width != dc.width || found->intrinsics.height != dc.height)
      throw dataset::InputError((d.dir / "dataset.yaml").string() + ": camera '" + dc.name +
                                "' records " + std::to_string(dc.width) + "x" +
                                std::to_string(dc.height) + " but " + cell_label + " says " +
                                std::to_string(found->intrinsics.width) + "x" +
                                std::to_string(found->intrinsics.height));
    out.push_back(*found);
  }
  if (out.size() < 2)
    throw dataset::InputError(d.dir.string() + ": records " + std::to_string(out.size()) +
                              " camera; the camera-to-camera check needs at least 2");
  return out;
}

// Up to n frame numbers spread evenly over [0, count).
std::vector<size_t> spread(size_t count, int n) {
  std::vector<size_t> out;
  const size_t m = std::min(count, static_cast<size_t>(std::max(1, n)));
  for (size_t i = 0; i < m; ++i)
    out.push_back(m == 1 ? 0 : (i * (count - 1) + (m - 1) / 2) / (m - 1));
  return out;
}

const geometry::ObjectConfig* objectNamed(const config::CellConfig& cell, const std::string& name) {
  for (const auto& o : cell.objects)
    if (o.name == name) return &o;
  return nullptr;
}

// One frame set into the check; false when a camera's pose at its frame time is unknown.
bool addSet(const dataset::FrameRef& ref, const dataset::DatasetListing& d,
            const config::CellConfig& cell, const geometry::RobotModel& model,
            const perception::JointHistory& joints, calib::CameraAgreement& check) {
  std::vector<perception::DepthFrame> frames = dataset::readFrameSet(ref, d.info->cameras);
  std::vector<std::vector<uint16_t>> depth(frames.size());
  std::vector<geometry::RobotBody> bodies(frames.size());
  for (size_t k = 0; k < frames.size(); ++k) {
    if (frames[k].depth_mm.empty()) continue;
    const perception::PoseAtFrame pose = joints.at(frames[k].timestamp);
    if (!pose.valid) return false;
    bodies[k] = model.bodyAt(pose.q, objectNamed(cell, pose.carried_object));
    depth[k] = std::move(frames[k].depth_mm);
  }
  check.add(depth, bodies);
  return true;
}

bool runCamerasCheck(const CamerasCheck& s, std::ostream& log) {
  const dataset::DatasetListing d = dataset::listDataset(s.dataset);
  if (!d.info)
    throw dataset::InputError(s.dataset + ": no dataset.yaml (the check needs its camera list)");
  if (!d.issues.empty()) throw dataset::InputError(d.issues.front().message);
  if (!d.has_joints || d.joints.empty())
    throw dataset::InputError((fs::path(s.dataset) / "joints.csv").string() +
                              ": missing or empty (the check needs the robot's joints)");
  const fs::path cell_file = s.cell.empty() ? d.cell_file : fs::path(s.cell);
  const config::CellConfig cell = config::loadCellConfig(cell_file);
  const std::vector<geometry::CameraConfig> cameras = datasetCameras(d, cell, cell_file.string());
  perception::JointHistory joints(std::numeric_limits<double>::infinity());
  for (const auto& j : d.joints) joints.add(j);

  calib::CameraAgreementOptions o = s.options;
  const geometry::WorkspaceGrid grid(cell.workspace.grid);
  o.table.table_height = cell.workspace.table_height;
  o.table.workspace_min = {grid.config().origin_x, grid.config().origin_y};
  o.table.workspace_max =
      o.table.workspace_min + grid.cellSize() * Eigen::Vector2d(grid.width(), grid.height());
  calib::CameraAgreement check(cameras, grid, o);
  const geometry::RobotModel model(cell.robot);
  int used = 0, skipped = 0;
  for (const size_t i : spread(d.frames.size(), s.frames))
    (addSet(d.frames[i], d, cell, model, joints, check) ? used : skipped) += 1;
  log << "calibrate cameras: " << d.dir.string() << " with " << cell_file.string() << ", " << used
      << " frame sets of " << d.frames.size();
  if (skipped > 0) log << " (" << skipped << " skipped: no joint reading at the frame time)";
  log << "\n";
  const calib::AgreementReport r = check.report();
  log << r.text;
  return r.pass;
}

}  // namespace

void addCamerasCommand(CLI::App* parent) {
  auto a = std::make_shared<CamerasCheck>();
  CLI::App* cmd = parent->add_subcommand(
      "cameras",
      "Check that the calibrations of a cell's cameras agree with each other, on a short "
      "recording (DATASET, at least 2 cameras, joints.csv) of the cell with the arm moving and "
      "nobody in it: per pair of cameras the difference of their table planes (height at the "
      "workspace centre, angle between the normals) and of the robot's heights where both see "
      "it (median |dz|, p95, horizontal offset). Prints PASS or FAIL per line with the limits; "
      "exits 1 on FAIL. See docs/calibration.md, \"Several cameras\".");
  cmd->add_option("DATASET", a->dataset, "the recording (a dataset folder)")->required();
  cmd->add_option("--cell", a->cell, "cell config YAML (default: the dataset's cell.yaml)");
  cmd->add_option("--frames", a->frames, "frame sets used, spread over the recording")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-height-error", a->options.table.max_height_error,
                  "limit on the difference of two cameras' table heights [m]")
      ->capture_default_str();
  cmd->add_option("--max-tilt", a->options.table.max_tilt_deg,
                  "limit on the angle between two cameras' table normals [deg]")
      ->capture_default_str();
  cmd->add_option("--max-robot-median", a->options.max_robot_median,
                  "limit on the median |dz| of the robot's heights [m]")
      ->capture_default_str();
  cmd->add_option("--max-robot-offset", a->options.max_robot_offset,
                  "limit on the horizontal offset between the cameras' views of the robot [m]")
      ->capture_default_str();
  cmd->add_option("--robot-near", a->options.robot.near_distance,
                  "robot points: within this of the robot's capsule model [m]")
      ->capture_default_str();
  cmd->callback([a] {
    bool pass = false;
    guarded([&] { pass = runCamerasCheck(*a, std::cout); });
    if (!pass) throw CLI::RuntimeError(1);
  });
}

}  // namespace cellguard::app::calibrate
