#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "app/live/live_io.hpp"

namespace cellguard::test {

/// A robot link for tests: keeps every decision it is sent, and from poll() returns the hold
/// and commands a script gives for the time of the latest decision.
class ScriptedLink : public live::RobotLink {
 public:
  /// `hold(t)`: the hold reason at decision time t [s] (empty: none); `stop_at`: a STOP
  /// command is returned once, at the first poll after a decision at or after that time.
  ScriptedLink(std::function<std::string(double)> hold, double stop_at = -1.0)
      : hold_(std::move(hold)), stop_at_(stop_at) {}

  live::SteadyTime send(const live::Decision& d) override {
    decisions.push_back(d);
    return std::chrono::steady_clock::now();
  }
  live::LinkInput poll() override;
  void close() override { closed = true; }
  live::LinkHealth health() const override { return {"scripted", true, "", 0.0, -1.0, 0}; }

  std::vector<live::Decision> decisions;
  bool closed = false;

 private:
  std::function<std::string(double)> hold_;
  double stop_at_;
  bool stopped_ = false;
};

/// A fresh, empty folder `name` of this process's own (test::scratchDir).
std::filesystem::path freshDir(const std::string& name);

/// Lines of a text file.
std::vector<std::string> lines(const std::filesystem::path& path);

/// The decision columns of frames.csv (index, timestamp, evaluated, state, decision, reasons,
/// clusters, cell counts, min distance), one string per row: what must match between a live
/// run and `process` of its recording.
std::vector<std::string> decisionRows(const std::filesystem::path& frames_csv);

/// Runs a command line; returns its exit status (-1 when it could not run).
int runCommand(const std::string& command);

/// Checks the calibration wizard's report.json of the simulated calibration session against
/// the limits: fx, fy within 0.5 %, cx, cy within 1 px, the camera within 5 mm and
/// 0.2°, the check passed, at least 15 views.
void expectCalibrationWithinLimits(const std::filesystem::path& report_json);

}  // namespace cellguard::test
