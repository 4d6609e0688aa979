#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "app/commands.hpp"
#include "app/run/process_dataset.hpp"
#include "app/ui/projector/projector_options.hpp"
#include "app/ui/ui_feed.hpp"
#include "app/ui/web/web_cli.hpp"
#include "config/config_error.hpp"

namespace cellguard::app {
namespace {

struct ProcessArgs {
  std::string dataset;
  std::string joints;
  run::ProcessOptions options;
  ui::projector::ProjectorArgs projector;
  std::string serve;            // --serve: the replay page's address after the run
  std::string http_token_file;  // its access token; empty: a random one
  double serve_for = 0.0;       // [s] how long to serve; 0: until Ctrl-C
};

// The cell the run will use (as processDataset loads it), for the replay's feed.
config::CellConfig processCell(const ProcessArgs& a) {
  if (a.options.config) return config::loadCellConfig(*a.options.config, a.options.sets);
  const dataset::DatasetListing l = dataset::listDataset(a.dataset, a.options.list);
  if (!l.info) throw std::invalid_argument(a.dataset + ": a plain folder needs --config");
  return config::loadCellConfig(l.cell_file, a.options.sets);
}

geometry::JointVector parseJoints(const std::string& text) {
  geometry::JointVector q{};
  std::stringstream ss(text);
  std::string item;
  size_t n = 0;
  while (std::getline(ss, item, ',')) {
    size_t used = 0;
    if (n >= q.size()) break;
    q[n++] = std::stod(item, &used);
    if (used != item.size()) throw std::invalid_argument(item);
  }
  if (n != q.size() || std::getline(ss, item)) throw std::invalid_argument(text);
  return q;
}

void printSummary(const run::RunSummary& s, const std::string& out) {
  std::cerr << "process: " << s.frames << " frames (" << s.skipped << " skipped), " << s.halts
            << " halts, " << s.faults << " faults, timing median " << s.timing_ms.median
            << " ms, p99 " << s.timing_ms.p99 << " ms";
  if (s.truth) {
    std::cerr << "; truth: " << s.truth->intrusions << " intrusions, " << s.truth->missed_intrusions
              << " missed, " << s.truth->false_halts << " false halts";
  }
  std::cerr << "\nprocess: wrote " << out
            << "/{events.jsonl,frames.csv,summary.json,report.html}\n";
}

}  // namespace

void addProcessCommand(CLI::App& app) {
  auto a = std::make_shared<ProcessArgs>();
  CLI::App* cmd = app.add_subcommand(
      "process",
      "Run the safety monitor over a recorded or simulated dataset and report what it did. "
      "DATASET is a folder with dataset.yaml (frames.csv, joints.csv, depth/ or clouds/, "
      "truth.csv) or a plain folder of organized *.pcd clouds or 16-bit depth images "
      "(*.png/*.tif; only *_depth.* when present), which needs --config. Writes events.jsonl, "
      "frames.csv, summary.json, report.html, background.bt, keyframes/ and the overlay video "
      "(overlay.mp4 or overlay.webm) into "
      "--out (docs/processing.md). Bad input stops with the file and line or frame.");
  cmd->add_option("DATASET", a->dataset, "dataset folder")->required();
  cmd->add_option("--out", a->options.runner.out, "output folder (created)")->required();
  cmd->add_option("--config", a->options.config,
                  "cell config (default: the dataset's cell.yaml; required for a plain folder), "
                  "e.g. config/cells/tabletop_kinect.yaml");
  cmd->add_option("--set", a->options.sets,
                  "override a cell config value, e.g. --set zones.danger_margin=0.75 (repeatable)");
  addAllowUndersizedFlag(*cmd, a->options.allow_undersized);
  cmd->add_flag("--keep-going", a->options.keep_going,
                "record bad input as a fault event and skip the frame instead of stopping");
  cmd->add_flag("--frames", a->options.runner.frame_pngs,
                "write an overlay PNG of every frame to frames/NNNNNN.png");
  cmd->add_flag("!--no-video", a->options.runner.video, "do not write the overlay video");
  cmd->add_option("--background", a->options.background,
                  "background model (.bt, e.g. an earlier run's background.bt) instead of "
                  "learning it from the first frames")
      ->check(CLI::ExistingFile);
  cmd->add_option("--robot-joints", a->joints,
                  "static robot for data without joints.csv: q1,...,q6 [rad] "
                  "(default 0,-1.5708,0,-1.5708,0,0: upright)");
  cmd->add_option("--max-gap", a->options.list.max_gap,
                  "largest step between frame timestamps [s] before it is bad input")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--clouds", a->options.list.clouds, "read the dataset's clouds/ instead of depth/");
  ui::projector::addProjectorOptions(*cmd, a->projector, true);
  cmd->add_option("--serve", a->serve,
                  "after the run, serve its replay on the web dashboard at HOST:PORT (PORT "
                  "alone: on 127.0.0.1) until Ctrl-C; prints the address with the token");
  cmd->add_option("--http-token-file", a->http_token_file,
                  "the --serve page's access token (first line of FILE) instead of a random one")
      ->check(CLI::ExistingFile);
  cmd->add_option("--serve-for", a->serve_for, "stop serving after S seconds (tests)")
      ->check(CLI::PositiveNumber);
  cmd->callback([a]() {
    try {
      if (!a->joints.empty()) a->options.robot_joints = parseJoints(a->joints);
    } catch (const std::exception&) {
      std::cerr << "error: --robot-joints '" << a->joints << "': expected six numbers q1,...,q6\n";
      throw CLI::RuntimeError(2);
    }
    try {
      // The run's views: the projected UI of every frame (--projector png:DIR) and, with
      // --serve, the snapshots kept for the dashboard's replay page.
      std::optional<config::CellConfig> cell;
      if (!a->projector.output.empty() || !a->serve.empty()) cell = processCell(*a);
      std::vector<std::unique_ptr<ui::UiSink>> sinks;
      ui::UiSink* projector = nullptr;
      ui::web::RecordingSink* recording = nullptr;
      if (!a->projector.output.empty()) {
        sinks.push_back(ui::projector::makeProjectorSink(a->projector, *cell, true));
        projector = sinks.back().get();
      }
      if (!a->serve.empty()) {
        sinks.push_back(ui::web::makeRecording(
            *cell, ui::projector::registrationMarkersFor(a->projector, *cell)));
        recording = static_cast<ui::web::RecordingSink*>(sinks.back().get());
      }
      std::unique_ptr<ui::UiFeed> feed;
      if (!sinks.empty()) feed = std::make_unique<ui::UiFeed>(*cell, std::move(sinks));
      run::ProcessOptions options = a->options;
      options.runner.views = feed.get();
      const run::RunSummary s = run::processDataset(a->dataset, options);
      if (projector) projector->close();  // its last PNGs written
      printSummary(s, a->options.runner.out.string());
      if (recording) {
        ui::web::serveRecording(*cell, *recording, a->serve, a->http_token_file, a->serve_for,
                                std::cerr);
      }
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace cellguard::app
