#include "app/study/study_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cellguard::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(StudyStatsTest, OneToFiveByHand) {
  const Summary s = summarise({1, 2, 3, 4, 5});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.sd, 1.5811388, 1e-6);  // sqrt(10 / 4)
  // 3 ± 2.7764 · 1.5811 / √5 = 3 ± 1.9632
  EXPECT_NEAR(s.ci_low, 1.0368, 1e-3);
  EXPECT_NEAR(s.ci_high, 4.9632, 1e-3);
}

TEST(StudyStatsTest, NonFiniteValuesAreSkipped) {
  const Summary s = summarise({1, kNaN, 3, kInf});
  EXPECT_EQ(s.n, 2);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_NEAR(s.sd, std::sqrt(2.0), 1e-12);
  // t(0.975, 1) = 12.706; sd / √n = 1.
  EXPECT_NEAR(s.ci_low, 2.0 - 12.7062, 1e-4);
  EXPECT_NEAR(s.ci_high, 2.0 + 12.7062, 1e-4);
}

TEST(StudyStatsTest, OneValueHasNoSpreadAndNoInterval) {
  const Summary s = summarise({7.5, kNaN});
  EXPECT_EQ(s.n, 1);
  EXPECT_DOUBLE_EQ(s.mean, 7.5);
  EXPECT_DOUBLE_EQ(s.sd, 0.0);
  EXPECT_TRUE(std::isnan(s.ci_low));
  EXPECT_TRUE(std::isnan(s.ci_high));
}

TEST(StudyStatsTest, NoValueGivesNaN) {
  for (const auto& v : {std::vector<double>{}, std::vector<double>{kNaN, kNaN}}) {
    const Summary s = summarise(v);
    EXPECT_EQ(s.n, 0);
    EXPECT_TRUE(std::isnan(s.mean));
    EXPECT_TRUE(std::isnan(s.sd));
    EXPECT_TRUE(std::isnan(s.ci_low));
  }
}

TEST(StudyStatsTest, StudentTable) {
  EXPECT_NEAR(tQuantile975(1), 12.706, 1e-3);
  EXPECT_NEAR(tQuantile975(4), 2.776, 1e-3);
  EXPECT_NEAR(tQuantile975(9), 2.262, 1e-3);
  EXPECT_NEAR(tQuantile975(30), 2.042, 1e-3);
  EXPECT_DOUBLE_EQ(tQuantile975(31), 1.96);
  EXPECT_DOUBLE_EQ(tQuantile975(1000), 1.96);
  EXPECT_TRUE(std::isnan(tQuantile975(0)));
  // Decreasing towards the normal's quantile.
  for (int dof = 1; dof < 31; ++dof) EXPECT_GT(tQuantile975(dof), tQuantile975(dof + 1));
}

TEST(StudyStatsTest, TenValuesUseNineDegreesOfFreedom) {
  std::vector<double> v;
  for (int k = 1; k <= 10; ++k) v.push_back(k);
  const Summary s = summarise(v);
  EXPECT_DOUBLE_EQ(s.mean, 5.5);
  EXPECT_NEAR(s.sd, 3.0276504, 1e-6);
  EXPECT_NEAR(s.ci_high - s.mean, 2.2622 * 3.0276504 / std::sqrt(10.0), 1e-4);
}

TEST(StudyStatsTest, Ratio) {
  EXPECT_DOUBLE_EQ(ratio(3, 4), 0.75);
  EXPECT_TRUE(std::isnan(ratio(3, 0)));
  EXPECT_TRUE(std::isnan(ratio(kNaN, 4)));
  EXPECT_TRUE(std::isnan(ratio(3, kInf)));
}

TEST(StudyStatsTest, PairedRatiosMatchSeeds) {
  const std::vector<SeedValue> shared = {{3, 30}, {1, 8}, {2, 18}, {4, 40}, {5, kNaN}};
  const std::vector<SeedValue> fenced = {{1, 10}, {2, 20}, {3, 40}, {5, 50}, {3, 99}};
  const std::vector<double> r = pairedRatios(shared, fenced);
  ASSERT_EQ(r.size(), 3u);  // seed 4 has no partner, seed 5 no value
  EXPECT_DOUBLE_EQ(r[0], 0.75);
  EXPECT_DOUBLE_EQ(r[1], 0.8);
  EXPECT_DOUBLE_EQ(r[2], 0.9);
  EXPECT_TRUE(pairedRatios({{1, 5}}, {{1, 0}}).empty());
}

}  // namespace
}  // namespace cellguard::study
