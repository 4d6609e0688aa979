// The study's runs (docs/study.md): one closed-loop run per mode finishes with its sub-tasks in
// order and adding up to the total, without contact or missed intrusion; the robot programs keep
// the cell's speed limit; the operator's draws depend on the seed alone; and `cellguard study`
// writes the study for one seed of every mode.
#include "app/study/study_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/sim/scripted_trajectory.hpp"
#include "app/sim/simulator.hpp"

namespace cellguard::study {
namespace {

RunResult runOnce(Mode mode, int seed = 1) {
  RunSpec spec;
  spec.mode = mode;
  spec.seed = seed;
  return runAssembly(spec, OperatorModel{});
}

void expectSound(const RunResult& r) {
  ASSERT_TRUE(r.finished) << r.failure;
  double sum = 0.0;
  for (double t : r.task_s) {
    EXPECT_GT(t, 5.0);
    sum += t;
  }
  EXPECT_NEAR(sum, r.total_time_s, 1e-6);
  EXPECT_LE(r.idle_time_s + r.robot_moving_s, r.total_time_s + 0.05);
  EXPECT_EQ(r.contacts, 0);
  EXPECT_EQ(r.missed_intrusions, 0);
}

// Fenced: the operator is at the switch, 4 m out, whenever the robot moves, and does Task 4 by
// hand; shared_ideal: the robot fetches ahead, so Tasks 2 and 4 take less time, and the robot
// stands idle for less of the run; the operator's own tasks (1, 3, 5) take the same time.
TEST(StudyRun, FencedKeepsTheOperatorAwayAndSharingSavesTheRobotsWaits) {
  const RunResult fenced = runOnce(Mode::kFenced);
  const RunResult ideal = runOnce(Mode::kSharedIdeal);
  expectSound(fenced);
  expectSound(ideal);
  EXPECT_GT(fenced.min_distance_m, 3.0);
  EXPECT_EQ(fenced.halts, 0);
  for (int k : {0, 2, 4}) EXPECT_NEAR(ideal.task_s[k], fenced.task_s[k], 1e-6) << "task " << k + 1;
  EXPECT_LT(ideal.task_s[1], fenced.task_s[1] - 5.0);
  EXPECT_LT(ideal.task_s[3], fenced.task_s[3] - 3.0);
  EXPECT_LT(ideal.idle_time_s, 0.8 * fenced.idle_time_s);
  EXPECT_GE(ideal.restarts, 1);  // the start-up ENABLE+GO, and after Task 4's intrusion
  EXPECT_EQ(ideal.false_halts, 0);
}

TEST(StudyRun, TheSameSeedDrawsTheSameOperatorAndAnotherSeedAnother) {
  const OperatorDraws a = drawOperator(OperatorModel{}, 4), b = drawOperator(OperatorModel{}, 4);
  const OperatorDraws c = drawOperator(OperatorModel{}, 5);
  EXPECT_EQ(a.fit_arm, b.fit_arm);
  EXPECT_EQ(a.notice, b.notice);
  EXPECT_NE(a.fit_arm, c.fit_arm);
  EXPECT_NE(a.walk_speed, c.walk_speed);
  // Log-normal work times around their medians.
  double log_sum = 0.0;
  int n = 0;
  for (int seed = 1; seed <= 200; ++seed)
    for (double v : drawOperator(OperatorModel{}, static_cast<std::uint64_t>(seed)).fit_arm) {
      log_sum += std::log(v / OperatorModel{}.fit_rocker_arm.median);
      ++n;
    }
  EXPECT_NEAR(log_sum / n, 0.0, 0.03);
}

// Every segment of every mode's program, played by the simulator, keeps every control point and
// load corner within speed_scale × max_tool_speed (1 % for the finite differences).
TEST(StudyRun, TheRobotProgramsKeepTheCellsSpeedLimit) {
  for (Mode mode : {Mode::kFenced, Mode::kSharedIdeal}) {
    for (double scale : {0.5, 1.0}) {
      RunSpec spec;
      spec.mode = mode;
      spec.speed_scale = scale;
      AssemblyLayout layout;
      const config::ScenarioConfig s = studyScenario(spec, layout);
      const double limit = scale * s.cell.separation.max_tool_speed;
      const geometry::RobotModel model(s.cell.robot);
      const sim::RobotMotionConfig m = sim::resolveTrajectory(s, model);
      geometry::JointVector prev = m.start;
      for (size_t i = 0; i < m.waypoints.size(); ++i) {
        const sim::Waypoint& w = m.waypoints[i];
        const double t = segmentTime(model, prev, w.q, nullptr, limit, 0.25);
        EXPECT_LE(t, w.duration + 1e-9);  // loaded segments are timed for the load: longer
        // Peak speed of the nominal trapezoid: the largest |dp/ds| over (1 - f) T.
        double worst = 0.0;
        for (int k = 1; k <= 200; ++k) {
          auto at = [&](double u) {
            geometry::JointVector q;
            for (size_t j = 0; j < 6; ++j) q[j] = prev[j] + u * (w.q[j] - prev[j]);
            return model.bodyAt(q).controlPoints();
          };
          const auto p0 = at((k - 1) / 200.0), p1 = at(k / 200.0);
          for (size_t j = 0; j < p0.size(); ++j)
            worst = std::max(worst, (p1[j] - p0[j]).norm() * 200.0 / (0.75 * w.duration));
        }
        EXPECT_LE(worst, limit * 1.01) << modeName(mode) << " scale " << scale << " segment " << i;
        prev = w.q;
      }
    }
  }
}

// The command, on one seed of each mode (the shared run renders and monitors about 150 s):
// study.json has the keys, every run finished without contact or missed intrusion, and
// the files are there.
TEST(StudyCommand, WritesTheStudyForOneSeedOfEveryMode) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("cellguard_study_cmd_" + std::to_string(getpid()));
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(CELLGUARD_EXE) + " study --seeds 1 --sensitivity-seeds 0 " +
                          "--jobs 2 --out " + out.string() + " > " + (out.string() + ".log") +
                          " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"study.json", "study.md", "study.html", "total_idle.png", "subtasks.png",
                        "ratios.png", "sensitivity.png"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  std::ifstream in(out / "study.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* mode : {"fenced", "shared", "shared_ideal"}) {
    const auto& m = j.at("modes").at(mode);
    EXPECT_EQ(m.at("finished").get<int>(), 1) << mode;
    EXPECT_EQ(m.at("contacts").get<int>(), 0) << mode;
    EXPECT_EQ(m.at("missed_intrusions").get<int>(), 0) << mode;
    EXPECT_GT(m.at("total_time_s").at("mean").get<double>(), 60.0) << mode;
    EXPECT_TRUE(m.at("idle_time_s").contains("sd")) << mode;
  }
  for (const char* mode : {"shared", "shared_ideal"}) {
    EXPECT_LT(j.at("ratios").at(mode).at("total").get<double>(), 1.0) << mode;
    EXPECT_LT(j.at("ratios").at(mode).at("idle").get<double>(), 1.0) << mode;
  }
  EXPECT_TRUE(std::filesystem::exists(out / "runs" / "nominal_shared_seed1" / "events.jsonl"));
  std::filesystem::remove_all(out);
  std::filesystem::remove(out.string() + ".log");
}

}  // namespace
}  // namespace cellguard::study
