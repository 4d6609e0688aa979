#pragma once

// Shared set-up for the perception tests: the shipped engine-assembly cell (UR5, Kinect V2 at
// 2.5 m looking down, 1 cm grid), an exact synthetic renderer, and helpers that drive a Monitor
// frame by frame at the camera's rate.

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "geometry/camera.hpp"
#include "geometry/grid.hpp"
#include "geometry/mask.hpp"
#include "geometry/robot_body.hpp"
#include "perception/monitor.hpp"
#include "tests/support/synthetic_scene.hpp"

namespace cellguard::perception {
inline void PrintTo(SafetyState s, std::ostream* os) { *os << toString(s); }
inline void PrintTo(Reason r, std::ostream* os) { *os << toString(r); }
}  // namespace cellguard::perception

namespace cellguard::test {

/// The shipped engine_assembly cell as a MonitorSetup.
perception::MonitorSetup engineSetup();

/// A pose of the UR5 reaching over the table at base angle `base` [rad].
geometry::JointVector reachPose(double base);

/// A flat "hand" box: footprint centred on (x, y), `size` wide, top at `top` above the table.
AlignedBox handBox(double x, double y, double size, double top, double bottom = 0.0);

class MonitorHarness {
 public:
  explicit MonitorHarness(perception::MonitorSetup setup = engineSetup(),
                          const Scene& static_scene = Scene{}, bool learn = false);

  /// Renders `dynamic` plus the robot at q (and carried object) at the next frame time, feeds the
  /// joint reading taken `skew` seconds before the frame, and processes it.
  perception::FrameResult step(const Scene& dynamic, const geometry::JointVector& q,
                               const std::string& carried = "", double skew = 0.0,
                               const std::function<void(perception::DepthFrame&)>& edit = {});
  /// Processes a ready frame (its index and timestamp are set here) with the robot at q.
  perception::FrameResult stepWith(perception::DepthFrame frame, const geometry::JointVector& q);
  /// One frame of the robot at q and nothing else, then a resume command: the monitor runs.
  void startRunning(const geometry::JointVector& q);
  /// A robot-frame (x, y) inside Z_d, seen by the camera, as far from Z_r as `inset` allows:
  /// the centre of the Z_d cell with the largest y (toward the operator).
  Eigen::Vector2d dangerSpot() const;
  /// Holds ENABLE+GO (two boxes) over `dynamic` for the debounce time plus a frame.
  perception::FrameResult pressEnableWith(const char* button, const Scene& dynamic,
                                          const geometry::JointVector& q);
  /// Boxes pressing the named button.
  AlignedBox onButton(const std::string& name) const;

  perception::Monitor& monitor() { return *monitor_; }
  const perception::Monitor& monitor() const { return *monitor_; }
  const perception::MonitorSetup& setup() const { return setup_; }
  const geometry::WorkspaceGrid& grid() const { return grid_; }
  const geometry::PinholeCamera& camera() const { return camera_; }
  const geometry::RobotModel& robot() const { return robot_; }
  const Renderer& renderer() const { return renderer_; }
  double time() const { return time_; }
  double period() const { return 1.0 / setup_.camera.rate_hz; }
  void skipTime(double dt) { time_ += dt; }
  std::uint64_t nextIndex() const { return index_; }

 private:
  perception::MonitorSetup setup_;
  geometry::WorkspaceGrid grid_;
  geometry::PinholeCamera camera_;
  geometry::RobotModel robot_;
  Renderer renderer_;
  std::unique_ptr<perception::Monitor> monitor_;
  std::uint64_t index_ = 0;
  double time_ = 10.0;
};

/// `c` renamed and moved to `eye`, looking at `target` (robot frame, m), image x level and
/// image y pointing downwards.
geometry::CameraConfig lookingAt(geometry::CameraConfig c, const std::string& name,
                                 const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

/// The engine cell learning its background from 10 frames (fast tests).
perception::MonitorSetup fastLearningSetup();

/// Pixels whose ray meets the table plane (z = 0) at an (x, y) for which `inside` holds.
std::vector<int> pixelsOverTable(const MonitorHarness& h,
                                 const std::function<bool(double, double)>& inside);
/// An edit that sets the listed pixels to "no depth".
std::function<void(perception::DepthFrame&)> noDepth(const std::vector<int>& pixels);
/// The robot-frame point a pixel's depth [mm] gives (p = origin + z * ray, as the Deprojector).
Eigen::Vector3d pointOf(const MonitorHarness& h, int pixel, std::uint16_t mm);
/// Cells whose centre lies in the axis-aligned rectangle [x0, x1] × [y0, y1] [m].
geometry::Mask cellsIn(const geometry::WorkspaceGrid& g, double x0, double x1, double y0,
                       double y1);

/// True when some event in `r` is a transition to `to` for `reason`.
bool hasTransition(const perception::FrameResult& r, perception::SafetyState to,
                   perception::Reason reason);
bool hasReason(const perception::FrameResult& r, perception::Reason reason);

}  // namespace cellguard::test
