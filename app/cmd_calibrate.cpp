// cellguard calibrate: the command group. Each step's command is in app/calibrate/, its logic
// in calib/ (calib/steps.hpp, calib/wizard.hpp).

#include "app/calibrate/calibrate_commands.hpp"
#include "app/commands.hpp"

namespace cellguard::app {

void addCalibrateCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Calibrate the cell: camera intrinsics, the camera pose in the robot frame (hand-eye or "
      "touched board), the projector, a check that the table and the robot are where the "
      "calibration says, and one that several cameras agree. See docs/calibration.md.");
  cmd->require_subcommand(1);
  calibrate::addIntrinsicsCommand(cmd);
  calibrate::addExtrinsicsCommand(cmd);
  calibrate::addProjectorCommand(cmd);
  calibrate::addCheckCommand(cmd);
  calibrate::addWizardCommand(cmd);
  calibrate::addCamerasCommand(cmd);
}

}  // namespace cellguard::app
