#include "app/calibrate/wizard_projector.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "app/live/sim_source.hpp"
#include "app/sim/projector_light.hpp"
#include "app/ui/projector/projector_options.hpp"
#include "app/ui/projector/projector_renderer.hpp"
#include "app/ui/projector/projector_sink.hpp"
#include "calib/board_pose.hpp"
#include "calib/calib_error.hpp"
#include "calib/table_check.hpp"
#include "config/image_format.hpp"
#include "geometry/grid.hpp"
#include "geometry/zones.hpp"

namespace cellguard::app::calibrate {

namespace fs = std::filesystem;

std::unique_ptr<PatternScreen> makePatternScreen(const std::string& output, const std::string& size,
                                                 WizardFeed& feed, std::string& why) {
  auto* sim_source = dynamic_cast<live::SimSource*>(&feed.source());
  sim::ProjectorLight* sim = sim_source ? sim_source->projector() : nullptr;
  if (output.empty() && !sim) {
    why = "no projector (give --projector png:DIR or a display)";
    return nullptr;
  }
  calib::BoardSpec wh{1920, 1080, 1.0};
  if (sim) wh = {sim->config().intrinsics.width, sim->config().intrinsics.height, 1.0};
  if (!size.empty() && !calib::parseBoardSize(size, wh))
    throw std::invalid_argument("--projector-size takes WxH, e.g. 1920x1080, not '" + size + "'");
  if (sim &&
      (wh.cols != sim->config().intrinsics.width || wh.rows != sim->config().intrinsics.height)) {
    throw std::invalid_argument("--projector-size " + size + ": the simulated projector is " +
                                std::to_string(sim->config().intrinsics.width) + "x" +
                                std::to_string(sim->config().intrinsics.height));
  }
  std::unique_ptr<ui::projector::ProjectorOutput> out;
  if (!output.empty()) out = ui::projector::makeProjectorOutput(output, wh.cols, wh.rows);
  auto screen = std::make_unique<PatternScreen>(std::move(out), sim, wh.cols, wh.rows);
  screen->showBlack();
  return screen;
}

ProjectedCapture::ProjectedCapture(PatternScreen& screen, calib::ProjectorPattern pattern,
                                   calib::BoardSpec board, geometry::CameraConfig nominal_camera,
                                   double table_height, fs::path dir)
    : screen_(screen),
      pattern_(pattern),
      board_(board),
      camera_(std::move(nominal_camera)),
      table_height_(table_height),
      dir_(std::move(dir)) {
  pattern_.width = screen.width();
  pattern_.height = screen.height();
  fs::create_directories(dir_);
}

calib::ProjectorPattern ProjectedCapture::aimed(const std::vector<Eigen::Vector2d>& board) const {
  calib::ProjectorPattern p = pattern_;
  if (!guess_) return p;  // centred
  const calib::TargetPose pose =
      calib::solveTargetPose(calib::boardPoints(board_), board, camera_.intrinsics);
  const Eigen::Vector3d centre(0.5 * (board_.cols - 1) * board_.square,
                               0.5 * (board_.rows - 1) * board_.square, 0.0);
  const Eigen::Vector3d in_projector =
      guess_->T_robot_projector.inverse() * camera_.T_robot_camera * pose.T_camera_target * centre;
  if (in_projector.z() <= 0.0) return p;
  const Eigen::Vector2d at = calib::projectPoint(guess_->intrinsics, in_projector);
  const Eigen::Vector2d half = 0.5 * p.square_px * Eigen::Vector2d(p.cols - 1, p.rows - 1);
  // Keep the whole pattern, its outer squares and a square of white around it, in the image.
  const double edge = 2.0 * p.square_px;
  p.first_corner_px.x() = std::clamp(at.x() - half.x(), edge, p.width - edge - 2.0 * half.x());
  p.first_corner_px.y() = std::clamp(at.y() - half.y(), edge, p.height - edge - 2.0 * half.y());
  return p;
}

void ProjectedCapture::refineGuess() {
  if (placements_.size() < 3) return;
  calib::ProjectorOptions o;
  o.board = board_;
  o.pattern = pattern_;
  o.table_plane = Eigen::Vector4d(0, 0, 1, -table_height_);
  try {
    guess_ = calib::calibrateProjector(placements_, camera_.intrinsics, camera_.T_robot_camera, o);
  } catch (const std::exception&) {
    // Too alike to calibrate yet: keep the pattern where it was aimed so far.
  }
}

bool ProjectedCapture::grab(WizardFeed& feed, const cv::Mat& image, double& since,
                            std::vector<std::uint16_t>& amplitude) {
  screen_.show(image);
  perception::DepthFrame frame;
  for (;;) {
    const live::SourceStatus st = feed.next(frame);
    if (st == live::SourceStatus::kEnd) return false;
    if (st != live::SourceStatus::kFrame || frame.timestamp < since + settle) continue;
    amplitude = feed.amplitude();
    since = frame.timestamp;
    return true;
  }
}

bool ProjectedCapture::capture(WizardFeed& feed, const CapturedView& view,
                               const std::vector<std::uint16_t>& dark, double time,
                               std::string& status) {
  const calib::ProjectorPattern pattern = aimed(view.corners);
  const cv::Mat image = calib::drawPattern(pattern);
  std::vector<std::uint16_t> shown, inverse;
  double since = time;
  const bool ok = grab(feed, image, since, shown) && grab(feed, 255 - image, since, inverse);
  screen_.showBlack();
  if (!ok) return false;
  const perception::RobotState& now = feed.joints();
  if (view.joints.valid && now.valid) {
    for (size_t j = 0; j < now.q.size(); ++j) {
      if (std::abs(now.q[j] - view.joints.q[j]) > still_rad) {
        status = "projector: the robot moved while the pattern was shown; not used";
        return true;
      }
    }
  }
  const cv::Mat picture = projectedPicture(dark, shown, inverse, view.image.cols, view.image.rows);
  const calib::Detection d = calib::detectChessboard(picture, {pattern.cols, pattern.rows, 1.0});
  if (!d.found) {
    status = "projector: pattern not found (" + d.reason + ")";
    return true;
  }
  if (!patternOnPrint(view.corners, board_, d.corners)) {
    status = "projector: pattern not wholly on the printed board; not used";
    return true;
  }
  ++saved_;
  const std::string k = std::to_string(saved_);
  std::ofstream txt(dir_ / ("pattern_" + k + ".txt"));
  txt.precision(10);
  txt << pattern.first_corner_px.x() << " " << pattern.first_corner_px.y() << "\n";
  if (!txt || !cv::imwrite((dir_ / ("board_" + k + ".png")).string(), view.image) ||
      !cv::imwrite((dir_ / ("pattern_" + k + ".png")).string(), picture)) {
    throw calib::CalibrationError(dir_.string() + ": cannot write the projector views");
  }
  placements_.push_back(
      {"placement " + k, view.corners, d.corners, calib::patternCorners(pattern)});
  refineGuess();
  char buf[96];
  const Eigen::Vector2d first = placements_.back().projector_pixels.front();
  std::snprintf(buf, sizeof buf, "projector: placement %d, first corner at (%.1f, %.1f) px", saved_,
                first.x(), first.y());
  status = buf;
  return true;
}

Eigen::Vector4d measuredTablePlane(const fs::path& depth_png, const geometry::CameraConfig& camera,
                                   double table_height) {
  cv::Mat depth;
  // The wizard wrote it, but the session folder is the user's: only a PNG reaches OpenCV, and
  // OpenCV's own exceptions become the wizard's error.
  try {
    if (config::imageFormat(depth_png) == "png")
      depth = cv::imread(depth_png.string(), cv::IMREAD_ANYDEPTH);
  } catch (const cv::Exception&) {
    depth.release();
  }
  const auto& k = camera.intrinsics;
  if (depth.empty() || depth.type() != CV_16UC1 || depth.cols != k.width || depth.rows != k.height)
    throw calib::CalibrationError(depth_png.string() + ": not a 16-bit depth image of the camera");
  std::vector<std::uint16_t> mm(depth.begin<std::uint16_t>(), depth.end<std::uint16_t>());
  calib::TableCheckOptions o;
  o.table_height = table_height;
  const calib::TableCheckResult t = calib::checkTable(mm, camera, o);
  if (t.inliers < o.min_inliers)
    throw calib::CalibrationError(depth_png.string() + ": no table plane (" + t.summary + ")");
  return t.plane;
}

std::vector<Eigen::Vector2d> dangerBorder(const config::CellConfig& cell,
                                          const geometry::JointVector& q) {
  const geometry::WorkspaceGrid grid(cell.workspace.grid);
  const geometry::RobotModel robot(cell.robot);
  const geometry::Zones z = geometry::computeZones(grid, robot.bodyAt(q), cell.zones);
  const auto inside = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= z.danger.width() || y >= z.danger.height()) return false;
    return z.danger.get(x, y) || z.robot.get(x, y);
  };
  std::vector<Eigen::Vector2d> border;
  for (int y = 0; y < z.danger.height(); ++y) {
    for (int x = 0; x < z.danger.width(); ++x) {
      if (inside(x, y) &&
          (!inside(x - 1, y) || !inside(x + 1, y) || !inside(x, y - 1) || !inside(x, y + 1)))
        border.push_back(grid.center({x, y}));
    }
  }
  return border;
}

