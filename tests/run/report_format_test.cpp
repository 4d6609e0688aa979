#include "app/run/report_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "app/run/report_verdict.hpp"

namespace cellguard::run {
namespace {

const std::regex kLongDecimals("\\d+\\.\\d{5,}");

TEST(ReportFormatTest, FixedClampsToFourDecimalsAndDropsTheSignOfZero) {
  EXPECT_EQ(fmt::fixed(42.43333333333332, 1), "42.4");
  EXPECT_EQ(fmt::fixed(1.0 / 3.0, 12), "0.3333");
  EXPECT_EQ(fmt::fixed(2.5, -3), "2");  // round half to even, like printf
  EXPECT_EQ(fmt::fixed(-0.0001, 2), "0.00");
  EXPECT_EQ(fmt::fixed(-1.25, 1), "-1.2");
  EXPECT_EQ(fmt::fixed(std::nan(""), 2), "-");
  EXPECT_EQ(fmt::fixed(INFINITY, 2), "∞");
  EXPECT_EQ(fmt::fixed(-INFINITY, 2), "-∞");
}

TEST(ReportFormatTest, SignificantDigitsWithoutExponentsOrLongTails) {
  EXPECT_EQ(fmt::significant(1.4812), "1.48");
  EXPECT_EQ(fmt::significant(0.012345), "0.0123");
  EXPECT_EQ(fmt::significant(42.433), "42.4");
  EXPECT_EQ(fmt::significant(1234.5), "1234");
  EXPECT_EQ(fmt::significant(9.996), "10.0");
  EXPECT_EQ(fmt::significant(0.99996), "1.00");
  EXPECT_EQ(fmt::significant(0.0000123), "0.0000");
  EXPECT_EQ(fmt::significant(0.0), "0");
  EXPECT_EQ(fmt::significant(-0.0456), "-0.0456");
  EXPECT_EQ(fmt::significant(2.0e9), "2000000000");
}

TEST(ReportFormatTest, NoValueEverPrintsMoreThanFourDecimals) {
  for (double e = -12; e <= 12; e += 0.37) {
    for (double sign : {1.0, -1.0}) {
      const double v = sign * std::pow(10.0, e) * 1.23456789;
      for (const std::string& s : {fmt::significant(v, 6), fmt::withUnit(v, "ms"), fmt::seconds(v),
                                   fmt::percent(v), fmt::fixed(v, 9)}) {
        EXPECT_FALSE(std::regex_search(s, kLongDecimals)) << v << " -> " << s;
        EXPECT_EQ(s.find('e'), std::string::npos) << v << " -> " << s;
      }
    }
  }
}

TEST(ReportFormatTest, UnitsSecondsPercentAndCounts) {
  EXPECT_EQ(fmt::withUnit(1.4812, "ms"), "1.48 ms");
  EXPECT_EQ(fmt::withUnit(INFINITY, "m"), "∞");
  EXPECT_EQ(fmt::seconds(42.43333333333332), "42.4 s");
  EXPECT_EQ(fmt::seconds(0.0333333), "0.0333 s");
  EXPECT_EQ(fmt::seconds(612.4), "612 s (10 min 12 s)");
  EXPECT_EQ(fmt::percent(0.38612), "38.6 %");
  EXPECT_EQ(fmt::percent(1.0), "100.0 %");
  EXPECT_EQ(fmt::count(1, "halt", "halts"), "1 halt");
  EXPECT_EQ(fmt::count(3, "halt", "halts"), "3 halts");
  EXPECT_EQ(fmt::escapeHtml("<a href='x'>&\"</a>"),
            "&lt;a href=&#39;x&#39;&gt;&amp;&quot;&lt;/a&gt;");
}

// Frame n at n / 30 s.
double at30Hz(std::uint64_t f) { return static_cast<double>(f) / 30.0; }

RunSummary withTruth(int intrusions, int missed, std::optional<int> contacts, int false_halts) {
  RunSummary s;
  s.name = "t";
  TruthMetrics t;
  t.intrusions = intrusions;
  t.missed_intrusions = missed;
  for (int k = 0; k < missed; ++k) t.missed_at.push_back(369 + 300 * k);
  t.delay_median = 0.0;
  t.delay_max = 1.0;
  t.contacts = contacts;
  if (contacts) {
    for (int k = 0; k < *contacts; ++k) t.contact_at.push_back(420);
  }
  t.false_halts = false_halts;
  s.truth = t;
  return s;
}

TEST(ReportVerdictTest, SafeRunCountsIntrusionsContactsAndFalseHalts) {
  const Verdict v = verdictOf(withTruth(8, 0, 0, 0), at30Hz);
  EXPECT_EQ(v.level, VerdictLevel::kSafe);
  EXPECT_EQ(v.text,
            "Safe: 8 of 8 intrusions halted, each at most 1 frame after it began, 0 contacts, "
            "0 false halts.");
  // False halts cost time, not safety; without 3-D truth there is no contact count.
  const Verdict f = verdictOf(withTruth(1, 0, std::nullopt, 2), at30Hz);
  EXPECT_EQ(f.level, VerdictLevel::kSafe);
  EXPECT_EQ(f.text, "Safe: 1 of 1 intrusion halted, 1 frame after it began, 2 false halts.");
  RunSummary first = withTruth(3, 0, 0, 0);
  first.truth->delay_max = 0.0;
  EXPECT_EQ(verdictOf(first, at30Hz).text,
            "Safe: 3 of 3 intrusions halted, each in its first frame, 0 contacts, 0 false halts.");
  EXPECT_EQ(verdictOf(withTruth(0, 0, 0, 0), at30Hz).text,
            "Safe: nobody entered the danger zone, 0 contacts, 0 false halts.");
}

TEST(ReportVerdictTest, MissedIntrusionOrContactIsNotSafeAndSaysWhen) {
  const Verdict m = verdictOf(withTruth(8, 1, 0, 0), at30Hz);
  EXPECT_EQ(m.level, VerdictLevel::kNotSafe);
  EXPECT_EQ(m.text,
            "NOT SAFE: 1 missed intrusion at 12.3 s; 7 of 8 intrusions halted, "
            "0 false halts.");
  const Verdict c = verdictOf(withTruth(2, 0, 1, 1), at30Hz);
  EXPECT_EQ(c.level, VerdictLevel::kNotSafe);
  EXPECT_EQ(c.text,
            "NOT SAFE: 1 contact with the moving robot at 14.0 s; 2 of 2 intrusions "
            "halted, 1 false halt.");
  const Verdict many = verdictOf(withTruth(9, 5, 0, 0), at30Hz);
  EXPECT_NE(many.text.find("5 missed intrusions at 12.3 s, 22.3 s, 32.3 s and 2 more"),
            std::string::npos)
      << many.text;
}

TEST(ReportVerdictTest, WithoutTruthSaysWhatTheMonitorDid) {
  RunSummary s;
  s.halts = 3;
  s.halt_time_s = 42.43333333333332;
  s.idle_fraction = 0.3861;
  s.confirm_requests = 1;
  s.button_presses = 5;
  const Verdict v = verdictOf(s, at30Hz);
  EXPECT_EQ(v.level, VerdictLevel::kNoTruth);
  EXPECT_EQ(v.text,
            "No truth to judge safety against: the monitor halted the robot 3 times (42.4 s "
            "halted, robot idle 38.6 %), asked for 1 confirmation, registered 5 button presses "
            "and 0 faults.");
}

TEST(ReportVerdictTest, FiguresCarryUnitsAndLatencyOnlyForLiveRuns) {
  RunSummary s;
  s.duration_s = 110.0;
  s.timing_ms = {1.4812, 2.9, 7.123456};
  auto has = [](const std::vector<Figure>& f, const std::string& name) {
    return std::any_of(f.begin(), f.end(), [&](const Figure& x) { return x.name == name; });
  };
  std::vector<Figure> f = keyFigures(s);
  EXPECT_FALSE(has(f, "Decision latency"));
  for (const Figure& x : f) {
    if (x.name == "Time per frame") {
      EXPECT_EQ(x.value, "median 1.48 ms, p99 2.90 ms, max 7.12 ms");
    }
    if (x.name == "Run length") {
      EXPECT_EQ(x.value, "110 s (1 min 50 s)");
    }
    EXPECT_FALSE(x.meaning.empty()) << x.name;
  }
  s.latency_ms = Stats{0.8, 1.9, 3.0};
  EXPECT_TRUE(has(keyFigures(s), "Decision latency"));
  EXPECT_TRUE(truthFigures(s, 1.0 / 30, at30Hz).empty());
  const std::vector<Figure> t = truthFigures(withTruth(8, 1, std::nullopt, 0), 1.0 / 30, at30Hz);
  EXPECT_FALSE(has(t, "Contacts"));  // no 3-D truth
  EXPECT_TRUE(has(truthFigures(withTruth(8, 1, 0, 0), 1.0 / 30, at30Hz), "Contacts"));
  for (const Figure& x : t) {
    if (x.name == "Missed intrusions") {
      EXPECT_EQ(x.value, "1 (at 12.3 s)");
    }
    if (x.name == "Detection delay") {
      EXPECT_EQ(x.value, "median 0 frames, max 1 frame (33.3 ms)");
    }
  }
}

}  // namespace
}  // namespace cellguard::run
