// Fuzzes readLiveInputs() (live_inputs.csv of a live recording, app/dataset/live_inputs.cpp).
#include <cstdlib>

#include "app/dataset/live_inputs.hpp"
#include "tests/fuzz/fuzz_csv_common.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

CELLGUARD_FUZZ_TARGET(live_inputs_csv) {
  using namespace cellguard;
  const auto path = fuzz::scratchFile("live_inputs.csv", data, size);
  try {
    const auto inputs = dataset::readLiveInputs(path);
    for (size_t k = 1; k < inputs.size(); ++k) {
      if (inputs[k].after_frame < inputs[k - 1].after_frame) std::abort();
    }
  } catch (const dataset::InputError& e) {
    fuzz::checkNamesFile(e.what(), path);
  }
  return 0;
}
