#include "app/calibrate/calibrate_commands.hpp"

namespace cellguard::app::calibrate {

void addExtrinsicsCommand(CLI::App* parent) {
  auto a = std::make_shared<calib::ExtrinsicsStep>();
  CLI::App* cmd = parent->add_subcommand(
      "extrinsics",
      "Place the camera in the robot frame. Hand-eye (AX = XB, then reprojection refinement): "
      "--poses FILE (poses: [{image, pose: [tx ty tz rx ry rz]}], m and axis-angle rad) or "
      "--visp DIR (intrinsics from its *camera.xml unless --camera is given). Or the board on "
      "the table: --touch FILE --image IMG. Writes OUT with a 4x4 T_robot_camera (eye-in-hand: "
      "T_gripper_camera) and its residuals.");
  cmd->add_option("--camera", a->camera, "camera intrinsics (OpenCV/ROS YAML or ViSP XML)");
  cmd->add_option("--out", a->out, "output, e.g. extrinsics.yaml")->required();
  cmd->add_option("--camera-name", a->camera_name,
                  "the camera's name in its cell, recorded in OUT: a cell then refuses the file "
                  "for another camera");
  cmd->add_option("--setup", a->setup, "eye-to-hand (fixed camera) or eye-in-hand")
      ->capture_default_str();
  cmd->add_option("--poses", a->poses, "pose list YAML naming one image per pose");
  cmd->add_option("--visp", a->visp, "ViSP folder: *pose_rPe_<i>.yaml with *image-<i>.png");
  cmd->add_option("--method", a->method, "tsai, park, horaud, andreff, daniilidis")
      ->capture_default_str();
  cmd->add_flag("--no-refine", a->no_refine, "keep the closed-form solution");
  cmd->add_option("--refine-intrinsics", a->refine_intrinsics,
                  "also refine the camera's intrinsics with the robot's poses and write them to "
                  "this file (eye-to-hand with an accurate robot: pins down the principal point)");
  cmd->add_option("--tag-id", a->tag_id, "use an AprilTag 36h11 of this id instead of the board");
  cmd->add_option("--tag-size", a->tag_size, "AprilTag side [m]")->capture_default_str();
  cmd->add_option("--touch", a->touch, "touched points YAML (touch_points: [{board, robot}])");
  cmd->add_option("--image", a->image, "image of the board on the table (with --touch)");
  addBoardOptions(cmd, a->board);
  cmd->callback([a] { guarded([&] { calib::runExtrinsicsStep(*a, std::cout); }); });
}

}  // namespace cellguard::app::calibrate
