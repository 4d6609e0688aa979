#include "app/run/evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace cellguard::run {
namespace {

constexpr double kPeriod = 0.1;

std::vector<TruthSample> truthFrom(const std::string& pattern) {
  std::vector<TruthSample> t;
  for (size_t k = 0; k < pattern.size(); ++k) t.push_back({k, k * kPeriod, pattern[k] == '#'});
  return t;
}

/// 'H' halts with an intrusion, 'h' halts for another reason, '.' clear; '_' not processed.
std::vector<Decision> decisionsFrom(const std::string& pattern, bool moving = true) {
  std::vector<Decision> d;
  for (size_t k = 0; k < pattern.size(); ++k) {
    if (pattern[k] == '_') continue;
    const bool halt = pattern[k] == 'H' || pattern[k] == 'h';
    d.push_back({k, k * kPeriod, halt, pattern[k] == 'H', moving && !halt});
  }
  return d;
}

TEST(EvaluationTest, IntervalsSplitOnClearFrames) {
  const auto iv = intrusionIntervals(truthFrom("..###..#.##"));
  ASSERT_EQ(iv.size(), 3u);
  EXPECT_EQ(iv[0].first, 2u);
  EXPECT_EQ(iv[0].last, 4u);
  EXPECT_EQ(iv[1].first, 7u);
  EXPECT_EQ(iv[2].first, 9u);
  EXPECT_EQ(iv[2].last, 10u);
}

TEST(EvaluationTest, DelayCountsFramesFromIntervalStart) {
  //                       truth:  "..####......###....."
  const auto m = evaluate(decisionsFrom("...HHH.......HH....."), truthFrom("..####......###....."),
                          kPeriod, 2.0);
  EXPECT_EQ(m.intrusions, 2);
  EXPECT_EQ(m.missed_intrusions, 0);
  ASSERT_TRUE(m.delay_median && m.delay_max);
  EXPECT_DOUBLE_EQ(*m.delay_max, 1.0);  // first interval: halted one frame late
  EXPECT_EQ(m.false_halts, 0);
}

TEST(EvaluationTest, MissedIntrusionHasNoHaltInsideIt) {
  const auto m =
      evaluate(decisionsFrom("................"), truthFrom("....###........."), kPeriod, 1.6);
  EXPECT_EQ(m.intrusions, 1);
  EXPECT_EQ(m.missed_intrusions, 1);
  ASSERT_EQ(m.missed_at.size(), 1u);
  EXPECT_EQ(m.missed_at[0], 4u);
  EXPECT_FALSE(m.delay_median.has_value());
}

TEST(EvaluationTest, DroppedFrameInsideIntrusionDelaysDetection) {
  const auto m = evaluate(decisionsFrom("..._HH...."), truthFrom("...###...."), kPeriod, 1.0);
  EXPECT_EQ(m.missed_intrusions, 0);
  EXPECT_DOUBLE_EQ(*m.delay_max, 1.0);
}

TEST(EvaluationTest, FalseHaltWindowIsOneSecondEachSide) {
  // 40 frames at 10 Hz; truth intrusion at frames 10-12; intrusion halts begin at 20
  // (0.8 s after the intrusion ends: inside the window) and at 30 (1.8 s after: false).
  std::string truth(40, '.'), dec(40, '.');
  truth.replace(10, 3, "###");
  dec.replace(10, 3, "HHH");
  dec.replace(20, 2, "HH");
  dec.replace(30, 2, "HH");
  const auto m = evaluate(decisionsFrom(dec), truthFrom(truth), kPeriod, 4.0);
  EXPECT_EQ(m.false_halts, 1);
  ASSERT_EQ(m.false_halt_frames.size(), 1u);
  EXPECT_EQ(m.false_halt_frames[0], 30u);
  EXPECT_DOUBLE_EQ(m.false_halts_per_min, 15.0);
}

TEST(EvaluationTest, FailSafeHaltsAreNotFalseIntrusionHalts) {
  const auto m = evaluate(decisionsFrom("....hhh....."), truthFrom("............"), kPeriod, 1.2);
  EXPECT_EQ(m.false_halts, 0);
}

TEST(EvaluationTest, IdleFractionIsTimeWeighted) {
  // 10 frames, 0.1 s apart; not allowed to move in 3 of them, plus a 0.3 s gap before frame 9
  std::vector<Decision> d = decisionsFrom("..HHH....");
  d.push_back({12, 1.2, false, false, false});
  // timeline: [0, 1.3); idle: frames 2-4 (0.3 s) and frame 12 (0.1 s) → 0.4 / 1.3
  EXPECT_NEAR(idleFraction(d, kPeriod), 0.4 / 1.3, 1e-9);
  EXPECT_DOUBLE_EQ(idleFraction(decisionsFrom("....", false), kPeriod), 1.0);
}

TEST(EvaluationTest, StatsAreNearestRank) {
  std::vector<double> v;
  for (int k = 1; k <= 100; ++k) v.push_back(k);
  const Stats s = stats(v);
  EXPECT_DOUBLE_EQ(s.median, 50);
  EXPECT_DOUBLE_EQ(s.p99, 99);
  EXPECT_DOUBLE_EQ(s.max, 100);
  EXPECT_DOUBLE_EQ(stats({}).max, 0.0);
}

// A HALT onset near a frame where the person only touches Z_d ∪ Z_r (danger_overlap_cells > 0,
// below the person_in_danger capability) is the conservative side, not a false halt; an onset
// with neither in_danger nor touching within ±1 s is false. Touching alone is no intrusion
// interval (nothing can be missed).
TEST(EvaluationTest, HaltsNearATouchingFrameAreNotFalse) {
  // 50 frames at 10 Hz: touching at 10-11; onsets at 5 (0.5 s before), 20 (0.9 s after),
  // 35 (2.4 s after: false) and 45 (false).
  std::vector<TruthSample> truth;
  for (std::uint64_t k = 0; k < 50; ++k)
    truth.push_back({k, k * kPeriod, false, k == 10 || k == 11});
  std::string dec(50, '.');
  dec.replace(5, 2, "HH");
  dec.replace(20, 1, "H");
  dec.replace(35, 2, "HH");
  dec.replace(45, 1, "H");
  const auto m = evaluate(decisionsFrom(dec), truth, kPeriod, 5.0);
  EXPECT_EQ(m.intrusions, 0);
  EXPECT_EQ(m.missed_intrusions, 0);
  EXPECT_EQ(m.false_halts, 2);
  EXPECT_EQ(m.false_halt_frames, (std::vector<std::uint64_t>{35, 45}));
  // Without the touching flags all four onsets are false.
  for (auto& t : truth) t.touching = false;
  EXPECT_EQ(evaluate(decisionsFrom(dec), truth, kPeriod, 5.0).false_halts, 4);
}

// A halt while a scripted sensor fault is active (a bumped camera shifts every edge) is the
// fail-safe at work, not a false halt; the same halt 2 s after the fault ended is false.
TEST(EvaluationTest, HaltsDuringASensorFaultAreNotFalse) {
  std::vector<TruthSample> truth;
  for (std::uint64_t k = 0; k < 50; ++k) {
    truth.push_back({k, k * kPeriod, false, false, k >= 10 && k < 15});
  }
  std::string dec(50, '.');
  dec.replace(12, 2, "HH");
  dec.replace(40, 1, "H");
  const auto m = evaluate(decisionsFrom(dec), truth, kPeriod, 5.0);
  EXPECT_EQ(m.false_halts, 1);
  EXPECT_EQ(m.false_halt_frames, (std::vector<std::uint64_t>{40}));
}

// The window edge for touching frames is the same 1 s as for in_danger: 1.0 s after is inside,
// 1.1 s after is not; a configured window applies to touching too.
TEST(EvaluationTest, TouchingUsesTheFalseHaltWindow) {
  std::vector<TruthSample> truth;
  for (std::uint64_t k = 0; k < 40; ++k) truth.push_back({k, k * kPeriod, false, k == 10});
  const auto at = [&](size_t onset, double window) {
    std::string dec(40, '.');
    dec[onset] = 'H';
    EvaluationConfig config;
    config.false_halt_window_s = window;
    return evaluate(decisionsFrom(dec), truth, kPeriod, 4.0, config).false_halts;
  };
  EXPECT_EQ(at(20, 1.0), 0);  // 1.0 s after
  EXPECT_EQ(at(0, 1.0), 0);   // 1.0 s before
  EXPECT_EQ(at(21, 1.0), 1);  // 1.1 s after
  EXPECT_EQ(at(15, 0.3), 1);  // 0.5 s after, window 0.3 s
}

// Truth with 3-D geometry: '#' contact (distance 0), digits the person's distance in tenths of a
// metre, '.' nobody in the cell.
std::vector<TruthSample> distancesFrom(const std::string& pattern) {
  std::vector<TruthSample> t;
  for (size_t k = 0; k < pattern.size(); ++k) {
    const char c = pattern[k];
    const double d = c == '#'   ? 0.0
                     : c == '.' ? std::numeric_limits<double>::infinity()
                                : (c - '0') / 10.0;
    t.push_back({k, k * kPeriod, false, false, false, c == '#', d});
  }
  return t;
}

/// 'r' RUN, 'H' a halt into HALT, 'w' not allowed to move for another reason (STOP, confirm).
std::vector<Decision> statesFrom(const std::string& pattern) {
  std::vector<Decision> d;
  for (size_t k = 0; k < pattern.size(); ++k) {
    const char c = pattern[k];
    d.push_back({k, k * kPeriod, c == 'H', c == 'H', c == 'r', c == 'H'});
  }
  return d;
}

TEST(EvaluationTest, ContactsCountOnsets) {
  const auto truth = distancesFrom("55##3##1#.#5");
  EXPECT_EQ(contactOnsets(truth), (std::vector<std::uint64_t>{2, 5, 8, 10}));
  const auto m = evaluate(statesFrom("rrrrrrrrrrrr"), truth, kPeriod, 1.2);
  ASSERT_TRUE(m.contacts.has_value());
  EXPECT_EQ(*m.contacts, 4);
  EXPECT_EQ(m.contact_at, (std::vector<std::uint64_t>{2, 5, 8, 10}));
  // A gap in the frame numbers (a dropped truth frame) ends a contact too.
  auto gap = distancesFrom("###");
  gap.erase(gap.begin() + 1);
  EXPECT_EQ(contactOnsets(gap).size(), 2u);
}

// Each HALT's window runs from the HALT to the next decision that lets the robot move; frames
// before the HALT or after the resume do not count, a halt from a state that was not RUN
// (STOP, the start-up HALT) is no new window, and the last window runs to the end.
TEST(EvaluationTest, DistanceAfterEachHaltSpansHaltToResume) {
  //                               0123456789012345678
  const auto truth = distancesFrom("1987654321999999941");
  const auto d = distancesAfterHalts(statesFrom("HHrrHHHrrrwHrrrrHHH"), truth);
  ASSERT_EQ(d.size(), 2u);      // frame 4 and frame 16; frame 0 and frame 11 start from no RUN
  EXPECT_DOUBLE_EQ(d[0], 0.4);  // frames 4-6: 0.6, 0.5, 0.4
  EXPECT_DOUBLE_EQ(d[1], 0.1);  // frames 16-18: 0.9, 0.4, 0.1
  const auto m = evaluate(statesFrom("HHrrHHHrrrwHrrrrHHH"), truth, kPeriod, 1.9);
  ASSERT_TRUE(m.min_distance_after_halt.has_value());
  EXPECT_DOUBLE_EQ(*m.min_distance_after_halt, 0.1);
  // Nobody in the cell after the halt: +infinity, not a number to trust.
  const auto empty = distancesAfterHalts(statesFrom("rrHHr"), distancesFrom("11..1"));
  ASSERT_EQ(empty.size(), 1u);
  EXPECT_TRUE(std::isinf(empty[0]));
}

TEST(EvaluationTest, NoHaltOrNo3DTruthGivesNoDistanceAfterHalt) {
  const auto m = evaluate(statesFrom("rrrrr"), distancesFrom("55#55"), kPeriod, 0.5);
  EXPECT_EQ(m.contacts, 1);
  EXPECT_FALSE(m.min_distance_after_halt.has_value());
  // truth.csv carries no 3-D distance: neither figure is known.
  const auto csv = evaluate(statesFrom("rrHHr"), truthFrom("....."), kPeriod, 0.5);
  EXPECT_FALSE(csv.contacts.has_value());
  EXPECT_FALSE(csv.min_distance_after_halt.has_value());
}

}  // namespace
}  // namespace cellguard::run
