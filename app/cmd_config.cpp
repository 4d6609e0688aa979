#include <iostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/coverage/coverage_run.hpp"
#include "config/cell_config.hpp"
#include "config/config_error.hpp"
#include "config/separation_check.hpp"

namespace cellguard::app {

void addAllowUndersizedFlag(CLI::App& cmd, bool& allow) {
  cmd.add_flag("--allow-undersized", allow,
               "run although zones.robot_margin + zones.danger_margin is smaller than the "
               "separation the cell's timing and stopping data require (docs/separation.md): "
               "only for tests and data replay, never for a robot people work beside");
}

void addConfigCommand(CLI::App& app) {
  struct Options {
    std::string path;
    std::vector<std::string> overrides;
    bool allow_undersized = false;
    std::string coverage;
    std::string scenario;
    std::vector<double> table;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "config",
      "Validate a cell config and print it fully resolved (defaults filled in, units as "
      "comments), after the required separation S (ISO 13855 / ISO/TS 15066) with every term, "
      "its value, unit and source, beside the configured ω + Δω. Exits 1 and names the file, "
      "key and reason when the config is not usable, or the zone is smaller than S (unless "
      "--allow-undersized).");
  cmd->add_option("CELL", opts->path, "cell config YAML, e.g. config/cells/engine_assembly.yaml")
      ->required();
  cmd->add_option("--set", opts->overrides,
                  "override a value, e.g. --set zones.danger_margin=0.75 (repeatable; list items "
                  "by index: cameras.0.rate_hz=15)");
  addAllowUndersizedFlag(*cmd, opts->allow_undersized);
  cmd->add_option("--coverage", opts->coverage,
                  "also compute which workspace cells the cameras see, alone and fused, and which "
                  "the robot shadows at sampled poses; print the shares and write this map (PNG)");
  cmd->add_option("--scenario", opts->scenario,
                  "with --coverage: sample the robot poses along this scenario's trajectory and "
                  "take its table (default: rest pose + a 360° shoulder-pan sweep)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--table", opts->table,
                  "with --coverage: the table top X_MIN X_MAX Y_MIN Y_MAX [m], robot frame "
                  "(overrides the scenario's)")
      ->expected(4);
  cmd->callback([opts]() {
    try {
      coverage::CoverageRequest request;
      if (!opts->coverage.empty()) {
        request.out_png = opts->coverage;
        request.scenario = opts->scenario;
        if (!opts->table.empty()) {
          request.table = {opts->table[0], opts->table[1], opts->table[2], opts->table[3]};
        }
        coverage::checkCoverageRequest(request);
      } else if (!opts->scenario.empty() || !opts->table.empty()) {
        throw config::ConfigError("--scenario/--table", "", "only apply with --coverage OUT.png");
      }
      const config::CellConfig cell = config::loadCellConfig(opts->path, opts->overrides);
      const perception::SeparationReport report = config::separationReport(cell);
      std::cout << "# resolved from " << opts->path << "\n"
                << config::separationText(cell, report) << config::toYaml(cell);
      if (!request.out_png.empty()) coverage::runCoverage(cell, request, std::cout);
      config::requireSizedZone(cell, opts->allow_undersized);
    } catch (const config::ConfigError& e) {
      std::cerr << "error: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace cellguard::app
