// Fuzzes the scenario YAML: parseScenario() (config/scenario.cpp), with the shipped scenarios'
// folder as base, so that `cell: ../../config/cells/engine_assembly.yaml` loads the real cell.
#include "config/config_error.hpp"
#include "config/scenario.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

CELLGUARD_FUZZ_TARGET(scenario_yaml) {
  using namespace cellguard;
  const std::filesystem::path base =
      std::filesystem::path(CELLGUARD_CONFIG_DIR) / ".." / "datasets" / "scenarios";
  try {
    (void)config::parseScenario(fuzz::asText(data, size), "scenario.yaml", base);
  } catch (const config::ConfigError&) {
  }
  return 0;
}
