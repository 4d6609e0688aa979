#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "calib/board.hpp"
#include "calib/projector.hpp"

namespace cellguard::sim {
class ProjectorLight;
}
namespace cellguard::ui::projector {
class ProjectorOutput;
}

namespace cellguard::app::calibrate {

/// Where the wizard shows the projector's images: the operator UI's projector output
/// (`--projector png:DIR` or a full-screen window) and, when the source is a simulated cell, the
/// simulator's projector, whose light the camera then sees. Not thread-safe: the wizard's thread.
class PatternScreen {
 public:
  /// Either may be null (not both for a useful screen). `width` × `height` [projector px].
  PatternScreen(std::unique_ptr<ui::projector::ProjectorOutput> output, sim::ProjectorLight* sim,
                int width, int height);
  ~PatternScreen();

  /// Shows an 8-bit grey or BGR image of the projector's size (the simulated projector lights
  /// with its grey). Throws std::runtime_error when the output fails (naming it),
  /// std::invalid_argument for another size or type.
  void show(const cv::Mat& image);
  void showBlack();
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  std::unique_ptr<ui::projector::ProjectorOutput> output_;
  sim::ProjectorLight* sim_;
  int width_, height_;
  std::uint64_t shown_ = 0;
};

/// The projected pattern as the camera sees it, without the print under it: from three
/// amplitude images of one still placement, projector dark (`dark`), showing the pattern
/// (`shown`) and its inverse (`inverse`), the ratio (shown − inverse) / (shown + inverse −
/// 2 dark): +1 where the pattern is white, −1 where black, whatever the surface's reflectance.
/// 8-bit: 128 + 100 × ratio; 128 (grey) where the projector adds less than `min_light` amplitude
/// units (shadow, outside its image). All three are width × height; throws
/// std::invalid_argument otherwise.
cv::Mat projectedPicture(const std::vector<std::uint16_t>& dark,
                         const std::vector<std::uint16_t>& shown,
                         const std::vector<std::uint16_t>& inverse, int width, int height,
                         double min_light = 40.0);

/// True when every projected corner lies on the printed board (inside its outer squares, as the
/// board's corners put them in the image through a homography): then all of them are on the
/// board's plane, which the projector calibration assumes. `board` and `pattern` in camera
/// pixels, board corners in calib::detectChessboard's order.
bool patternOnPrint(const std::vector<Eigen::Vector2d>& board, const calib::BoardSpec& spec,
                    const std::vector<Eigen::Vector2d>& pattern);

}  // namespace cellguard::app::calibrate
