#include "app/calibrate/calibrate_commands.hpp"

namespace cellguard::app::calibrate {

void addIntrinsicsCommand(CLI::App* parent) {
  auto a = std::make_shared<calib::IntrinsicsStep>();
  CLI::App* cmd = parent->add_subcommand(
      "intrinsics",
      "Calibrate a camera from a folder of chessboard or ChArUco images. Rejects views with no "
      "board, blurred or too oblique ones (with the reason), reports RMS and per-view errors, and "
      "which image regions still need views. Writes OUT (OpenCV FileStorage YAML), OUT_ros.yaml "
      "(ROS camera_info) and OUT_coverage.png.");
  cmd->add_option("--images", a->images, "folder of images (png, jpg, bmp, tif, pgm)")->required();
  cmd->add_option("--out", a->out, "output calibration, e.g. camera.yaml")->required();
  cmd->add_option("--camera-name", a->camera_name,
                  "the camera's name in its cell, recorded in OUT: a cell then refuses the file "
                  "for another camera");
  addBoardOptions(cmd, a->board, true);
  cmd->add_flag("--fix-aspect", a->fix_aspect, "force fx = fy");
  cmd->add_flag("--zero-tangent", a->zero_tangent, "force p1 = p2 = 0");
  cmd->add_flag("--fix-k3", a->fix_k3, "force k3 = 0 (advisable with few views)");
  cmd->add_option("--max-tilt", a->max_tilt, "reject views tilted more than this [deg]")
      ->capture_default_str();
  cmd->add_option("--max-edge-width", a->max_edge, "reject views blurrier than this [px]")
      ->capture_default_str();
  cmd->callback([a] { guarded([&] { calib::runIntrinsicsStep(*a, std::cout); }); });
}

}  // namespace cellguard::app::calibrate
