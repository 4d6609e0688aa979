#pragma once

// Private to the live-source wizard (source_wizard.cpp): its session and how it is set up, the
// questions it asks, which camera and board it calibrates, and a resumed session's report.

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/calibrate/source_wizard.hpp"
#include "app/calibrate/wizard_feed.hpp"
#include "app/calibrate/wizard_projector.hpp"
#include "config/cell_config.hpp"
#include "config/scenario.hpp"

namespace cellguard::app::calibrate {

/// One wizard run: its options, the cell, the camera calibrated and what it reports.
struct Session {
  const SourceWizardOptions& o;
  std::istream& in;
  std::ostream& out;
  config::CellConfig cell;
  int camera = 0;                                  // the calibrated one, in cell.cameras
  std::optional<config::ScenarioConfig> scenario;  // a sim: source's, for the board and truth
  calib::BoardChoice board;
  nlohmann::json report = nlohmann::json::object();
  std::string projector_size;  // WxH of the projector image
  // Open from the capture on, so that the projector step can show its check on the same screen.
  std::unique_ptr<WizardFeed> feed;
  std::unique_ptr<PatternScreen> screen;

  const geometry::CameraConfig& cam() const { return cell.cameras.at(static_cast<size_t>(camera)); }
};

/// The projector image size: --projector-size, else the simulated projector's, else 1920x1080.
std::string projectorSize(const Session& s);
/// Asks on the terminal, showing `fallback`; --auto takes it without asking. Throws
/// calib::CalibrationError when the input ends.
std::string ask(Session& s, const std::string& question, const std::string& fallback);
/// A sim: source's scenario (for the board and the truth); none for other sources.
std::optional<config::ScenarioConfig> simScenario(const std::string& source);
/// The board, asked with the defaults of --board/--square or a calibration scenario's.
calib::BoardChoice chooseBoard(Session& s);
/// The index of --camera in the cell (the first camera when not given). Throws
/// calib::CalibrationError for a camera the cell lacks, or a simulated session that renders
/// another camera's IR image.
int chooseCamera(const Session& s);
/// Reads a resumed session's report.json into s.report and records the camera; throws
/// calib::CalibrationError when the folder holds another camera's session.
void resumeReport(Session& s);

}  // namespace cellguard::app::calibrate
