#include "app/calibrate/wizard_session.hpp"

#include <cstdlib>
#include <fstream>

#include "calib/calib_error.hpp"

namespace cellguard::app::calibrate {

// --projector-size, else the simulated projector's, else 1920x1080.
std::string projectorSize(const Session& s) {
  if (!s.o.projector_size.empty()) return s.o.projector_size;
  if (s.scenario && s.scenario->calibration.projector.present) {
    const auto& k = s.scenario->calibration.projector.intrinsics;
    return std::to_string(k.width) + "x" + std::to_string(k.height);
  }
  return "1920x1080";
}

std::string ask(Session& s, const std::string& question, const std::string& fallback) {
  s.out << question << " [" << fallback << "]: ";
  if (s.o.automatic) {
    s.out << fallback << " (--auto)\n";
    return fallback;
  }
  s.out << std::flush;
  std::string line;
  if (!std::getline(s.in, line)) throw calib::CalibrationError("wizard: input ended");
  return line.empty() ? fallback : line;
}

std::optional<config::ScenarioConfig> simScenario(const std::string& source) {
  if (source.rfind("sim:", 0) != 0) return std::nullopt;
  std::string path = source.substr(4);
  if (const auto at = path.rfind('@'); at != std::string::npos) path = path.substr(0, at);
  return config::loadScenario(path);
}

calib::BoardChoice chooseBoard(Session& s) {
  calib::BoardChoice b = s.o.board;
  if (!s.o.board_given && s.scenario && s.scenario->calibration.present) {
    const auto& c = s.scenario->calibration;
    b.size = std::to_string(c.board_cols) + "x" + std::to_string(c.board_rows);
    b.square = c.square;
  }
  b.size = ask(s, "board (inner corners COLSxROWS)", b.size);
  const std::string square = ask(s, "square side [m]", std::to_string(b.square));
  char* end = nullptr;
  b.square = std::strtod(square.c_str(), &end);
  if (square.empty() || *end != '\0' || !(b.square > 0.0)) {
    throw calib::CalibrationError("wizard: square side '" + square + "' is not a length > 0 [m]");
  }
  return b;
}

// The index of --camera in the cell (the first camera when not given); a simulated calibration
// session must render that camera's IR image.
int chooseCamera(const Session& s) {
  const int k = s.o.camera.empty() ? 0 : config::cameraIndex(s.cell, s.o.camera);
  if (k < 0) {
    throw calib::CalibrationError("wizard: --camera '" + s.o.camera + "' is not a camera of " +
                                  s.o.cell.string() +
                                  " (its cameras: " + config::cameraNames(s.cell) + ")");
  }
  const std::string& name = s.cell.cameras.at(static_cast<size_t>(k)).name;
  if (s.scenario && s.scenario->calibration.present) {
    const auto& sim = s.scenario->cell.cameras;
    const std::string& lit =
        sim.at(static_cast<size_t>(config::calibratedCamera(*s.scenario))).name;
    if (lit != name) {
      throw calib::CalibrationError("wizard: " + s.o.source + " calibrates camera '" + lit +
                                    "' (its calibration.camera), not '" + name +
                                    "': give --camera " + lit + " or a scenario for that camera");
    }
  }
  return k;
}

// A resumed session keeps what the steps done before reported; a folder holds one camera's.
void resumeReport(Session& s) {
  std::ifstream prior(s.o.out / "report.json");
  if (prior) {
    s.report = nlohmann::json::parse(prior, nullptr, false);
    if (!s.report.is_object()) s.report = nlohmann::json::object();
    const auto named = s.report.find("camera");
    const std::string was =
        named != s.report.end() && named->is_string() ? named->get<std::string>() : s.cam().name;
    if (was != s.cam().name) {
      throw calib::CalibrationError("wizard: " + s.o.out.string() +
                                    " holds the session of camera '" + was + "', not '" +
                                    s.cam().name + "': give another --out for this camera");
    }
  }
  s.report["camera"] = s.cam().name;
}

}  // namespace cellguard::app::calibrate
