#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "app/ui/projector/projector_calibration.hpp"
#include "app/ui/ui_frame.hpp"

namespace cellguard::ui::projector {

/// What the projected UI draws and where (docs/operator-ui.md, "Projected table UI").
struct RenderOptions {
  /// [m] Gap between the true danger zone Z_d and the inner edge of its red border: the border
  /// is drawn outside Z_d by at least this much, never inside, so that a calibration error up to
  /// it (the cell's separation.position_uncertainty is 0.02 m) still shows the person the
  /// border before they reach Z_d.
  double danger_outset = 0.02;
  double danger_width_px = 6.0;  ///< [projector px] width of the red border
  double robot_width_px = 3.0;   ///< [projector px] width of the robot zone's outline
  double region_width_px = 3.0;  ///< [projector px] width of a confirm region's outline
  /// [m, robot (x, y)] centre of the status strip; the default lies on the operator's edge of
  /// the engine_assembly cell's table, between the ENABLE/GO/CONFIRM row and the STOP button.
  Eigen::Vector2d status_at{0.0, 1.30};
  double status_height = 0.0;   ///< [m] of the strip above the table (full projection)
  double status_letter = 0.04;  ///< [m] letter height of the status line
  /// Robot (x, y) direction from the table towards where the operator stands: every text reads
  /// upright for a person there (default +y, the engine cell's operator side).
  Eigen::Vector2d operator_side{0.0, 1.0};
  double label_letter = 0.022;  ///< [m] letter height of the buttons' names and looks
  /// [m, robot frame] The AR view's registration markers (ui::registrationMarkers), drawn in
  /// white as cross-hairs numbered 1..N at their table points (x, y; z is the table's); empty:
  /// none.
  std::vector<Eigen::Vector3d> markers;
  double marker_size = 0.03;  ///< [m] span of a marker's cross-hair and its number's height
};

/// Draws one UiFrame in projector pixels: a black image (a projector adds light) of the
/// calibration's size with the danger zone's red border (around Z_d ∪ Z_r: Z_d is the ring
/// around the robot zone), the robot zone's outline, the confirm
/// regions, the buttons, the registration markers and the status strip. Table geometry goes through
/// the calibration's homography (contours computed on the table, their points projected, lines
/// drawn directly in projector pixels); the status strip at status_height uses the full projection.
/// Not thread safe: one renderer per thread. Never throws for any frame (an empty or mismatched
/// mask draws nothing of that zone).
class ProjectorRenderer {
 public:
  ProjectorRenderer(const calib::ProjectorResult& calibration, RenderOptions options = {});

  /// The BGR image for the projector (width × height of the calibration).
  cv::Mat render(const UiFrame& frame) const;

  /// [m] Distance from Z_d's true border to the centre line of the red border as drawn:
  /// danger_outset plus half the border's width and 2 pixels (antialiasing, the lit pixels'
  /// footprint) at the table's most compressed scale over the part of the grid the
  /// projector lights, plus the contour's
  /// interpolationSlack(), so that its inner edge lies at least danger_outset outside Z_d
  /// everywhere.
  double dangerCentreOffset(const geometry::GridConfig& grid) const;

  const ProjectorModel& model() const { return model_; }
  const RenderOptions& options() const { return options_; }

  /// The colours (BGR) of the UI, for docs and tests.
  static cv::Scalar dangerColour() { return {0, 0, 255}; }
  static cv::Scalar robotColour() { return {0, 170, 255}; }
  static cv::Scalar regionColour() { return {255, 255, 0}; }

 private:
  void drawZones(cv::Mat& image, const UiFrame& frame) const;
  void drawRegions(cv::Mat& image, const UiFrame& frame) const;
  void drawButtons(cv::Mat& image, const UiFrame& frame) const;
  void drawMarkers(cv::Mat& image) const;
  void drawStatus(cv::Mat& image, const UiFrame& frame) const;

  ProjectorModel model_;
  RenderOptions options_;
};

/// The status line: "RUN", "HALT: intrusion", "WAIT CONFIRM: still_region", "STOP", "FAULT:
/// camera_moved" (reasons as the frame gives them), "LEARNING" while the background is learnt.
std::string statusText(const UiFrame& frame);

}  // namespace cellguard::ui::projector
