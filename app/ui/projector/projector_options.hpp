#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "app/ui/ui_frame.hpp"
#include "config/cell_config.hpp"

namespace cellguard::ui::projector {

/// The command-line options of the projected table UI (`cellguard monitor` and `process`).
struct ProjectorArgs {
  std::string output;                 ///< --projector: png:DIR, a monitor index or name, or window
  std::string calibration;            ///< --projector-calibration: the projector.yaml to use
  double rate_hz = 10.0;              ///< --projector-rate [Hz]
  std::vector<double> status_at;      ///< --projector-status X,Y[,Z] [m]
  std::vector<double> operator_side;  ///< --projector-operator DX,DY
};

/// Adds --projector, --projector-calibration, --projector-rate, --projector-status and
/// --projector-operator to `cmd`. `offline`: the command processes a recording (png:DIR then
/// renders every frame, not at a rate).
void addProjectorOptions(CLI::App& cmd, ProjectorArgs& args, bool offline);

class ProjectorOutput;

/// The output `--projector OUTPUT` names: png:DIR (created; throws std::runtime_error when it
/// cannot be) or a full-screen window of width × height on a monitor (an index, a name or
/// "window"; opened by its first user; std::invalid_argument without GLFW in this build).
std::unique_ptr<ProjectorOutput> makeProjectorOutput(const std::string& output, int width,
                                                     int height);

/// The AR view's registration markers [m, robot frame] for this run (ui::registrationMarkers):
/// under the projector's image corners when --projector-calibration is given (with or without
/// --projector), else around the robot base. The projector sink draws exactly these; pass them
/// to the web dashboard. Throws like makeProjectorSink for a bad calibration, and
/// std::invalid_argument when the projector lights too little of the grid.
std::vector<Eigen::Vector3d> registrationMarkersFor(const ProjectorArgs& args,
                                                    const config::CellConfig& cell);

/// The sink the options ask for, or null without --projector. It draws the registration
/// markers of registrationMarkersFor(args, cell). `every_frame` for offline runs
/// (png:DIR renders every snapshot). Throws config::ConfigError for a missing or bad
/// calibration (naming the file and key, or saying that --projector-calibration is needed),
/// std::invalid_argument for a bad option value.
std::unique_ptr<UiSink> makeProjectorSink(const ProjectorArgs& args, const config::CellConfig& cell,
                                          bool every_frame);

}  // namespace cellguard::ui::projector
