#include "app/calibrate/source_wizard.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "app/calibrate/board_capture.hpp"
#include "app/calibrate/capture_preview.hpp"
#include "app/calibrate/wizard_feed.hpp"
#include "app/calibrate/wizard_projector.hpp"
#include "app/calibrate/wizard_session.hpp"
#include "app/live/factory.hpp"
#include "app/ui/projector/projector_calibration.hpp"
#include "calib/calib_error.hpp"
#include "config/cell_config.hpp"
#include "config/extrinsics_file.hpp"
#include "config/robot_poses.hpp"
#include "config/scenario.hpp"
#include "geometry/robot_body.hpp"

namespace cellguard::app::calibrate {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

// Runs `step` unless `done` exists.
template <class Step>
void stepOnce(Session& s, int n, const std::string& title, const fs::path& done, Step&& step) {
  if (fs::exists(done)) {
    s.out << "Step " << n << "/5 (" << title << ") already done: " << done.string()
          << " (delete it to redo)\n";
    return;
  }
  s.out << "Step " << n << "/5: " << title << "\n";
  step();
}

// The projector's half of the capture when there is a projector (the screen it shows on).
std::optional<ProjectedCapture> startProjector(Session& s) {
  std::string why;
  s.screen = makePatternScreen(s.o.projector, s.projector_size, *s.feed, why);
  if (!s.screen) {
    s.out << "Projector: " << why << "; its step is skipped.\n";
    return std::nullopt;
  }
  calib::BoardSpec corners;
  if (!calib::parseBoardSize(s.o.pattern, corners))
    throw calib::CalibrationError("--pattern takes COLSxROWS, e.g. 5x4, not '" + s.o.pattern + "'");
  calib::ProjectorPattern pattern;
  pattern.cols = corners.cols;
  pattern.rows = corners.rows;
  pattern.square_px = s.o.pattern_square;
  s.out << "The projector shows a " << s.o.pattern << " pattern (" << s.o.pattern_square
        << " px squares) on the board after each view: first in the middle of its image (bring "
           "the board under it, tipped different ways, for the first three), then aimed at "
           "the board wherever it is.\n";
  return std::optional<ProjectedCapture>(std::in_place, *s.screen, pattern,
                                         calib::chessboardSpec(s.board), s.cam(),
                                         s.cell.workspace.table_height, s.o.out / "projector");
}

// Step 1: views of the board captured by themselves, and after each the projector's pattern on
// it when there is a projector.
void capture(Session& s) {
  s.out << "The robot holds the board under the camera (eye-to-hand). Move it through 15-30 "
           "poses over the whole image, tipped up to about 35 degrees, and hold each still for "
           "a second: views are captured by themselves.\n";
  const std::string go = ask(s, "start capturing (robot program ready, board on the tool)", "yes");
  if (!go.empty() && (go[0] == 'n' || go[0] == 'q'))
    throw calib::CalibrationError("wizard: stopped before the capture; run it again to start");
  std::string preview_spec = s.o.preview;
  if (preview_spec.empty() && !s.o.automatic && std::getenv("DISPLAY")) preview_spec = "window";
  std::optional<CapturePreview> preview;
  if (!preview_spec.empty() && preview_spec != "none") preview.emplace(preview_spec);
  const auto& k = s.cam().intrinsics;
  s.feed = std::make_unique<WizardFeed>(s.o.source, s.o.robots, s.cell, s.camera);
  WizardFeed& feed = *s.feed;
  std::optional<ProjectedCapture> projected = startProjector(s);
  CaptureOptions co;
  co.board = calib::chessboardSpec(s.board);
  co.max_views = s.o.max_views;
  BoardCapture capture(co);
  const geometry::RobotModel robot(s.cell.robot);
  const fs::path views = s.o.out / "intrinsics";
  fs::create_directories(views);
  std::vector<config::RobotPose> poses;
  perception::DepthFrame frame, last_frame;
  perception::RobotState last_frame_joints;
  double first = -1.0, last_status = -1e9;
  for (bool more = true; more;) {
    const live::SourceStatus st = feed.next(frame);
    if (st == live::SourceStatus::kEnd) break;
    if (st != live::SourceStatus::kFrame) continue;
    if (first < 0.0) first = frame.timestamp;
    if (feed.amplitude().empty())
      throw calib::CalibrationError("wizard: " + feed.amplitudeProblem());
    const cv::Mat picture = amplitudePicture(feed.amplitude(), k.width, k.height);
    std::string status;
    if (const auto v = capture.offer(picture, frame.timestamp, feed.joints(), status)) {
      char name[32];
      std::snprintf(name, sizeof name, "view_%02zu.png", capture.views().size());
      cv::imwrite((views / name).string(), v->image);
      if (!v->joints.valid) {
        throw calib::CalibrationError("wizard: no joint reading from the robot at " +
                                      std::string(name) + " (give --robot ur:HOST)");
      }
      config::RobotPose p;
      p.image = fs::path("intrinsics") / name;
      geometry::JointVector q;
      std::copy(v->joints.q.begin(), v->joints.q.end(), q.begin());
      p.T_robot_gripper = robot.tool(q);
      poses.push_back(p);
      s.out << "  " << status << " at " << std::fixed << std::setprecision(1)
            << frame.timestamp - first << " s\n";
      if (projected) {
        more = projected->capture(feed, *v, std::vector<std::uint16_t>(feed.amplitude()),
                                  frame.timestamp, status);
        s.out << "  " << status << "\n";
      }
    } else if (frame.timestamp - last_status >= 5.0) {
      last_status = frame.timestamp;
      s.out << "  " << std::fixed << std::setprecision(1) << frame.timestamp - first << " s, "
            << capture.views().size() << " views: " << status << "\n";
    }
    if (preview)
      preview->show(frame.timestamp, picture, capture, status,
                    projected ? projected->placements() : 0);
    last_frame = frame;
    last_frame_joints = feed.joints();
    if (capture.full()) break;
    if (s.o.capture_seconds > 0.0 && frame.timestamp - first >= s.o.capture_seconds) break;
  }
  if (poses.size() < 3) {
    throw calib::CalibrationError("wizard: only " + std::to_string(poses.size()) +
                                  " views captured; need at least 3 (is the board in view?)");
  }
  // The last frame, for the check: the table and the robot where its joints put it.
  cv::Mat depth(last_frame.height, last_frame.width, CV_16UC1, last_frame.depth_mm.data());
  cv::imwrite((s.o.out / "check_depth.png").string(), depth);
  std::ofstream(s.o.out / "check_joints.txt") << [&] {
    std::ostringstream j;
    j.precision(9);
    for (double q : last_frame_joints.q) j << q << " ";
    return j.str();
  }() << "\n";
  config::saveRobotPoses(s.o.out / "poses.yaml", poses);
  s.out << "captured " << poses.size() << " views in " << views.string();
  if (projected) s.out << " and " << projected->placements() << " projector placements";
  s.out << "\n";
  s.report["capture"] = {{"views", poses.size()},
                         {"projector_placements", projected ? projected->placements() : 0}};
}

std::vector<double> readJoints(const fs::path& file) {
  std::ifstream in(file);
  std::vector<double> q;
  double v = 0.0;
  while (in >> v) q.push_back(v);
  if (q.size() != 6) throw calib::CalibrationError(file.string() + ": expected 6 joint values");
  return q;
}

bool check(Session& s) {
  calib::CheckStep c;
  c.camera = (s.o.out / "camera.yaml").string();
  c.extrinsics = (s.o.out / "extrinsics.yaml").string();
  c.depth = (s.o.out / "check_depth.png").string();
  c.cell = s.o.cell.string();
  c.camera_name = s.cam().name;
  c.joints = readJoints(s.o.out / "check_joints.txt");
  c.table.table_height = s.cell.workspace.table_height;
  std::ostringstream log;
  const bool pass = calib::runCheckStep(c, log);
  s.out << log.str();
  if (pass) std::ofstream(s.o.out / "check.txt") << log.str();
  s.report["check"] = {{"passed", pass}};
  return pass;
}

geometry::JointVector checkJoints(Session& s) {
  const std::vector<double> q = readJoints(s.o.out / "check_joints.txt");
  geometry::JointVector v;
  std::copy(q.begin(), q.end(), v.begin());
  return v;
}

geometry::CameraConfig calibratedCamera(Session& s) {
  geometry::CameraConfig c = s.cam();
  c.intrinsics = calib::loadIntrinsics(s.o.out / "camera.yaml");
  c.T_robot_camera = config::loadExtrinsics(s.o.out / "extrinsics.yaml");
  return c;
}

// The check image on the projector for the person to look at; with the source still running,
// the camera's view of it too (check_projected.png).
void showCheck(Session& s, const cv::Mat& check) {
  s.screen->show(check);
  perception::DepthFrame frame;
  for (int tries = 0; s.feed && tries < 30; ++tries) {
    const live::SourceStatus st = s.feed->next(frame);
    if (st == live::SourceStatus::kEnd) break;
    if (st != live::SourceStatus::kFrame || s.feed->amplitude().empty()) continue;
    const auto& k = s.cam().intrinsics;
    cv::imwrite((s.o.out / "check_projected.png").string(),
                amplitudePicture(s.feed->amplitude(), k.width, k.height));
    s.out << "  wrote check_projected.png: the camera's view of it\n";
    break;
  }
  ask(s, "the projector shows the danger zone's border: look that it lies where you expect; Enter",
      "ok");
  s.screen->showBlack();
}

// Step 4: the projector as an inverse camera from the placements step 1 saved, the table plane
// from the depth camera; then the zone border as the operator UI will draw it, for a person to
// look at (check_projector.png, also shown on the projector).
void projector(Session& s) {
  const fs::path dir = s.o.out / "projector";
  int placements = 0;
  while (fs::exists(dir / ("board_" + std::to_string(placements + 1) + ".png"))) ++placements;
  if (placements < 3) {
    s.out << "  skipped: " << placements
          << " placements with the pattern on the board (need 3, tipped different ways)\n";
    s.report["projector"] = {{"skipped", true}, {"placements", placements}};
    return;
  }
  calib::ProjectorStep a;
  a.camera = (s.o.out / "camera.yaml").string();
  a.extrinsics = (s.o.out / "extrinsics.yaml").string();
  a.views = dir.string();
  a.out = (s.o.out / "projector.yaml").string();
  a.board = s.board;
  a.pattern = s.o.pattern;
  a.pattern_square = s.o.pattern_square;
  a.size = s.projector_size;
  a.table_plane = measuredTablePlane(s.o.out / "check_depth.png", calibratedCamera(s),
                                     s.cell.workspace.table_height);
  calib::runProjectorStep(a, s.out);
  const calib::ProjectorResult r = ui::projector::loadProjectorCalibration(a.out);
  const cv::Mat check = projectorCheckImage(r, s.cell, checkJoints(s));
  cv::imwrite((s.o.out / "check_projector.png").string(), check);
  s.out << "  wrote check_projector.png: the danger zone's border as the projector will draw it "
           "for the robot where it stands now\n";
  if (s.screen) showCheck(s, check);
  s.report["projector"] = {{"placements", placements}, {"rms_px", r.rms_px},
                           {"fx", r.intrinsics.fx},    {"fy", r.intrinsics.fy},
                           {"cx", r.intrinsics.cx},    {"cy", r.intrinsics.cy}};
}

void truth(Session& s) {
  if (!s.scenario || !s.scenario->calibration.present) return;
  const geometry::CameraConfig t = config::trueCamera(*s.scenario);
  const geometry::Intrinsics k = calib::loadIntrinsics(s.o.out / "camera.yaml");
  const Eigen::Isometry3d T = config::loadExtrinsics(s.o.out / "extrinsics.yaml");
  const double rot = Eigen::AngleAxisd(t.T_robot_camera.linear().transpose() * T.linear()).angle();
  s.report["truth"] = {
      {"fx_error_rel", std::abs(k.fx - t.intrinsics.fx) / t.intrinsics.fx},
      {"fy_error_rel", std::abs(k.fy - t.intrinsics.fy) / t.intrinsics.fy},
      {"cx_error_px", std::abs(k.cx - t.intrinsics.cx)},
      {"cy_error_px", std::abs(k.cy - t.intrinsics.cy)},
      {"camera_position_error_m", (T.translation() - t.T_robot_camera.translation()).norm()},
      {"camera_rotation_error_deg", rot * 180.0 / kPi},
      {"projector_border_error_px", nullptr},
  };
  if (s.scenario->calibration.projector.present && fs::exists(s.o.out / "projector.yaml")) {
    const calib::ProjectorResult r =
        ui::projector::loadProjectorCalibration(s.o.out / "projector.yaml");
    const BorderError e =
        borderError(r, config::trueProjector(*s.scenario), s.cell.workspace.table_height,
                    dangerBorder(s.cell, checkJoints(s)));
    s.report["truth"]["projector_border_error_px"] = e.max_px;
    s.report["truth"]["projector_border_rms_px"] = e.rms_px;
  }
}

}  // namespace

