#include <cstdlib>

#include "app/calibrate/calibrate_commands.hpp"
#include "app/calibrate/live_capture.hpp"
#include "app/calibrate/source_wizard.hpp"
#include "app/live/factory.hpp"
#include "calib/wizard.hpp"

namespace cellguard::app::calibrate {

namespace {

struct WizardArgs {
  calib::WizardOptions files;  // without --source: the walk through folders of images
  std::string live;
  SourceWizardOptions source;
  std::string cell;
};

void runFiles(WizardArgs& a) {
  const char* display = std::getenv("DISPLAY");
  if (!a.live.empty() && (display == nullptr || *display == '\0'))
    std::cout << "--live ignored: no display (DISPLAY is not set); using plain files\n";
  else if (!a.live.empty())
    a.files.live = liveCapture(a.live);
  if (!calib::runWizard(a.files, std::cin, std::cout)) throw CLI::RuntimeError(1);
}

}  // namespace

void addWizardCommand(CLI::App* parent) {
  auto a = std::make_shared<WizardArgs>();
  CLI::App* cmd = parent->add_subcommand(
      "wizard",
      "Calibrate a cell's camera in one guided session. With CELL and --source: views of the "
      "board the robot holds are captured from the source's IR images by themselves, each with "
      "the robot's pose from its joints (the source's, or --robot's), then intrinsics, "
      "camera-to-robot pose, the projector (when there is one: --projector, or the simulated "
      "cell's) and a check follow, and DIR gets the calibration files, cell.yaml "
      "(the cell using them) and report.json; run it again to resume. Without --source: the "
      "terminal walk through folders of image files (--session, --live DEVICE).");
  cmd->add_option("CELL", a->cell, "cell config whose camera is calibrated (with --source)");
  cmd->add_option("--camera", a->source.camera,
                  "which of the cell's cameras to calibrate, by name (with --source; default: the "
                  "first). A sim: or replay: source delivers it among the cell's cameras; a "
                  "device source (openni2, ros1, ros2) must be that camera");
  cmd->add_option("--source", a->source.source,
                  "where frames come from: " + live::sourceForms() +
                      " (a sim: calibration scenario, e.g. sim:datasets/scenarios/"
                      "calibration.yaml@max)");
  cmd->add_option("--robot", a->source.robots,
                  "robot link that reads the joints (e.g. ur:HOST); default: the source's joints");
  cmd->add_option("--out", a->source.out, "session folder (with --source)");
  cmd->add_flag("--auto", a->source.automatic, "take every default, ask nothing");
  auto* board = cmd->add_option("--board", a->source.board.size,
                                "chessboard inner corners COLSxROWS (with --source; default: "
                                "a sim scenario's board, else 9x6)");
  auto* square = cmd->add_option("--square", a->source.board.square, "square side [m]");
  cmd->add_option("--capture-seconds", a->source.capture_seconds,
                  "stop capturing after this much source time [s]; default: when the source "
                  "ends or --max-views are taken");
  cmd->add_option("--max-views", a->source.max_views, "views to capture at most")
      ->capture_default_str()
      ->check(CLI::Range(3, 200));
  cmd->add_option("--projector", a->source.projector,
                  "where to show the projector's pattern: png:DIR, a monitor index or name (a "
                  "full-screen window), or window; a sim: calibration scenario's projector is "
                  "lit by itself");
  cmd->add_option("--projector-size", a->source.projector_size,
                  "projector resolution WxH; default: the simulated projector's, else 1920x1080");
  cmd->add_option("--pattern", a->source.pattern, "inner corners of the projected chessboard")
      ->capture_default_str();
  cmd->add_option("--pattern-square", a->source.pattern_square, "its squares [projector px]")
      ->capture_default_str()
      ->check(CLI::Range(8.0, 400.0));
  cmd->add_option("--preview", a->source.preview,
                  "show what the camera sees while capturing: window (on $DISPLAY), png:DIR or "
                  "none; default: a window when there is a display and no --auto");
  cmd->add_option("--session", a->files.session, "session folder (without --source)")
      ->capture_default_str();
  cmd->add_option("--live", a->live, "camera for cv::VideoCapture: index (0) or path/URL");
  cmd->callback([a, board, square] {
    guarded([&] {
      if (a->source.source.empty()) {
        if (!a->cell.empty()) throw CLI::ValidationError("CELL", "needs --source");
        runFiles(*a);
        return;
      }
      if (a->cell.empty()) throw CLI::ValidationError("--source", "needs the CELL file");
      if (a->source.out.empty()) throw CLI::ValidationError("--source", "needs --out DIR");
      if (a->source.robots.empty()) a->source.robots = {"none"};
      a->source.cell = a->cell;
      a->source.board_given = board->count() > 0 || square->count() > 0;
      if (!runSourceWizard(a->source, std::cin, std::cout)) throw CLI::RuntimeError(1);
    });
  });
}

}  // namespace cellguard::app::calibrate
