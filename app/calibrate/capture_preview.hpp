#pragma once

#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

#include "app/calibrate/board_capture.hpp"

namespace cellguard::app::calibrate {

/// What the wizard shows while it captures (`--preview`), so that the person moving the robot
/// sees what the camera sees: the IR picture (scaled up to at least 1000 px wide) with the
/// board's corners as found in this frame, the corners of every view captured so far (the
/// coverage) over the 3×3 grid of the intrinsics report with the regions that still need views
/// shaded, and a status strip (views, projector placements, what holds the capture up, what is
/// still missing). Outputs: "window" (an OpenCV window on $DISPLAY, 10 images a second of source
/// time) or "png:DIR" (DIR/preview_NNNN.png, one a second). Not thread-safe: the wizard's
/// thread.
class CapturePreview {
 public:
  /// Throws std::invalid_argument for another `spec`, std::runtime_error when the window cannot
  /// be opened (no display) or DIR cannot be made.
  explicit CapturePreview(const std::string& spec);
  ~CapturePreview();

  /// One frame: `picture` 8-bit grey (the camera's size), `time` [s] source time.
  void show(double time, const cv::Mat& picture, const BoardCapture& capture,
            const std::string& status, int placements);

  /// The image show() puts out (BGR), for tests.
  cv::Mat render(const cv::Mat& picture, const BoardCapture& capture, const std::string& status,
                 int placements) const;

 private:
  std::string window_;  // empty: PNGs
  std::string dir_;
  double period_;
  double last_ = -1e9;
  int written_ = 0;
};

}  // namespace cellguard::app::calibrate
