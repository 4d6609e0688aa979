#pragma once

#include <filesystem>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "calib/steps.hpp"

namespace cellguard::app::calibrate {

/// `cellguard calibrate wizard CELL --source SRC [--camera NAME] [--robot ROBOT] --out DIR
/// [--auto]`.
struct SourceWizardOptions {
  std::filesystem::path cell;       ///< the cell file whose camera is calibrated
  std::string camera;               ///< --camera: that camera's name; empty: the cell's first
  std::string source;               ///< a live source (live::makeSource): sim:, openni2, ros1, ...
  std::vector<std::string> robots;  ///< robot links; the one that reads joints gives the poses
  std::filesystem::path out;        ///< the session folder: every step saves here and resumes
  bool automatic = false;           ///< --auto: every default, no questions
  bool board_given = false;         ///< --board/--square given (else a sim scenario's board)
  calib::BoardChoice board;
  double capture_seconds = 0.0;  ///< [s] of source time to capture at most; 0: until the source
                                 ///< ends or enough views
  int max_views = 40;
  /// --projector: where the projector's pattern is shown (png:DIR, a monitor index or name, or
  /// window); empty: only a simulated cell's own projector, else the projector step is skipped.
  std::string projector;
  std::string projector_size;   ///< WxH [px]; empty: the simulated projector's or 1920x1080
  std::string pattern = "5x4";  ///< inner corners of the projected chessboard
  /// --preview: window, png:DIR or none; empty: a window when $DISPLAY is set and not --auto.
  std::string preview;
  double pattern_square = 48.0;  ///< [projector px]
};

/// The wizard on a live source: captures views of the board held by the robot (eye-to-hand)
/// from the source's amplitude (IR) images by itself, reading the robot's pose for each from the
/// joints the source or a robot link delivers (nothing is typed), then calibrates the
/// intrinsics, the camera-to-robot pose (Park–Martin, refined) and checks the result on the
/// cell's table and the robot. With a projector (`projector`, or the simulated cell's), the
/// pattern is shown on the board after each view and the projector is calibrated as an inverse
/// camera from the placements where it lands wholly on the print. Writes into `out`:
/// intrinsics/view_NN.png, poses.yaml, camera.yaml, extrinsics.yaml, projector/board_K.png and
/// pattern_K.png, projector.yaml and projector_pose.yaml, check_projector.png, check.txt, cell.yaml
/// (the cell using them, which `cellguard config` accepts) and report.json (with `truth.*` errors
/// when the source is a simulation of a calibration scenario). A step whose file exists is skipped
/// (rerun resumes). Returns whether the check passed. Throws calib::CalibrationError,
/// config::ConfigError or std::runtime_error naming what failed; the steps before it stay saved.
bool runSourceWizard(const SourceWizardOptions& options, std::istream& in, std::ostream& out);

}  // namespace cellguard::app::calibrate
