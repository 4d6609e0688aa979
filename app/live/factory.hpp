#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/live/live_io.hpp"
#include "config/cell_config.hpp"

namespace cellguard::live {

/// The `--source` forms, for --help and error messages.
std::string sourceForms();
/// The `--robot` forms, for --help and error messages.
std::string linkForms();

/// Makes the source `spec` names: replay:DATASET[@max], sim:SCENARIO[@max], openni2[:URI],
/// ros1:DEPTH_TOPIC, ros2:DEPTH_TOPIC. Throws std::invalid_argument for an unknown form or one this
/// build lacks (saying what to install), and the source's own errors (a missing dataset, a device
/// that cannot be opened) as std::runtime_error or config::ConfigError. `run_duration` [s]: how
/// long the run will be (0: unbounded); a shorter scenario repeats.
std::unique_ptr<FrameSource> makeSource(const std::string& spec, const config::CellConfig& cell,
                                        const MonitorClock& clock, double run_duration = 0.0);

/// Makes the robot link `spec` names: none (nullptr), ur:HOST[:RTDE_PORT[:DASHBOARD_PORT]],
/// modbus:PORT, ros1, ros2. Throws as makeSource.
std::unique_ptr<RobotLink> makeLink(const std::string& spec, const config::CellConfig& cell,
                                    const MonitorClock& clock);

/// Makes every `--robot` link of `specs` (makeLink each; `none` gives no link). Throws
/// std::invalid_argument when `none` is given together with other links, or when two links
/// both provide the robot's joints (naming both: the monitor would not know whose pose to
/// trust), and as makeLink.
std::vector<std::unique_ptr<RobotLink>> makeLinks(const std::vector<std::string>& specs,
                                                  const config::CellConfig& cell,
                                                  const MonitorClock& clock);

}  // namespace cellguard::live
