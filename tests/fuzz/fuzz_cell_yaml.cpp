// Fuzzes the cell YAML: parseCellConfig() (config/cell_config.cpp), then what the monitor takes
// from an accepted cell (monitorSetup) and its resolved printout (toYaml), which must parse again.
#include "config/cell_config.hpp"
#include "config/config_error.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

CELLGUARD_FUZZ_TARGET(cell_yaml) {
  using namespace cellguard;
  // Relative intrinsics_file / extrinsics_file names resolve against the shipped cells.
  const std::filesystem::path base = std::filesystem::path(CELLGUARD_CONFIG_DIR) / "cells";
  try {
    const config::CellConfig cell =
        config::parseCellConfig(fuzz::asText(data, size), "cell.yaml", base);
    for (size_t c = 0; c < cell.cameras.size(); ++c) (void)config::monitorSetup(cell, c);
    (void)config::parseCellConfig(config::toYaml(cell), "resolved.yaml", base);
  } catch (const config::ConfigError&) {
  }
  return 0;
}