bool runSourceWizard(const SourceWizardOptions& o, std::istream& in, std::ostream& out) {
  Session s{o,  in, out, config::loadCellConfig(o.cell), 0, simScenario(o.source), {}, {},
            {}, {}, {}};
  s.camera = chooseCamera(s);
  s.projector_size = projectorSize(s);
  resumeReport(s);
  fs::create_directories(o.out);
  out << "Calibration of " << s.cam().name << " (" << o.cell.string() << ") from " << o.source
      << " in " << o.out.string() << (o.automatic ? " (--auto)" : "") << "\n";
  s.board = chooseBoard(s);
  s.report["board"] = {{"size", s.board.size}, {"square_m", s.board.square}};
  stepOnce(s, 1, "capture views", o.out / "poses.yaml", [&] { capture(s); });
  stepOnce(s, 2, "camera intrinsics", o.out / "camera.yaml", [&] {
    calib::IntrinsicsStep a;
    a.images = (o.out / "intrinsics").string();
    a.out = (o.out / "camera.yaml").string();
    a.board = s.board;
    a.camera_name = s.cam().name;
    calib::runIntrinsicsStep(a, out);
  });
  stepOnce(s, 3, "camera in the robot frame", o.out / "extrinsics.yaml", [&] {
    calib::ExtrinsicsStep a;
    a.camera = (o.out / "camera.yaml").string();
    a.poses = (o.out / "poses.yaml").string();
    a.board = s.board;
    a.out = (o.out / "extrinsics.yaml").string();
    // The robot's poses tie the views together: the intrinsics come out better refined with the
    // hand-eye transforms than from the views alone (kept as camera_views.yaml).
    fs::copy_file(o.out / "camera.yaml", o.out / "camera_views.yaml",
                  fs::copy_options::overwrite_existing);
    a.refine_intrinsics = (o.out / "camera.yaml").string();
    a.camera_name = s.cam().name;
    calib::runExtrinsicsStep(a, out);
  });
  stepOnce(s, 4, "projector", o.out / "projector.yaml", [&] { projector(s); });
  bool pass = true;
  stepOnce(s, 5, "check on a depth frame", o.out / "check.txt", [&] { pass = check(s); });
  s.screen.reset();
  if (s.feed) s.feed->close();
  std::ofstream(o.out / "cell.yaml") << config::calibratedCellYaml(
      s.cell, static_cast<size_t>(s.camera), "camera.yaml", "extrinsics.yaml");
  config::loadCellConfig(o.out / "cell.yaml");  // what `cellguard config` will read
  truth(s);
  s.report["passed"] = pass;
  std::ofstream(o.out / "report.json") << s.report.dump(2) << "\n";
  out << "wrote " << (o.out / "cell.yaml").string() << " and " << (o.out / "report.json").string()
      << "\n"
      << (pass ? "Calibration complete.\n"
               : "Check failed: redo step 3 (delete extrinsics.yaml).\n");
  return pass;
}

}  // namespace cellguard::app::calibrate
