#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calib/board.hpp"
#include "perception/robot_state.hpp"

namespace cellguard::app::calibrate {

/// When the wizard captures a view by itself.
struct CaptureOptions {
  calib::BoardSpec board;
  double still_time = 0.3;     ///< [s] board (and robot) still for this long before a capture
  double still_px = 0.3;       ///< [px] largest corner motion between frames that is "still"
  double still_rad = 2e-3;     ///< [rad] largest joint motion between readings that is "still"
  double new_place_px = 25.0;  ///< [px] a view must move the board's centre this far, or
  double new_turn_deg = 8.0;   ///< turn or tip its image this much, from every earlier view
  int max_views = 40;          ///< then capturing stops
};

/// One captured view.
struct CapturedView {
  cv::Mat image;                         ///< 8-bit grey, as detected
  std::vector<Eigen::Vector2d> corners;  ///< pattern order (calib::detectChessboard)
  perception::RobotState joints;         ///< the robot when it was taken (invalid: unknown)
  double time = 0.0;                     ///< [s] monitor clock
};

/// Decides, frame by frame, when a view of the board is worth keeping: the board is found, it
/// and the robot have held still for `still_time` (no motion blur, and the robot's pose is the
/// one the image shows), and it adds to the views so far (another place in the image, or
/// another turn or tilt of the board). What the wizard's automatic capture does.
class BoardCapture {
 public:
  explicit BoardCapture(CaptureOptions options) : options_(std::move(options)) {}

  /// Looks at one frame: `image` 8-bit grey, `time` [s], `joints` the latest reading (invalid
  /// when the robot is unknown: only the board's stillness counts). Returns the view when this
  /// frame is captured. `status` says what the frame showed ("board found, holding still 0.2 s",
  /// "no board", "like view 3").
  std::optional<CapturedView> offer(const cv::Mat& image, double time,
                                    const perception::RobotState& joints, std::string& status);

  const std::vector<CapturedView>& views() const { return views_; }
  /// The board's corners in the last frame offered; empty when it was not looked for (robot
  /// moving) or not found.
  const std::vector<Eigen::Vector2d>& lastCorners() const { return last_corners_; }
  bool full() const { return static_cast<int>(views_.size()) >= options_.max_views; }

 private:
  /// Index of an earlier view this one resembles, or -1.
  int similarView(const std::vector<Eigen::Vector2d>& corners) const;

  CaptureOptions options_;
  std::vector<CapturedView> views_;
  std::vector<Eigen::Vector2d> last_corners_;
  perception::RobotState last_joints_;
  double still_since_ = -1.0;
  bool captured_this_stay_ = false;
};

/// An amplitude (IR) image as the 8-bit picture a chessboard detector reads: scaled so that
/// its brightest 0.5 % saturate (amplitudes have no fixed white level).
cv::Mat amplitudePicture(const std::vector<std::uint16_t>& amplitude, int width, int height);

}  // namespace cellguard::app::calibrate
