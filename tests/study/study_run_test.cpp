// One run of the study's engine assembly per mode: each finishes, with its sub-tasks in order and
// adding up to the total, no contact and no missed intrusion.
#include "app/study/study_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace cellguard::study {
namespace {

RunResult runOnce(Mode mode, int seed = 1) {
  RunSpec spec;
  spec.mode = mode;
  spec.seed = seed;
  return runAssembly(spec, OperatorModel{});
}

}  // namespace
void print(const RunResult& r) {
  std::printf(
      "%s seed %d: finished %d (%s) total %.2f idle %.2f moving %.2f halts %d confirms %d "
      "restarts %d intrusions %d missed %d false %d contacts %d min %.3f frames %llu wall "
      "%.1f\n  tasks:",
      modeName(r.mode), r.seed, r.finished, r.failure.c_str(), r.total_time_s, r.idle_time_s,
      r.robot_moving_s, r.halts, r.confirm_requests, r.restarts, r.intrusions, r.missed_intrusions,
      r.false_halts, r.contacts, r.min_distance_m, static_cast<unsigned long long>(r.frames),
      r.wall_s);
  for (double t : r.task_s) std::printf(" %.2f", t);
  std::printf("\n");
}

namespace {
void expectSound(const RunResult& r) {
  print(r);
  ASSERT_TRUE(r.finished) << r.failure;
  double sum = 0.0;
  for (double t : r.task_s) {
    EXPECT_GT(t, 0.0);
    sum += t;
  }
  EXPECT_NEAR(sum, r.total_time_s, 1e-6);
  EXPECT_NEAR(r.idle_time_s + r.robot_moving_s, r.total_time_s, 1.0);
  EXPECT_EQ(r.contacts, 0);
  EXPECT_EQ(r.missed_intrusions, 0);
}

TEST(StudyRun, FencedFinishes) { expectSound(runOnce(Mode::kFenced)); }
TEST(StudyRun, SharedIdealFinishes) { expectSound(runOnce(Mode::kSharedIdeal)); }
TEST(StudyRun, SharedFinishes) { expectSound(runOnce(Mode::kShared)); }

}  // namespace
}  // namespace cellguard::study
