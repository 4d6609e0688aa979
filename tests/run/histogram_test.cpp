// The constant-memory statistics of long runs agree with the exact ones.
#include "app/run/histogram.hpp"

#include <gtest/gtest.h>

#include <random>

#include "app/run/summary.hpp"

namespace cellguard::run {
namespace {

TEST(Histogram, PercentilesNeverUnderstateAndStayWithinOneBin) {
  std::mt19937 rng(7);
  std::lognormal_distribution<double> d(0.0, 0.5);
  Histogram h(0.001, 100.0);
  std::vector<double> values;
  for (int i = 0; i < 20000; ++i) {
    values.push_back(d(rng));
    h.add(values.back());
  }
  const Stats exact = stats(values);
  const Stats approx = h.stats();
  EXPECT_GE(approx.median, exact.median - 1e-12);
  EXPECT_LE(approx.median, exact.median + 0.001);
  EXPECT_GE(approx.p99, exact.p99 - 1e-12);
  EXPECT_LE(approx.p99, exact.p99 + 0.001);
  EXPECT_DOUBLE_EQ(approx.max, exact.max);
}

TEST(Histogram, OverflowCountsAtTheLimitAndEmptyIsZero) {
  Histogram h(1.0, 10.0);
  EXPECT_EQ(h.stats().median, 0.0);
  h.add(500.0);
  EXPECT_EQ(h.quantile(0.5), 10.0);
  EXPECT_EQ(h.stats().max, 500.0);
}

TEST(RunningSummary, MatchesSummariseOnTheSameRecords) {
  using perception::SafetyState;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> state(0, 4), coin(0, 9);
  std::vector<FrameRecord> records;
  RunningSummary running(1.0 / 30);
  double t = 0.0;
  for (int i = 0; i < 5000; ++i) {
    FrameRecord r;
    r.index = static_cast<std::uint64_t>(i);
    t += coin(rng) == 0 ? 0.1 : 1.0 / 30;  // some gaps
    r.timestamp = t;
    r.skipped = coin(rng) == 1;
    r.evaluated = !r.skipped && coin(rng) != 2;
    r.state = static_cast<SafetyState>(state(rng));
    r.times.total = 500.0 + 100.0 * coin(rng);
    records.push_back(r);
    running.add(r);
  }
  RunSummary exact, approx;
  summarise(records, 1.0 / 30, exact);
  running.fill(approx);
  EXPECT_EQ(approx.frames, exact.frames);
  EXPECT_EQ(approx.evaluated, exact.evaluated);
  EXPECT_EQ(approx.skipped, exact.skipped);
  EXPECT_NEAR(approx.halt_time_s, exact.halt_time_s, 1e-9);
  EXPECT_NEAR(approx.duration_s, exact.duration_s, 1e-9);
  EXPECT_NEAR(approx.idle_fraction, exact.idle_fraction, 1e-9);
  EXPECT_NEAR(approx.timing_ms.median, exact.timing_ms.median, 0.001);
  EXPECT_NEAR(approx.timing_ms.p99, exact.timing_ms.p99, 0.001);
}

}  // namespace
}  // namespace cellguard::run
