#include <CLI/CLI.hpp>
#include <iostream>

#include "app/commands.hpp"
#include "app/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "cellguard: a depth-camera safety monitor for human-robot collaboration.\n"
      "It models a shared table workspace from ceiling depth cameras, halts the robot when\n"
      "anything enters the danger zone around it, and lets the operator confirm harmless\n"
      "changes with projected virtual buttons (Hietanen et al., AR-based interaction for safe\n"
      "human-robot collaborative manufacturing).",
      "cellguard"};
  app.set_version_flag("--version", std::string("cellguard ") + cellguard::kVersion);
  app.require_subcommand(1);
  app.footer("Run 'cellguard <command> --help' for a command's options.");
  cellguard::app::addConfigCommand(app);
  cellguard::app::addSimulateCommand(app);
  cellguard::app::addCalibrateCommand(app);
  cellguard::app::addProcessCommand(app);
  cellguard::app::addDemoCommand(app);
  cellguard::app::addEvaluateCommand(app);
  cellguard::app::addMonitorCommand(app);
  cellguard::app::addStudyCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}
