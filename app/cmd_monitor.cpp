#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/live/factory.hpp"
#include "app/live/live_loop.hpp"
#include "app/ui/projector/projector_options.hpp"
#include "app/ui/ui_feed.hpp"
#include "app/ui/web/web_cli.hpp"
#include "config/config_error.hpp"
#include "config/separation_check.hpp"

namespace cellguard::app {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void onSignal(int) { g_stop.store(true); }

struct MonitorArgs {
  std::string cell;
  std::vector<std::string> sets;
  bool allow_undersized = false;
  std::string source;
  std::vector<std::string> robots{"none"};
  std::string record;
  std::string background;
  std::string status;
  std::string out = "monitor-run";
  double duration = 0.0;
  bool quiet = false;
  bool video = false;
  ui::projector::ProjectorArgs projector;
  std::string http;             // the web dashboard's address, empty: none
  std::string http_token_file;  // its access token; empty: a random one
};

void installSignals() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int runMonitor(const MonitorArgs& a) {
  const config::CellConfig cell = config::loadCellConfig(a.cell, a.sets);
  config::requireSizedZone(cell, a.allow_undersized);
  live::MonitorClock clock;
  std::unique_ptr<live::FrameSource> source = live::makeSource(a.source, cell, clock, a.duration);
  std::vector<std::unique_ptr<live::RobotLink>> links = live::makeLinks(a.robots, cell, clock);
  // The operator views (each adds its sink here); none: the loop feeds nothing.
  std::vector<std::unique_ptr<ui::UiSink>> sinks;
  if (auto p = ui::projector::makeProjectorSink(a.projector, cell, false))
    sinks.push_back(std::move(p));
  if (!a.http.empty())  // the AR page's registration markers: the ones the projector shows
    sinks.push_back(
        ui::web::startDashboard(cell, a.http, a.http_token_file, std::cerr,
                                ui::projector::registrationMarkersFor(a.projector, cell)));
  ui::UiFeed views(cell, std::move(sinks));
  live::LiveOptions o;
  if (!views.empty()) o.views = &views;
  o.record = a.record;
  o.out = a.record.empty() ? std::filesystem::path(a.out)
                           : std::filesystem::path(a.record) / "decisions";
  o.status = a.status;
  if (a.duration > 0) o.duration = a.duration;
  if (!a.background.empty()) o.background = a.background;
  o.progress = !a.quiet;
  o.video = a.video;
  o.stop = &g_stop;
  installSignals();
  std::cerr << "monitor: " << cell.name << " from " << a.source << ", " << links.size()
            << " robot link(s); decisions in " << o.out.string()
            << (a.record.empty() ? "" : ", recording to " + a.record) << "; Ctrl-C stops\n";
  live::LiveLoop loop(cell, *source, links, clock, o);
  const live::LiveResult r = loop.run();
  std::cerr << "monitor: stopped (" << r.stop_reason << "): " << r.summary.frames << " frames, "
            << r.summary.halts << " halts, " << r.summary.faults << " faults, latency p50 "
            << r.latency_ms.median << " ms, p99 " << r.latency_ms.p99 << " ms, max "
            << r.latency_ms.max << " ms";
  if (r.late_joints > 0) std::cerr << ", " << r.late_joints << " late joint readings dropped";
  std::cerr << "\nmonitor: wrote " << o.out.string()
            << "/{events.jsonl,frames.csv,summary.json,report.html}\n";
  return 0;
}

}  // namespace

void addMonitorCommand(CLI::App& app) {
  auto a = std::make_shared<MonitorArgs>();
  CLI::App* cmd = app.add_subcommand(
      "monitor",
      "Guard a cell live: frames from a camera (or a recording or the simulator), joints from "
      "the robot controller, every decision sent to every robot link before the next frame. "
      "Runs until Ctrl-C / SIGTERM or --duration; a clean stop tells the robot to stop, "
      "flushes the event log and saves the background. None of the robot links is a "
      "safety-rated output (docs/integration.md). Docs: docs/live.md.");
  cmd->add_option("CELL", a->cell, "cell config, e.g. config/cells/engine_assembly.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--source", a->source, "where frames come from: " + live::sourceForms())
      ->required();
  cmd->add_option("--robot", a->robots,
                  "robot link(s), repeatable; every link gets every decision: " +
                      live::linkForms() + " (default none: joints from the source)");
  cmd->add_option("--record", a->record,
                  "record a dataset (depth, frames.csv, joints.csv, live_inputs.csv, cell.yaml) "
                  "here, with the decisions in DIR/decisions; `cellguard process DIR` "
                  "reproduces them");
  cmd->add_option("--out", a->out, "decisions folder without --record")->capture_default_str();
  cmd->add_option("--background", a->background,
                  "background model (.bt) instead of learning it from the first frames")
      ->check(CLI::ExistingFile);
  cmd->add_option("--duration", a->duration,
                  "stop after S seconds of monitor time (a shorter sim: scenario repeats)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--status", a->status,
                  "JSON status rewritten once a second (atomically): state, reasons, fps, "
                  "frames, halts, latency_ms, links");
  cmd->add_option("--set", a->sets,
                  "override a cell config value, e.g. --set live.ur.permit_bit=65");
  addAllowUndersizedFlag(*cmd, a->allow_undersized);
  cmd->add_flag("--quiet", a->quiet, "no progress line every second");
  cmd->add_option("--http", a->http,
                  "serve the web dashboard at HOST:PORT (PORT alone: on 127.0.0.1), e.g. "
                  "127.0.0.1:8080; prints its address with the access token (docs/operator-ui.md)");
  cmd->add_option("--http-token-file", a->http_token_file,
                  "the dashboard's access token (first line of FILE) instead of a random one")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--video", a->video, "write the overlay video of the decisions (costs loop time)");
  ui::projector::addProjectorOptions(*cmd, a->projector, false);
  cmd->callback([a]() {
    try {
      const int code = runMonitor(*a);
      if (code != 0) throw CLI::RuntimeError(code);
    } catch (const CLI::RuntimeError&) {
      throw;
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace cellguard::app
