#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "app/commands.hpp"
#include "app/sim/sim_dataset_writer.hpp"
#include "app/sim/simulator.hpp"
#include "app/sim/standin_controller.hpp"
#include "app/version.hpp"
#include "config/config_error.hpp"
#include "config/scenario.hpp"
#include "config/separation_check.hpp"

namespace cellguard::app {
namespace {

namespace fs = std::filesystem;

struct SimulateOptions {
  std::string scenario;
  std::string out;
  std::optional<int> seed;
  std::optional<double> duration;
  bool pcd = false;
  bool open_loop = false;
  bool force = false;
  bool allow_undersized = false;
  std::string robot_meshes;
};

bool nonEmptyDir(const fs::path& dir) {
  return fs::exists(dir) && (!fs::is_directory(dir) || !fs::is_empty(dir));
}

void runSimulation(const SimulateOptions& o) {
  config::ScenarioConfig scenario = config::loadScenario(o.scenario);
  config::requireSizedZone(scenario.cell, o.allow_undersized);
  if (o.seed) scenario.seed = *o.seed;
  if (o.duration) scenario.duration = *o.duration;
  if (o.open_loop) scenario.mode = "open_loop";
  sim::SimOptions options;
  options.robot_meshes = o.robot_meshes;
  sim::Simulator simulator(scenario, options);
  sim::SimDatasetWriter writer(o.out, scenario.cell, {o.pcd, 1});
  sim::StandInController controller(scenario.cell);
  const bool closed = scenario.mode == "closed_loop";
  const auto start = std::chrono::steady_clock::now();
  auto last_report = start;
  sim::RobotCommand command;
  int halted_frames = 0;
  while (!simulator.done()) {
    const sim::SimFrame frame = simulator.step(command);
    writer.write(frame);
    if (closed) command = controller.decide(frame.truth);
    halted_frames += command.may_move ? 0 : 1;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_report > std::chrono::seconds(3)) {
      last_report = now;
      std::cerr << "simulate: frame " << frame.depth.index + 1 << " / " << simulator.frameCount()
                << " (t = " << frame.truth.timestamp << " s)\n";
    }
  }
  config::DatasetInfo info;
  info.name = scenario.name;
  info.scenario = fs::absolute(o.scenario).lexically_normal().string();
  info.seed = scenario.seed;
  info.duration = scenario.duration;
  info.mode = scenario.mode;
  info.detection_capability = scenario.detection_capability;
  info.version = kVersion;
  writer.finish(info);
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "simulate: wrote " << writer.framesWritten() << " frames of "
            << simulator.frameCount() << " to " << o.out << " in " << secs << " s ("
            << simulator.frameCount() / std::max(secs, 1e-9) << " frames/s)";
  if (closed)
    std::cerr << "; stand-in controller held the robot for " << halted_frames << " frames";
  std::cerr << "\n";
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Simulate a workcell scenario (a ceiling Kinect V2 watching a UR5 and a person) and write "
      "it as a dataset: depth/NNNNNN.png (16-bit mm; every further camera of the cell in "
      "depth_<camera name>/), frames.csv, joints.csv, truth.csv, truth masks, cell.yaml and "
      "dataset.yaml (docs/simulator.md). In closed-loop mode the robot obeys "
      "a truth-based stand-in for the monitor: it stops when the person is truly in the danger "
      "zone or presses STOP, and moves again only after ENABLE+GO with the danger zone clear, as "
      "the real monitor does; the real monitor closes the loop in 'cellguard demo'.");
  cmd->add_option("SCENARIO", opts->scenario, "scenario YAML, e.g. datasets/scenarios/buttons.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "dataset folder to write (created if needed)")->required();
  cmd->add_option("--seed", opts->seed, "noise seed (default: the scenario's)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration", opts->duration, "seconds to simulate (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag(
      "--pcd", opts->pcd,
      "also write organized clouds/NNNNNN.pcd (camera frame, m; clouds_<camera name>/ for further "
      "cameras)");
  cmd->add_flag("--open-loop", opts->open_loop, "play the robot trajectory without stopping");
  addAllowUndersizedFlag(*cmd, opts->allow_undersized);
  cmd->add_flag("--force", opts->force, "write into a non-empty --out folder (replaces a dataset)");
  cmd->add_option("--robot-meshes", opts->robot_meshes,
                  "draw the arm from UR's collision meshes in this folder (base.stl ... "
                  "wrist3.stl, directly or in collision/; UR5 only), e.g. "
                  "../shared/data/ur5_description/meshes; default: the monitor's capsules")
      ->check(CLI::ExistingDirectory);
  cmd->callback([opts]() {
    if (nonEmptyDir(opts->out) && !opts->force) {
      std::cerr << "error: " << opts->out << " is not empty; use --force to replace it\n";
      throw CLI::RuntimeError(1);
    }
    try {
      runSimulation(*opts);
    } catch (const config::ConfigError& e) {
      std::cerr << "error: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    } catch (const std::exception& e) {  // unreadable mesh, bad image folder, wrong model
      std::cerr << "error: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace cellguard::app
