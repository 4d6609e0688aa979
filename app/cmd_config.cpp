#include <iostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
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
  cmd->callback([opts]() {
    try {
      const config::CellConfig cell = config::loadCellConfig(opts->path, opts->overrides);
      const perception::SeparationReport report = config::separationReport(cell);
      std::cout << "# resolved from " << opts->path << "\n"
                << config::separationText(cell, report) << config::toYaml(cell);
      config::requireSizedZone(cell, opts->allow_undersized);
    } catch (const config::ConfigError& e) {
      std::cerr << "error: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace cellguard::app
