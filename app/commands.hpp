#pragma once

#include <CLI/CLI.hpp>

namespace cellguard::app {

/// Each subcommand adds itself to the top-level app and runs from its callback. A callback
/// returns through CLI::RuntimeError(code) on failure, after printing what went wrong.
void addConfigCommand(CLI::App& app);
void addSimulateCommand(CLI::App& app);
void addCalibrateCommand(CLI::App& app);
void addProcessCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);
void addEvaluateCommand(CLI::App& app);
void addMonitorCommand(CLI::App& app);
void addStudyCommand(CLI::App& app);

/// Adds --allow-undersized to a command that runs a monitor on a cell: without it the command
/// refuses a cell whose ω + Δω is smaller than the required separation
/// (config::requireSizedZone).
void addAllowUndersizedFlag(CLI::App& cmd, bool& allow);

}  // namespace cellguard::app
