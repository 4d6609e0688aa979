#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <string>

#include "app/ui/projector/projector_calibration.hpp"

namespace cellguard::ui::projector {

/// Where a line of text lies in the robot frame: a flat box on a horizontal plane.
struct TextPlacement {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< [m, robot frame]
  Eigen::Vector2d right{1, 0};  ///< unit reading direction on the table (robot x, y)
  double height = 0.03;         ///< [m] letter height (cap height of the font)
  /// Draw through the homography (centre on the calibrated table plane) instead of the full
  /// projection (a box at a height).
  bool on_table = true;
};

/// Draws `text` (OpenCV's Hershey simplex font) so that it reads upright, at its place, for a
/// person looking along -up (up = `right` turned 90° counter-clockwise seen from above). The
/// glyphs are drawn into a small image at about the projector's resolution there and mapped
/// into `image` (BGR, projector pixels) with the homography of the box's four projected
/// corners, so only the letters go through a warp; lines of the UI are drawn directly.
/// Adds light: a pixel becomes max(pixel, colour * coverage). Returns the box's projected corner
/// pixels' bounding width [px] (0 when nothing was drawn: behind the projector, off the image).
double drawTableText(cv::Mat& image, const ProjectorModel& model, const std::string& text,
                     const TextPlacement& place, const cv::Scalar& colour);

/// The table box [m] (width along `right`, height) that `text` takes at `letter_height`.
Eigen::Vector2d textBox(const std::string& text, double letter_height);

}  // namespace cellguard::ui::projector
