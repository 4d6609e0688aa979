#include "app/calibrate/calibrate_commands.hpp"

namespace cellguard::app::calibrate {

void addCheckCommand(CLI::App* parent) {
  auto a = std::make_shared<calib::CheckStep>();
  CLI::App* cmd = parent->add_subcommand(
      "check",
      "Check a calibration on a depth frame: fit the table plane in the robot frame (height "
      "offset, tilt) and, with --cell and --joints, compare the depth points near the robot with "
      "its capsule model at that joint state (median and p95 distance). Prints PASS or FAIL "
      "with the limits; exits 1 on FAIL.");
  cmd->add_option("--camera", a->camera, "camera intrinsics (default: the cell camera's)");
  cmd->add_option("--extrinsics", a->extrinsics, "T_robot_camera file (default: the cell's)");
  cmd->add_option("--cell", a->cell, "cell config YAML: the robot model (and the camera)");
  cmd->add_option("--camera-name", a->camera_name,
                  "which of the cell's cameras is checked (its ranges, and its calibration "
                  "where --camera or --extrinsics is left out); default: the first");
  cmd->add_option("--joints", a->joints, "joint state q1,...,q6 [rad] of the robot in the frame")
      ->delimiter(',')
      ->expected(6);
  cmd->add_option("--depth", a->depth, "16-bit depth PNG [mm]")->required();
  cmd->add_option("--table-height", a->table.table_height, "expected table z [m]")
      ->capture_default_str();
  cmd->add_option("--workspace", a->workspace, "xmin ymin xmax ymax of the table area [m]")
      ->expected(4);
  cmd->add_option("--max-height-error", a->table.max_height_error, "[m]")->capture_default_str();
  cmd->add_option("--max-tilt", a->table.max_tilt_deg, "[deg]")->capture_default_str();
  cmd->add_option("--robot-near", a->robot.near_distance, "robot points within this [m]")
      ->capture_default_str();
  cmd->add_option("--robot-max-median", a->robot.max_median, "robot median limit [m]")
      ->capture_default_str();
  cmd->callback([a] {
    bool pass = false;
    guarded([&] { pass = calib::runCheckStep(*a, std::cout); });
    if (!pass) throw CLI::RuntimeError(1);
  });
}

}  // namespace cellguard::app::calibrate
