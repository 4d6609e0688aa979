#include "app/run/scenario_run.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/run/run_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::run {
namespace {

// approaches.yaml in closed loop with the monitor, through the cell's safety chain (0.111 s from a
// frame to the robot, then a 0.25 s stopping ramp): the monitor halts every approach, the operator
// restarts the robot after each, and nobody touches the moving arm. Figures measured with the
// sized zone (ω + Δω = 0.80 m, docs/separation.md).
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
  EXPECT_EQ(t.intrusions, 8);  // every approach overlaps the zone by the detection capability
  EXPECT_EQ(t.missed_intrusions, 0);
  // Seven approaches halt in the frame the truth's intrusion begins. The hand from above (5) is
  // seen 6 frames (0.2 s) late: raised 1.0 m over the table at y ≈ 1.6 m it is outside the
  // camera's view (60° vertical, the top edge of the view at y = 0.1 + (2.5 − z) tan 30°), and
  // the monitor sees it only once it comes down into the view at y ≈ 1.07 m, z ≈ 0.8 m.
  EXPECT_EQ(t.delay_max, 6.0);
  EXPECT_EQ(t.false_halts, 0);
  ASSERT_TRUE(t.contacts.has_value());
  EXPECT_EQ(*t.contacts, 0);
  EXPECT_TRUE(t.contact_at.empty());
  ASSERT_EQ(t.distance_after_halt.size(), 8u);
  // The closest after a HALT is that late hand from above: 0.12 m, where the operator's reach
  // ends while the arm is still braking.
  EXPECT_GT(t.min_distance_after_halt, 0.10);
  EXPECT_LT(t.min_distance_after_halt, 0.14);
  // sim_truth.csv: a header and one row per frame.
  EXPECT_EQ(test::readLines(o.runner.out / "sim_truth.csv").size(), 1u + r.frames_simulated);
}

}  // namespace
}  // namespace cellguard::run
