#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/run/evaluation_index.hpp"
#include "app/run/evaluation_table.hpp"
#include "app/run/report_format.hpp"
#include "app/run/scenario_run.hpp"
#include "config/cell_config.hpp"
#include "config/scenario.hpp"
#include "config/separation_check.hpp"

namespace cellguard::app {
namespace {

namespace fs = std::filesystem;

struct EvaluateArgs {
  std::string scenarios;
  std::string out = "evaluation_out";
  bool video = false;
  bool allow_undersized = false;
};

std::vector<fs::path> scenarioFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error(dir.string() + ": no scenario *.yaml");
  return files;
}

void evaluateAll(const EvaluateArgs& a) {
  const fs::path dir =
      a.scenarios.empty() ? config::shippedConfig("../datasets/scenarios") : fs::path(a.scenarios);
  const std::vector<fs::path> files = scenarioFiles(dir);
  // Every scenario's cell is checked before the first one runs.
  for (const fs::path& file : files)
    config::requireSizedZone(config::loadScenario(file).cell, a.allow_undersized);
  std::vector<run::EvaluationRow> rows;
  for (const fs::path& file : files) {
    run::ScenarioRunOptions o;
    o.runner.out = fs::path(a.out) / file.stem();
    o.runner.video = a.video;
    std::cerr << "evaluate: " << file.stem().string() << " ...\n";
    const run::ScenarioResult r = run::runScenario(file, o);
    rows.push_back({file.stem().string(), r.mode, r.summary});
    std::cerr << "evaluate: " << file.stem().string() << " done in "
              << run::fmt::seconds(r.summary.wall_s) << "\n";
  }
  const std::string table = run::markdownTable(rows);
  std::cout << table;
  std::ofstream(fs::path(a.out) / "evaluation.md") << table;
  std::ofstream(fs::path(a.out) / "evaluation.json") << run::evaluationJson(rows).dump(2) << "\n";
  run::writeEvaluationIndex(fs::path(a.out) / "index.html", rows);
  std::cerr << "evaluate: wrote " << a.out << "/index.html (open it: every scenario's verdict and "
            << "report), evaluation.{md,json} and one folder per scenario\n";
}

}  // namespace

void addEvaluateCommand(CLI::App& app) {
  auto a = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Run every scenario in a folder (default datasets/scenarios/) through the simulator and "
      "the monitor, each in its own mode (closed or open loop), and print one table of the "
      "safety figures against the truth: intrusions, missed, detection delay, false halts, "
      "idle fraction, timing. Writes index.html (the table, each scenario's verdict, links to "
      "each run's report.html), evaluation.md, evaluation.json and each scenario's run outputs "
      "into --out.");
  cmd->add_option("--scenarios", a->scenarios, "folder of scenario YAML files")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", a->out, "output folder")->capture_default_str();
  addAllowUndersizedFlag(*cmd, a->allow_undersized);
  cmd->add_flag("--video", a->video, "also write each scenario's overlay video (slower)");
  cmd->callback([a]() {
    try {
      fs::create_directories(a->out);
      evaluateAll(*a);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace cellguard::app
