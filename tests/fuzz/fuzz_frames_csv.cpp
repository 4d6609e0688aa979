// Fuzzes frames.csv through listDataset() (app/dataset/dataset_reader.cpp) in a dataset folder
// whose dataset.yaml is fixed: the listing `cellguard process` makes first.
#include "tests/fuzz/fuzz_csv_common.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

CELLGUARD_FUZZ_TARGET(frames_csv) {
  using namespace cellguard;
  static const std::filesystem::path dir = [] {
    const auto d = fuzz::scratchDir("frames_csv");
    fuzz::writeText(d / "dataset.yaml",
                    "name: fuzz\ncameras:\n  - {name: cam, width: 4, height: 3, rate_hz: 30}\n"
                    "frame_count: 3\n");
    return d;
  }();
  const auto csv = fuzz::scratchFile("frames_csv/frames.csv", data, size);
  try {
    const dataset::DatasetListing d = dataset::listDataset(dir);
    fuzz::checkIssues(d.issues, csv);
  } catch (const dataset::InputError& e) {
    fuzz::checkNamesFile(e.what(), csv);
  }
  return 0;
}
