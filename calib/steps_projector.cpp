#include <fstream>
#include <ostream>

#include "calib/projector.hpp"
#include "calib/steps.hpp"
#include "calib/steps_io.hpp"
#include "config/camera_file.hpp"
#include "config/extrinsics_file.hpp"

namespace cellguard::calib {
namespace {

namespace fs = std::filesystem;

ProjectorPattern pattern(const ProjectorStep& s) {
  ProjectorPattern p;
  BoardSpec corners, size;
  if (!parseBoardSize(s.pattern, corners) || !parseBoardSize(s.size, size))
    throw CalibrationError("--pattern and --projector-size take WxH, e.g. 9x6, 1920x1080");
  p.cols = corners.cols;
  p.rows = corners.rows;
  p.width = size.cols;
  p.height = size.rows;
  p.square_px = s.pattern_square;
  return p;
}

// board_<i>.png / pattern_<i>.png for i = 1, 2, ... until the first missing board image.
std::vector<ProjectorView> projectorViews(const fs::path& dir, const ProjectorOptions& o) {
  std::vector<ProjectorView> views;
  for (int i = 1; fs::exists(dir / ("board_" + std::to_string(i) + ".png")); ++i) {
    const fs::path b = dir / ("board_" + std::to_string(i) + ".png");
    const fs::path p = dir / ("pattern_" + std::to_string(i) + ".png");
    const Detection db = detectChessboard(detail::readImage(b), o.board);
    const Detection dp =
        detectChessboard(detail::readImage(p), {o.pattern.cols, o.pattern.rows, 1.0});
    if (!db.found) throw CalibrationError(b.string() + ": " + db.reason);
    if (!dp.found) throw CalibrationError(p.string() + ": " + dp.reason);
    ProjectorView v{b.filename().string(), db.corners, dp.corners, {}};
    // pattern_<i>.txt: the projector pixel of the first inner corner when the pattern was shown
    // somewhere else than in the middle (aimed at the board by the wizard).
    const fs::path t = dir / ("pattern_" + std::to_string(i) + ".txt");
    if (fs::exists(t)) {
      ProjectorPattern at = o.pattern;
      std::ifstream in(t);
      if (!(in >> at.first_corner_px.x() >> at.first_corner_px.y()))
        throw CalibrationError(t.string() + ": expected the first corner's projector pixel X Y");
      v.projector_pixels = patternCorners(at);
    }
    views.push_back(v);
  }
  return views;
}

}  // namespace

void runProjectorStep(const ProjectorStep& s, std::ostream& log) {
  ProjectorOptions o;
  o.pattern = pattern(s);
  if (!s.write_pattern.empty()) {
    if (!cv::imwrite(s.write_pattern, drawPattern(o.pattern)))
      throw CalibrationError(s.write_pattern + ": cannot write the pattern image");
    log << "wrote " << s.write_pattern << ": show it full screen on the projector\n";
    if (s.views.empty()) return;
  }
  if (s.camera.empty() || s.extrinsics.empty() || s.views.empty() || s.out.empty())
    throw CalibrationError("need --camera, --extrinsics, --views and --out");
  o.board = chessboardSpec(s.board);
  o.table_plane = s.table_plane;
  const std::vector<ProjectorView> views = projectorViews(s.views, o);
  // The pose is in the robot frame through this camera's extrinsics: the pose file names it.
  const config::ExtrinsicsFile camera_pose = config::loadExtrinsicsFile(s.extrinsics);
  const ProjectorResult r =
      calibrateProjector(views, loadIntrinsics(s.camera), camera_pose.transform, o);
  const auto& k = r.intrinsics;
  log << detail::format(
      "projector fx %.2f fy %.2f cx %.2f cy %.2f, RMS %.3f px over %zu "
      "placements\n",
      k.fx, k.fy, k.cx, k.cy, r.rms_px, views.size());
  const fs::path out = s.out;
  config::saveCameraOpenCv(out, k);
  config::saveExtrinsics(sibling(out, "_pose.yaml"), r.T_robot_projector,
                         {"inverse camera calibration", static_cast<int>(views.size()), r.rms_px,
                          -1, -1, camera_pose.metadata.camera},
                         "T_robot_projector", r.H_projector_table, r.table_plane);
  log << "wrote " << out.string() << " (intrinsics) and " << sibling(out, "_pose.yaml").string()
      << " (T_robot_projector, H_projector_table)\n";
}

}  // namespace cellguard::calib
