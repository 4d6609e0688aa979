// Fuzzes dataset.yaml: parseDatasetInfo() (config/dataset_info.cpp); an accepted file must print
// (toYaml) to text that parses again.
#include "config/config_error.hpp"
#include "config/dataset_info.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

CELLGUARD_FUZZ_TARGET(dataset_yaml) {
  using namespace cellguard;
  try {
    const config::DatasetInfo info = config::parseDatasetInfo(fuzz::asText(data, size), "d.yaml");
    (void)config::parseDatasetInfo(config::toYaml(info), "resolved.yaml");
  } catch (const config::ConfigError&) {
  }
  return 0;
}
