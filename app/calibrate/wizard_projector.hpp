#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/calibrate/board_capture.hpp"
#include "app/calibrate/projected_pattern.hpp"
#include "app/calibrate/wizard_feed.hpp"
#include "calib/projector.hpp"
#include "config/cell_config.hpp"
#include "geometry/robot_body.hpp"

namespace cellguard::app::calibrate {

/// The screen the wizard's projector step shows its pattern on: `output` (`--projector`:
/// png:DIR or a window; empty for none) of `size` ("WxH"; empty: the simulated projector's or
/// 1920x1080), and the simulated cell's projector when the source is a simulation that has one.
/// Null when there is neither, with `why` saying so. Throws like ui::projector::makeProjectorOutput
/// and std::invalid_argument for a bad size.
std::unique_ptr<PatternScreen> makePatternScreen(const std::string& output, const std::string& size,
                                                 WizardFeed& feed, std::string& why);

/// The projector's half of each captured view: with the board still, the screen shows the
/// pattern, then its inverse, then goes dark; the camera's images of the three give the pattern
/// without the print (projectedPicture). A placement counts when the whole pattern is found on
/// the printed board; it is saved as DIR/board_K.png, DIR/pattern_K.png and DIR/pattern_K.txt
/// (K = 1, 2, ...; the projector pixel of the pattern's first inner corner), what `cellguard
/// calibrate projector --views DIR` reads. The pattern starts in the middle of the projector's
/// image; from the third placement on it is aimed at the board, through a first calibration of
/// the placements so far with the cell's nominal camera, so that the placements spread over the
/// projector's image as the board moves over the table.
class ProjectedCapture {
 public:
  ProjectedCapture(PatternScreen& screen, calib::ProjectorPattern pattern, calib::BoardSpec board,
                   geometry::CameraConfig nominal_camera, double table_height,
                   std::filesystem::path dir);

  /// After `view` was captured from the frame whose amplitude was `dark` at `time` [s]. Reads
  /// the next frames from `feed`. Returns false when the source ended meanwhile. `status` says
  /// what came of it.
  bool capture(WizardFeed& feed, const CapturedView& view, const std::vector<std::uint16_t>& dark,
               double time, std::string& status);
  int placements() const { return saved_; }

  double settle = 0.1;      ///< [s] from showing an image to the first frame that counts
  double still_rad = 2e-3;  ///< [rad] largest joint motion while the three images are taken

 private:
  /// Shows `image` and returns the amplitude of the first frame `settle` after `since`.
  bool grab(WizardFeed& feed, const cv::Mat& image, double& since,
            std::vector<std::uint16_t>& amplitude);
  /// The pattern placed for the board seen at `board_pixels`.
  calib::ProjectorPattern aimed(const std::vector<Eigen::Vector2d>& board_pixels) const;
  /// Recalibrates the first guess from the placements so far (kept when it fails).
  void refineGuess();

  PatternScreen& screen_;
  calib::ProjectorPattern pattern_;
  calib::BoardSpec board_;
  geometry::CameraConfig camera_;
  double table_height_;
  std::filesystem::path dir_;
  std::vector<calib::ProjectorView> placements_;
  std::optional<calib::ProjectorResult> guess_;
  int saved_ = 0;
};

/// The table plane n·p + d = 0 (robot frame, n.z > 0) fitted to a depth image (16-bit PNG, mm)
/// of the calibrated camera. Throws calib::CalibrationError when it cannot be read or fitted.
Eigen::Vector4d measuredTablePlane(const std::filesystem::path& depth_png,
                                   const geometry::CameraConfig& camera, double table_height);

/// Z_d's border on the table for the robot at `q`: the centres of the danger cells with a
/// neighbour outside Z_d [m, robot (x, y)].
std::vector<Eigen::Vector2d> dangerBorder(const config::CellConfig& cell,
                                          const geometry::JointVector& q);

/// How far a calibrated projector puts table points from where the true projector (`truth`,
/// undistorted, T_robot_camera = T_robot_projector) lights them, at z = table_height: max and RMS
/// [projector px] over `points`.
struct BorderError {
  double max_px = 0.0;
  double rms_px = 0.0;
};
BorderError borderError(const calib::ProjectorResult& calibrated,
                        const geometry::CameraConfig& truth, double table_height,
                        const std::vector<Eigen::Vector2d>& points);

/// The check image for the person to look at: Z_d's border (red, drawn as the operator UI does)
/// and the robot zone for the robot at `q`, in projector pixels through `calibration` (BGR).
cv::Mat projectorCheckImage(const calib::ProjectorResult& calibration,
                            const config::CellConfig& cell, const geometry::JointVector& q);

}  // namespace cellguard::app::calibrate
