#include "app/run/scenario_run.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/run/run_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::run {
namespace {

// approaches.yaml in closed loop with the monitor, through the safety chain (0.111 s from a frame
// to the robot, 0.5 s of braking): the monitor halts every approach and the operator restarts the
// robot after each. Figures measured with the reference cell's 0.25 m danger ring; zone sizing
// must bring the contact to 0 (the hand coming down from above reaches the arm at the end of
// its braking ramp, 18 frames after the halt).
TEST(ScenarioRunTest, ApproachesUnderTheMonitorHaltEveryApproach) {
  ScenarioRunOptions o;
  o.runner.out = test::freshDir("approaches_out");
  o.runner.video = false;
  o.runner.progress = false;
  const ScenarioResult r = runScenario(test::sourcePath("datasets/scenarios/approaches.yaml"), o);
  EXPECT_EQ(r.mode, "closed_loop");
  EXPECT_EQ(r.summary.halts, 8);  // one per approach
  ASSERT_TRUE(r.summary.truth.has_value());
  const TruthMetrics& t = *r.summary.truth;
  EXPECT_EQ(t.missed_intrusions, 0);
  EXPECT_EQ(t.intrusions, 6);  // two approaches halted before the body overlapped 25 cells
  EXPECT_EQ(t.delay_max, 0.0);
  // Conservative halts on legs below the table-top height over the floor beyond the front edge,
  // while the robot was halted anyway.
  EXPECT_EQ(t.false_halts, 2);
  ASSERT_TRUE(t.contacts.has_value());
  EXPECT_EQ(*t.contacts, 1);
  EXPECT_EQ(t.contact_at, (std::vector<std::uint64_t>{845}));
  ASSERT_EQ(t.distance_after_halt.size(), 8u);
  EXPECT_EQ(t.min_distance_after_halt, 0.0);
  // sim_truth.csv: a header and one row per frame.
  EXPECT_EQ(test::readLines(o.runner.out / "sim_truth.csv").size(), 1u + r.frames_simulated);
}

}  // namespace
}  // namespace cellguard::run