BorderError borderError(const calib::ProjectorResult& calibrated,
                        const geometry::CameraConfig& truth, double table_height,
                        const std::vector<Eigen::Vector2d>& points) {
  BorderError e;
  const Eigen::Isometry3d T_pr = truth.T_robot_camera.inverse();
  const auto& k = truth.intrinsics;
  double sum = 0.0;
  for (const auto& xy : points) {
    const Eigen::Vector3d q = T_pr * Eigen::Vector3d(xy.x(), xy.y(), table_height);
    const Eigen::Vector2d want(k.fx * q.x() / q.z() + k.cx, k.fy * q.y() / q.z() + k.cy);
    const double d = (calib::tableToProjector(calibrated.H_projector_table, xy) - want).norm();
    e.max_px = std::max(e.max_px, d);
    sum += d * d;
  }
  if (!points.empty()) e.rms_px = std::sqrt(sum / static_cast<double>(points.size()));
  return e;
}

cv::Mat projectorCheckImage(const calib::ProjectorResult& calibration,
                            const config::CellConfig& cell, const geometry::JointVector& q) {
  const geometry::WorkspaceGrid grid(cell.workspace.grid);
  const geometry::RobotModel robot(cell.robot);
  const geometry::Zones z = geometry::computeZones(grid, robot.bodyAt(q), cell.zones);
  ui::UiFrame f;
  f.grid = cell.workspace.grid;
  f.table_height = cell.workspace.table_height;
  f.danger = z.danger.data();
  f.robot = z.robot.data();
  f.changes.assign(f.danger.size(), 0);
  f.hidden.assign(f.danger.size(), 0);
  f.heights.assign(f.danger.size(), static_cast<float>(cell.workspace.table_height));
  f.state = perception::SafetyState::kHalt;
  f.reasons = {"calibration check"};
  return ui::projector::ProjectorRenderer(calibration).render(f);
}

}  // namespace cellguard::app::calibrate
