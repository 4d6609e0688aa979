#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "app/run/report_format.hpp"
#include "app/run/report_verdict.hpp"
#include "app/run/scenario_run.hpp"
#include "app/ui/projector/projector_options.hpp"
#include "config/cell_config.hpp"
#include "config/scenario.hpp"
#include "config/separation_check.hpp"

namespace cellguard::app {
namespace {

struct DemoArgs {
  std::string scenario = "datasets/scenarios/engine_assembly.yaml";
  run::ScenarioRunOptions options;
  bool allow_undersized = false;
  ui::projector::ProjectorArgs projector;
};

void printDemo(const run::ScenarioResult& r, const std::filesystem::path& out) {
  const run::RunSummary& s = r.summary;
  std::cout << "demo: " << s.name << " (" << r.mode << "), " << s.frames << " frames, "
            << run::fmt::seconds(s.duration_s) << " simulated in " << run::fmt::seconds(s.wall_s)
            << "\n"
            << "demo: " << s.halts << " halts, " << s.confirm_requests << " confirm requests, "
            << s.button_presses << " button presses, idle " << run::fmt::percent(s.idle_fraction)
            << ", time per frame median " << run::fmt::withUnit(s.timing_ms.median, "ms")
            << ", p99 " << run::fmt::withUnit(s.timing_ms.p99, "ms") << "\n";
  const double period = s.frames > 0 ? s.duration_s / s.frames : 0.0;
  const run::Verdict v =
      run::verdictOf(s, [period](std::uint64_t f) { return static_cast<double>(f) * period; });
  std::cout << "demo: " << v.text << "\n";
  std::cout << "demo: open " << (out / "report.html").string()
            << " (verdict, figures, charts, events, overlay video); events in events.jsonl, "
            << "per-frame figures in frames.csv\n";
}

}  // namespace

void addDemoCommand(CLI::App& app) {
  auto a = std::make_shared<DemoArgs>();
  a->options.runner.out = "demo_out";
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Simulate the paper's engine assembly (datasets/scenarios/engine_assembly.yaml) in closed "
      "loop: the simulated UR5 moves only while the monitor says RUN, the scripted operator "
      "presses the projected buttons as the scenario says. Writes the same outputs as "
      "'process' (report.html, events.jsonl, frames.csv, summary.json, the overlay video) and "
      "prints where to look.");
  cmd->add_option("--out", a->options.runner.out, "output folder")->capture_default_str();
  cmd->add_option("--duration", a->options.duration, "seconds to simulate (default: all 110)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--scenario", a->scenario, "another scenario to run in closed loop")
      ->capture_default_str();
  addAllowUndersizedFlag(*cmd, a->allow_undersized);
  cmd->add_flag("--frames", a->options.runner.frame_pngs, "also write frames/NNNNNN.png overlays");
  cmd->add_flag("!--no-video", a->options.runner.video, "do not write the overlay video");
  ui::projector::addProjectorOptions(*cmd, a->projector, true);
  cmd->callback([a]() {
    std::filesystem::path scenario = a->scenario;
    if (!std::filesystem::exists(scenario) && scenario.is_relative()) {
      scenario = config::shippedConfig("../" + a->scenario);
    }
    try {
      const config::CellConfig cell = config::loadScenario(scenario).cell;
      config::requireSizedZone(cell, a->allow_undersized);
      a->options.closed_loop = true;
      // The projected table UI of every frame (--projector png:DIR).
      std::unique_ptr<ui::UiFeed> views;
      if (auto sink = ui::projector::makeProjectorSink(a->projector, cell, true)) {
        std::vector<std::unique_ptr<ui::UiSink>> sinks;
        sinks.push_back(std::move(sink));
        views = std::make_unique<ui::UiFeed>(cell, std::move(sinks));
        a->options.runner.views = views.get();
      }
      const run::ScenarioResult r = run::runScenario(scenario, a->options);
      a->options.runner.views = nullptr;
      if (views) views->close();
      printDemo(r, a->options.runner.out);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace cellguard::app
