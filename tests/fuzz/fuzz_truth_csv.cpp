// Fuzzes readTruth() (truth.csv, app/dataset/dataset_reader.cpp).
#include "tests/fuzz/fuzz_csv_common.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

CELLGUARD_FUZZ_TARGET(truth_csv) {
  using namespace cellguard;
  const auto path = fuzz::scratchFile("truth.csv", data, size);
  try {
    (void)dataset::readTruth(path);
  } catch (const dataset::InputError& e) {
    fuzz::checkNamesFile(e.what(), path);
  }
  return 0;
}
