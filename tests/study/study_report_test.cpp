#include "app/study/study_report.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/study/study_fixture.hpp"

namespace cellguard::study {
namespace {

using nlohmann::json;

TEST(StudyJsonTest, ModesOverTheNominalRuns) {
  const json j = studyJson(test::knownStudy());
  const json& f = j.at("modes").at("fenced");
  EXPECT_EQ(f.at("runs"), 3);
  EXPECT_EQ(f.at("finished"), 3);
  EXPECT_DOUBLE_EQ(f.at("total_time_s").at("mean").get<double>(), 110.0);
  EXPECT_DOUBLE_EQ(f.at("total_time_s").at("sd").get<double>(), 10.0);
  EXPECT_EQ(f.at("total_time_s").at("n"), 3);
  // 110 ± 4.3027 · 10 / √3
  EXPECT_NEAR(f.at("total_time_s").at("ci95").at(0).get<double>(), 85.158, 1e-3);
  EXPECT_NEAR(f.at("total_time_s").at("ci95").at(1).get<double>(), 134.842, 1e-3);
  EXPECT_DOUBLE_EQ(f.at("idle_time_s").at("mean").get<double>(), 60.0);
  EXPECT_DOUBLE_EQ(f.at("robot_moving_s").at("mean").get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(f.at("robot_moving_s").at("sd").get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(f.at("tasks_s").at("task1").at("mean").get<double>(), 12.0);
  EXPECT_DOUBLE_EQ(f.at("tasks_s").at("task1").at("sd").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(f.at("tasks_s").at("task5").at("mean").get<double>(), 50.0);
  EXPECT_TRUE(f.at("min_distance_m").is_null());  // no finite distance in any run
  EXPECT_EQ(f.at("halts"), 0);
  EXPECT_EQ(j.at("modes").size(), 3u);
  EXPECT_TRUE(j.at("modes").contains("shared_ideal"));
}

TEST(StudyJsonTest, UnfinishedRunsLeaveTheTimesButCountEverywhereElse) {
  const json s = studyJson(test::knownStudy()).at("modes").at("shared");
  EXPECT_EQ(s.at("runs"), 3);
  EXPECT_EQ(s.at("finished"), 2);
  EXPECT_EQ(s.at("total_time_s").at("n"), 2);
  EXPECT_DOUBLE_EQ(s.at("total_time_s").at("mean").get<double>(), 89.5);
  EXPECT_NEAR(s.at("total_time_s").at("sd").get<double>(), 13.43503, 1e-5);
  EXPECT_DOUBLE_EQ(s.at("idle_time_s").at("mean").get<double>(), 22.0);
  EXPECT_DOUBLE_EQ(s.at("robot_moving_s").at("mean").get<double>(), 67.5);
  // Sub-tasks over every run that reached them: task 1 of all three, task 5 of two.
  EXPECT_DOUBLE_EQ(s.at("tasks_s").at("task1").at("mean").get<double>(), 16.0);
  EXPECT_NEAR(s.at("tasks_s").at("task1").at("sd").get<double>(), std::sqrt(148.0), 1e-9);
  EXPECT_DOUBLE_EQ(s.at("tasks_s").at("task5").at("mean").get<double>(), 6.0);
  EXPECT_NEAR(s.at("tasks_s").at("task5").at("sd").get<double>(), std::sqrt(2.0), 1e-9);
  EXPECT_EQ(s.at("halts"), 9);
  EXPECT_EQ(s.at("confirm_requests"), 2);
  EXPECT_EQ(s.at("restarts"), 6);
  EXPECT_EQ(s.at("intrusions"), 9);
  EXPECT_EQ(s.at("missed_intrusions"), 1);
  EXPECT_EQ(s.at("false_halts"), 1);
  EXPECT_EQ(s.at("contacts"), 1);
  EXPECT_DOUBLE_EQ(s.at("min_distance_m").get<double>(), 0.25);  // inf skipped
}

TEST(StudyJsonTest, RatiosOfMeansAndPairedPerSeedRatios) {
  const json j = studyJson(test::knownStudy());
  const json& s = j.at("ratios").at("shared");
  EXPECT_NEAR(s.at("total").get<double>(), 89.5 / 110, 1e-12);
  EXPECT_NEAR(s.at("idle").get<double>(), 22.0 / 60, 1e-12);
  // Seed 3 did not finish in shared: seeds 1 and 2 pair, 80/100 and 99/110.
  const json& t = s.at("per_seed").at("total");
  EXPECT_NEAR(t.at("mean").get<double>(), 0.85, 1e-12);
  EXPECT_NEAR(t.at("ci95").at(0).get<double>(), 0.85 - 0.63531, 1e-4);
  EXPECT_NEAR(t.at("ci95").at(1).get<double>(), 0.85 + 0.63531, 1e-4);
  const json& i = s.at("per_seed").at("idle");
  EXPECT_NEAR(i.at("mean").get<double>(), 0.4, 1e-12);
  EXPECT_NEAR(i.at("ci95").at(0).get<double>(), 0.4, 1e-12);
  const json& ideal = j.at("ratios").at("shared_ideal");
  EXPECT_NEAR(ideal.at("total").get<double>(), 0.7, 1e-12);
  EXPECT_NEAR(ideal.at("idle").get<double>(), 19.0 / 60, 1e-12);
  EXPECT_NEAR(ideal.at("per_seed").at("total").at("mean").get<double>(),
              (0.75 + 0.7 + 79.0 / 120) / 3, 1e-12);
  EXPECT_FALSE(j.at("ratios").contains("fenced"));
  EXPECT_EQ(j.at("paper").at("ratios").at("total"), json::array({0.76, 0.79}));
  EXPECT_EQ(j.at("paper").at("ratios").at("idle"), json::array({0.36, 0.43}));
}

TEST(StudyJsonTest, SpeedSweepIsAscendingAndUsesTheSameSeeds) {
  const json sweep = studyJson(test::knownStudy()).at("sensitivity").at("robot_speed");
  ASSERT_EQ(sweep.size(), 3u);
  EXPECT_DOUBLE_EQ(sweep[0].at("scale").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(sweep[1].at("scale").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(sweep[2].at("scale").get<double>(), 1.5);
  // Speed 0.5: seeds 1 and 2 only (seed 3's 1000 s would show).
  EXPECT_DOUBLE_EQ(sweep[0].at("total_time_s").at("fenced").get<double>(), 210.0);
  EXPECT_DOUBLE_EQ(sweep[0].at("idle_time_s").at("fenced").get<double>(), 105.0);
  EXPECT_NEAR(sweep[0].at("ratios").at("shared").at("total").get<double>(), 152.0 / 210, 1e-12);
  EXPECT_NEAR(sweep[0].at("ratios").at("shared_ideal").at("idle").get<double>(), 142.0 / 210,
              1e-12);
  // Scale 1: the nominal runs of seeds 1 and 2; the "repeat" of fenced's seed 1 loses.
  EXPECT_DOUBLE_EQ(sweep[1].at("total_time_s").at("fenced").get<double>(), 105.0);
  EXPECT_DOUBLE_EQ(sweep[1].at("total_time_s").at("shared").get<double>(), 89.5);
  EXPECT_NEAR(sweep[1].at("ratios").at("shared").at("total").get<double>(), 89.5 / 105, 1e-12);
  EXPECT_NEAR(sweep[1].at("ratios").at("shared_ideal").at("idle").get<double>(), 18.5 / 55, 1e-12);
  // Speed 1.5 has no shared_ideal runs: null, not 0.
  EXPECT_TRUE(sweep[2].at("total_time_s").at("shared_ideal").is_null());
  EXPECT_TRUE(sweep[2].at("ratios").at("shared_ideal").at("total").is_null());
  EXPECT_NEAR(sweep[2].at("ratios").at("shared").at("total").get<double>(), 62.0 / 80, 1e-12);
  EXPECT_FALSE(sweep[0].at("ratios").contains("fenced"));
}

TEST(StudyJsonTest, DangerMarginSweepAtSpeedOne) {
  const json sweep = studyJson(test::knownStudy()).at("sensitivity").at("danger_margin");
  ASSERT_EQ(sweep.size(), 2u);
  EXPECT_DOUBLE_EQ(sweep[0].at("margin_m").get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(sweep[1].at("margin_m").get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(sweep[0].at("total_time_s").at("fenced").get<double>(), 100.0);
  EXPECT_NEAR(sweep[0].at("ratios").at("shared").at("total").get<double>(), 0.71, 1e-12);
  EXPECT_NEAR(sweep[0].at("ratios").at("shared_ideal").at("total").get<double>(), 0.65, 1e-12);
  // The nominal Δω is the same point as speed scale 1.
  EXPECT_DOUBLE_EQ(sweep[1].at("total_time_s").at("fenced").get<double>(), 105.0);
  EXPECT_DOUBLE_EQ(sweep[1].at("total_time_s").at("shared_ideal").get<double>(), 76.0);
}

TEST(StudyJsonTest, RunsAndInfo) {
  const StudyResult study = test::knownStudy();
  const json j = studyJson(study);
  ASSERT_EQ(j.at("runs").size(), study.runs.size());
  const json& r = j.at("runs").at(5);  // shared, seed 3, stalled
  EXPECT_EQ(r.at("mode"), "shared");
  EXPECT_EQ(r.at("seed"), 3);
  EXPECT_EQ(r.at("variant"), "nominal");
  EXPECT_EQ(r.at("finished"), false);
  EXPECT_EQ(r.at("failure"), "stalled in HALT");
  EXPECT_DOUBLE_EQ(r.at("total_time_s").get<double>(), 500.0);
  ASSERT_EQ(r.at("task_s").size(), 5u);
  EXPECT_DOUBLE_EQ(r.at("task_s").at(0).get<double>(), 30.0);
  EXPECT_TRUE(r.at("task_s").at(4).is_null());
  EXPECT_TRUE(r.at("min_distance_m").is_null());  // infinity
  EXPECT_EQ(r.at("halts"), 4);
  EXPECT_EQ(r.at("frames"), 1000);
  for (const char* key :
       {"robot_speed_scale", "danger_margin_m", "idle_time_s", "robot_moving_s", "confirm_requests",
        "restarts", "intrusions", "missed_intrusions", "false_halts", "contacts", "wall_s"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  EXPECT_EQ(j.at("runs").at(0).at("mode"), "fenced");
  const json& info = j.at("info");
  EXPECT_EQ(info.at("seeds"), 3);
  EXPECT_EQ(info.at("sensitivity_seeds"), 2);
  EXPECT_EQ(info.at("speed_scales"), json::array({1.5, 0.5, 1.0}));
  EXPECT_EQ(info.at("danger_margins"), json::array({0.1, 0.05}));
  EXPECT_DOUBLE_EQ(info.at("nominal_danger_margin").get<double>(), 0.1);
  EXPECT_EQ(info.at("cell"), "config/cell.yaml");
  EXPECT_EQ(info.at("version"), "0.1.0");
  EXPECT_DOUBLE_EQ(info.at("wall_s").get<double>(), 42.0);
  EXPECT_EQ(j.size(), 6u);  // modes, ratios, paper, sensitivity, runs, info
}

TEST(StudyJsonTest, EmptyStudyIsAllNull) {
  const json j = studyJson(StudyResult{});
  const json& f = j.at("modes").at("fenced");
  EXPECT_EQ(f.at("runs"), 0);
  EXPECT_TRUE(f.at("total_time_s").at("mean").is_null());
  EXPECT_TRUE(f.at("total_time_s").at("ci95").at(0).is_null());
  EXPECT_EQ(f.at("total_time_s").at("n"), 0);
  EXPECT_TRUE(j.at("ratios").at("shared").at("total").is_null());
  EXPECT_TRUE(j.at("ratios").at("shared").at("per_seed").at("idle").at("mean").is_null());
  EXPECT_TRUE(j.at("sensitivity").at("robot_speed").empty());
  EXPECT_TRUE(j.at("runs").empty());
  EXPECT_NE(j.dump().find("null"), std::string::npos);
  EXPECT_EQ(j.dump().find("NaN"), std::string::npos);
}

TEST(StudyTableTest, TimesRatiosPaperRangesAndSweeps) {
  const std::string t = studyTable(test::knownStudy());
  for (const char* part : {"0.76–0.79",
                           "0.36–0.43",
                           "fenced",
                           "shared_ideal",
                           "110.0 ± 10.0",
                           "[85.2, 134.8]",
                           "89.5 ± 13.4",
                           "0.814",
                           "0.367",
                           "0.850 [0.215, 1.485]",
                           "Task 1: 8 rocker arms (H)",
                           "16.0 ± 12.2",
                           "total time [s]",
                           "min distance [m]",
                           "0.250",
                           "speed scale",
                           "Δω [m]",
                           "seeds 1, 2",
                           "0.852",
                           "0.775",
                           "0.710",
                           "config/cell.yaml"}) {
    EXPECT_NE(t.find(part), std::string::npos) << part << "\n" << t;
  }
  // Every row of a table has as many cells as its header.
  size_t bars_header = 0;
  for (size_t start = 0, end; (end = t.find('\n', start)) != std::string::npos; start = end + 1) {
    const std::string line = t.substr(start, end - start);
    if (line.empty() || line[0] != '|') {
      bars_header = 0;
      continue;
    }
    const size_t bars = static_cast<size_t>(std::count(line.begin(), line.end(), '|'));
    if (bars_header == 0) bars_header = bars;
    EXPECT_EQ(bars, bars_header) << line;
  }
}

TEST(StudyTableTest, MissingDataIsADash) {
  const std::string t = studyTable(StudyResult{});
  const size_t row = t.find("| fenced ");
  ASSERT_NE(row, std::string::npos);
  const std::string line = t.substr(row, t.find('\n', row) - row);
  EXPECT_NE(line.find("| –"), std::string::npos) << line;
  EXPECT_EQ(t.find("– –"), std::string::npos) << t;
  EXPECT_EQ(t.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace cellguard::study
