#include "app/ui/projector/projector_options.hpp"

#include <iostream>

#include "app/ui/projector/projector_calibration.hpp"
#include "app/ui/projector/projector_sink.hpp"
#include "app/ui/projector/window_output.hpp"
#include "config/config_error.hpp"

namespace cellguard::ui::projector {

void addProjectorOptions(CLI::App& cmd, ProjectorArgs& a, bool offline) {
  std::string png = offline ? "png:DIR writes DIR/NNNNNN.png for every frame"
                            : "png:DIR writes DIR/NNNNNN.png (NNNNNN: the frame) at "
                              "--projector-rate";
  std::string window = haveWindowOutput()
                           ? "; a monitor index (0 = primary) or name (e.g. HDMI-1) of $DISPLAY "
                             "opens a full-screen window there; `window` an ordinary window"
                           : " (this build has no GLFW: no projector window)";
  cmd.add_option("--projector", a.output,
                 "draw the projected table UI (docs/operator-ui.md): " + png + window);
  cmd.add_option("--projector-calibration", a.calibration,
                 "projector intrinsics written by `cellguard calibrate projector --out FILE`; "
                 "its FILE-stem_pose.yaml beside it holds T_robot_projector and "
                 "H_projector_table (required with --projector)");
  cmd.add_option("--projector-rate", a.rate_hz, "projector render rate [Hz]")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 240.0));
  cmd.add_option("--projector-status", a.status_at,
                 "centre of the status strip: X,Y [m, robot frame] on the table, or X,Y,Z with Z "
                 "its height above the table (default 0,1.30)")
      ->delimiter(',')
      ->expected(2, 3);
  cmd.add_option("--projector-operator", a.operator_side,
                 "DX,DY: the direction from the table towards the operator; texts read upright "
                 "from there (default 0,1)")
      ->delimiter(',')
      ->expected(2);
}

std::unique_ptr<ProjectorOutput> makeProjectorOutput(const std::string& output, int width,
                                                     int height) {
  if (output.rfind("png:", 0) == 0) {
    if (output.size() <= 4) throw std::invalid_argument("--projector png:DIR needs a folder");
    auto png = std::make_unique<PngOutput>(output.substr(4));
    png->open();  // a folder that cannot be made stops the command here, naming it
    return png;
  }
  if (!haveWindowOutput())
    throw std::invalid_argument("--projector " + output +
                                ": this cellguard was built without GLFW (Debian "
                                "libglfw3-dev), so it has no projector window; use png:DIR");
  return makeWindowOutput(output, width, height);
}

namespace {

std::vector<Eigen::Vector3d> markersOf(const calib::ProjectorResult* calibration,
                                       const config::CellConfig& cell) {
  const ProjectorImage image = calibration ? projectorImage(*calibration) : ProjectorImage{};
  return registrationMarkers(cell.workspace.grid, cell.workspace.table_height,
                             calibration ? &image : nullptr);
}

}  // namespace

std::vector<Eigen::Vector3d> registrationMarkersFor(const ProjectorArgs& a,
                                                    const config::CellConfig& cell) {
  if (a.calibration.empty()) return markersOf(nullptr, cell);
  const calib::ProjectorResult calibration = loadProjectorCalibration(a.calibration, &cell);
  return markersOf(&calibration, cell);
}

std::unique_ptr<UiSink> makeProjectorSink(const ProjectorArgs& a, const config::CellConfig& cell,
                                          bool every_frame) {
  if (a.output.empty()) return nullptr;
  if (a.calibration.empty())
    throw config::ConfigError(cell.source.string(), "projector calibration",
                              "--projector needs --projector-calibration FILE (the cell config "
                              "names no projector calibration); `cellguard calibrate projector "
                              "--out FILE` makes one");
  const calib::ProjectorResult calibration = loadProjectorCalibration(a.calibration, &cell);
  RenderOptions render;
  render.markers = markersOf(&calibration, cell);
  if (a.status_at.size() >= 2) render.status_at = {a.status_at[0], a.status_at[1]};
  if (a.status_at.size() == 3) render.status_height = a.status_at[2];
  if (a.operator_side.size() == 2) render.operator_side = {a.operator_side[0], a.operator_side[1]};
  SinkOptions options;
  options.name = "projector:" + a.output;
  options.rate_hz = a.rate_hz;
  std::unique_ptr<ProjectorOutput> output =
      makeProjectorOutput(a.output, calibration.intrinsics.width, calibration.intrinsics.height);
  if (a.output.rfind("png:", 0) == 0) options.every_frame = every_frame;
  std::cerr << "projector: " << a.output << " at " << calibration.intrinsics.width << "x"
            << calibration.intrinsics.height << " from " << a.calibration
            << (options.every_frame ? ", every frame" : "") << "\n";
  return std::make_unique<ProjectorSink>(calibration, render, std::move(output), options);
}

}  // namespace cellguard::ui::projector
