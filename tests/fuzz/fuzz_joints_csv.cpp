// Fuzzes readJoints() (joints.csv, app/dataset/dataset_reader.cpp).
#include <cmath>

#include "tests/fuzz/fuzz_csv_common.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

CELLGUARD_FUZZ_TARGET(joints_csv) {
  using namespace cellguard;
  const auto path = fuzz::scratchFile("joints.csv", data, size);
  try {
    std::vector<dataset::InputIssue> issues;
    const auto joints = dataset::readJoints(path, issues);
    fuzz::checkIssues(issues, path);
    // What reads is usable: finite, valid, in increasing time.
    for (size_t k = 0; k < joints.size(); ++k) {
      if (!joints[k].valid || !std::isfinite(joints[k].timestamp)) std::abort();
      if (k > 0 && !(joints[k].timestamp > joints[k - 1].timestamp)) std::abort();
    }
  } catch (const dataset::InputError& e) {
    fuzz::checkNamesFile(e.what(), path);
  }
  return 0;
}
