#pragma once

// Private to the calibrate command group: one add* per step, and the shared option helpers.

#include <CLI/CLI.hpp>
#include <iostream>

#include "calib/calib_error.hpp"
#include "calib/steps.hpp"
#include "config/config_error.hpp"

namespace cellguard::app::calibrate {

void addIntrinsicsCommand(CLI::App* parent);
void addExtrinsicsCommand(CLI::App* parent);
void addProjectorCommand(CLI::App* parent);
void addCheckCommand(CLI::App* parent);
void addWizardCommand(CLI::App* parent);
void addCamerasCommand(CLI::App* parent);

/// --board, --square (and, with charuco, --marker and --dict when `charuco` is set).
inline void addBoardOptions(CLI::App* cmd, calib::BoardChoice& b, bool charuco = false) {
  cmd->add_option("--board", b.size,
                  charuco ? "printed board: chessboard inner corners COLSxROWS, or charuco:SXxSY "
                            "(squares)"
                          : "inner corners of the printed chessboard, COLSxROWS")
      ->capture_default_str();
  cmd->add_option("--square", b.square, "square side [m]")->capture_default_str();
  if (!charuco) return;
  cmd->add_option("--marker", b.marker, "ChArUco marker side [m]")->capture_default_str();
  cmd->add_option("--dict", b.dictionary, "ChArUco dictionary, e.g. DICT_4X4_50")
      ->capture_default_str();
}

/// Runs a step and turns the boundary exceptions (config, calibration, and a source or link that
/// cannot be opened) into "error: ..." and exit code 1.
template <class Fn>
void guarded(Fn&& fn) {
  try {
    fn();
  } catch (const config::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    throw CLI::RuntimeError(1);
  } catch (const calib::CalibrationError& e) {
    std::cerr << "error: " << e.what() << "\n";
    throw CLI::RuntimeError(1);
  } catch (const CLI::Error&) {
    throw;  // the command line's own errors and exit codes
  } catch (const std::exception& e) {
    // A live source or robot link that cannot be opened (an unknown form, a missing device).
    std::cerr << "error: " << e.what() << "\n";
    throw CLI::RuntimeError(1);
  }
}

}  // namespace cellguard::app::calibrate
