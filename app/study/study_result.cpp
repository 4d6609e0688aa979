#include "app/study/study_result.hpp"

namespace cellguard::study {

const char* modeName(Mode mode) {
  switch (mode) {
    case Mode::kFenced:
      return "fenced";
    case Mode::kShared:
      return "shared";
    case Mode::kSharedIdeal:
      return "shared_ideal";
  }
  return "unknown";
}

const char* taskLabel(int task) {
  static const char* const kLabels[kTaskCount] = {
      "Task 1: 8 rocker arms (H)",  "Task 2: motor frame (R)",       "Task 3: 4 frame screws (H)",
      "Task 4: rocker shaft (R+H)", "Task 5: nuts on the shaft (H)",
  };
  if (task < 0 || task >= kTaskCount) return "unknown task";
  return kLabels[task];
}

}  // namespace cellguard::study
