#include "perception/separation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "geometry/ur_stopping.hpp"

namespace cellguard::perception {
namespace {

// The engine cell's figures: a Kinect at 30 Hz, stated stopping limits, d = 40 mm.
SeparationConfig stated() {
  SeparationConfig c;
  c.camera_latency = 0.1;
  c.processing = 0.003;
  c.link_latency = 0.008;
  c.robot_stop_time = 0.15;
  c.robot_stop_distance = 0.06;
  c.max_tool_speed = 0.25;
  c.approach_speed = 1.6;
  c.position_uncertainty = 0.02;
  return c;
}

SeparationInputs inputs() {
  SeparationInputs in;
  in.robot.model = "ur5";
  in.detection.change_threshold = 0.04;
  in.detection.min_change_width = 0.03;
  in.detection.min_cluster_size = 12;
  in.cell_size = 0.01;
  in.frame_period = 1.0 / 30.0;
  in.robot_margin = 0.10;
  in.danger_margin = 0.70;
  return in;
}

double term(const SeparationReport& r, const std::string& prefix) {
  for (const SeparationTerm& t : r.terms)
    if (t.name.rfind(prefix, 0) == 0) return t.value;
  ADD_FAILURE() << "no term " << prefix;
  return NAN;
}

TEST(Separation, HandComputedEngineCell) {
  const SeparationReport r = requiredSeparation(stated(), inputs());
  // T_r = 0.1 + 1/30 + 0.003 + 0.008 = 0.144333 s; T = T_r + 0.15 = 0.294333 s.
  EXPECT_NEAR(r.reaction_time, 0.1443333, 1e-6);
  EXPECT_NEAR(r.total_time, 0.2943333, 1e-6);
  // d = max(τ 40 mm, width 30 mm, disk of 12 cells sqrt(48/π) cm = 39.1 mm) = 40 mm.
  EXPECT_NEAR(r.detection_capability, 0.040, 1e-9);
  // C = 8 (40 − 14) mm = 208 mm.
  EXPECT_NEAR(r.intrusion, 0.208, 1e-9);
  // K = 2.0 gives 0.5887 + 0.208 > 0.5 m, so K = 1.6: 0.470933 + 0.208 = 0.678933 m.
  EXPECT_DOUBLE_EQ(r.approach_speed, 1.6);
  EXPECT_NEAR(term(r, "K·T + C"), 0.6789333, 1e-6);
  // S = 0.678933 + S_s 0.06 + 0.25 × 0.144333 + Z 0.02 = 0.795017 m.
  EXPECT_NEAR(r.required, 0.7950167, 1e-6);
  EXPECT_NEAR(term(r, "S ("), r.required, 1e-12);
  EXPECT_NEAR(r.configured, 0.80, 1e-12);
  EXPECT_TRUE(r.sufficient);
  EXPECT_TRUE(undersizedMessage(r, 0.10, 0.70).empty());
  // The metre terms add up to S.
  double sum = 0.0;
  for (const SeparationTerm& t : r.terms)
    if (t.unit == "m" && t.name.rfind("S (", 0) != 0) sum += t.value;
  EXPECT_NEAR(sum, r.required, 1e-12);
  for (const SeparationTerm& t : r.terms) EXPECT_FALSE(t.source.empty()) << t.name;
}

TEST(Separation, UndersizedNamesTheShortfall) {
  SeparationInputs in = inputs();
  in.danger_margin = 0.05;
  const SeparationReport r = requiredSeparation(stated(), in);
  EXPECT_FALSE(r.sufficient);
  const std::string m = undersizedMessage(r, in.robot_margin, in.danger_margin);
  EXPECT_NE(m.find("0.05 m (+ zones.robot_margin 0.10 m) leaves 0.15 m of the required 0.80 m"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("short by 0.65 m"), std::string::npos) << m;
  EXPECT_NE(m.find("S_s 0.06"), std::string::npos) << m;
}

TEST(Separation, ApproachSpeedRule) {
  double k = 0.0;
  // K = 2000 mm/s while S <= 500 mm, S >= 100 mm.
  EXPECT_NEAR(iso13855Distance(0.1, 0.0, false, 1.6, k), 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(k, 2.0);
  EXPECT_NEAR(iso13855Distance(0.01, 0.0, false, 1.6, k), 0.1, 1e-12);
  // 2.0 × 0.3 = 0.6 > 0.5: recompute with 1.6 → 0.48, raised to the 500 mm floor.
  EXPECT_NEAR(iso13855Distance(0.3, 0.0, false, 1.6, k), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(k, 1.6);
  EXPECT_NEAR(iso13855Distance(0.5, 0.0, false, 1.6, k), 0.8, 1e-12);
  // approach_speed is a floor: 2.0 (hands) keeps K = 2.0 past 500 mm.
  EXPECT_NEAR(iso13855Distance(0.5, 0.0, false, 2.0, k), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(k, 2.0);
  // d > 40 mm: K = 1.6 and C = 850 mm straight away.
  EXPECT_NEAR(iso13855Distance(0.1, 0.85, true, 1.6, k), 1.01, 1e-12);
  EXPECT_DOUBLE_EQ(k, 1.6);
}

TEST(Separation, IntrusionDistance) {
  EXPECT_DOUBLE_EQ(intrusionDistance(0.010), 0.0);  // 8 (d − 14) would be negative
  EXPECT_NEAR(intrusionDistance(0.014), 0.0, 1e-12);
  EXPECT_NEAR(intrusionDistance(0.030), 0.128, 1e-12);
  EXPECT_NEAR(intrusionDistance(0.040), 0.208, 1e-12);
  EXPECT_DOUBLE_EQ(intrusionDistance(0.041), 0.850);
  EXPECT_DOUBLE_EQ(intrusionDistance(0.200), 0.850);
}

TEST(Separation, DetectionCapability) {
  ChangeDetectionConfig d;
  d.change_threshold = 0.02;
  d.min_change_width = 0.0;
  d.min_cluster_size = 15;  // a disk of 15 cm²: sqrt(60/π) = 4.37 cm
  EXPECT_NEAR(detectionCapability(d, 0.01), 0.043702, 1e-6);
  d.min_change_width = 0.05;  // 5 cells
  EXPECT_NEAR(detectionCapability(d, 0.01), 0.05, 1e-12);
  d.change_threshold = 0.06;
  EXPECT_NEAR(detectionCapability(d, 0.01), 0.06, 1e-12);
  // A coarse d takes C = 850 mm and K = 1.6 in the report.
  SeparationInputs in = inputs();
  in.detection = d;
  const SeparationReport r = requiredSeparation(stated(), in);
  EXPECT_DOUBLE_EQ(r.intrusion, 0.85);
  EXPECT_NEAR(r.required, 1.6 * 0.2943333 + 0.85 + 0.06 + 0.25 * 0.1443333 + 0.02, 1e-6);
}

TEST(Separation, StoppingTable) {
  const auto ur5 = geometry::urSafeguardStop(geometry::UrModel::kUR5, 0.25);
  ASSERT_TRUE(ur5.has_value());
  EXPECT_NEAR(ur5->stop_time, 0.524, 1e-12);                           // 24 ms + 500 ms ramp
  EXPECT_NEAR(ur5->stop_distance, 0.25 * 0.024 + 0.25 * 0.25, 1e-12);  // onset + ramp/2
  EXPECT_TRUE(ur5->verified);
  const auto ur10 = geometry::urSafeguardStop(geometry::UrModel::kUR10, 1.0);
  ASSERT_TRUE(ur10.has_value());
  EXPECT_FALSE(ur10->verified);
  EXPECT_NE(ur10->source.find("unverified"), std::string::npos);
  EXPECT_FALSE(geometry::urSafeguardStop(geometry::UrModel::kUR5e, 0.25).has_value());

  // 0 in the config takes the table; an e-Series arm must state both figures.
  SeparationConfig c = stated();
  c.robot_stop_time = 0.0;
  c.robot_stop_distance = 0.0;
  const SeparationReport r = requiredSeparation(c, inputs());
  EXPECT_NEAR(r.stop_time, 0.524, 1e-12);
  EXPECT_NEAR(r.stop_distance, 0.0685, 1e-12);
  SeparationInputs e = inputs();
  e.robot.model = "ur5e";
  EXPECT_THROW(requiredSeparation(c, e), std::invalid_argument);
  EXPECT_NO_THROW(requiredSeparation(stated(), e));
}

SpeedSeparationInput pair(double d, double v_r) {
  SpeedSeparationInput in;
  in.distance = d;
  in.robot_speed = v_r;
  in.human_speed = 1.6;
  in.reaction_time = 0.15;
  in.deceleration = 1.0;
  in.intrusion = 0.3;
  in.uncertainty = 0.0;
  return in;
}

// S_p(v) of ISO/TS 15066 with T_s = v/a, S_s = v²/(2a).
double protectiveDistance(const SpeedSeparationInput& in, double v) {
  const double a = in.deceleration;
  return in.human_speed * (in.reaction_time + v / a) + v * in.reaction_time + v * v / (2 * a) +
         in.intrusion + in.uncertainty;
}

TEST(SpeedSeparation, HandComputedMaximum) {
  // sqrt(1.6² + 0.15² − 2·0.3 + 2·1.0) − (0.15 + 1.6) = sqrt(3.9825) − 1.75 = 0.245620.
  EXPECT_NEAR(maxSeparationSpeed(pair(1.0, 0.5)), 0.245620, 1e-6);
  EXPECT_NEAR(allowedSpeedFraction(pair(1.0, 0.5)), 0.491240, 1e-6);
  for (double d : {0.6, 0.8, 1.0, 1.5, 3.0}) {
    const SpeedSeparationInput in = pair(d, 1.0);
    EXPECT_NEAR(protectiveDistance(in, maxSeparationSpeed(in)), d, 1e-9) << d;
  }
}

TEST(SpeedSeparation, Limits) {
  EXPECT_DOUBLE_EQ(allowedSpeedFraction(pair(1.0, 0.1)), 1.0);  // slower than allowed
  EXPECT_DOUBLE_EQ(allowedSpeedFraction(pair(1.0, 0.0)), 1.0);  // standing, enough room
  // v_h T_r + C = 0.24 + 0.3 = 0.54 m: closer, not even a standing robot keeps S_p.
  EXPECT_TRUE(separationLost(pair(0.53, 0.0)));
  EXPECT_FALSE(separationLost(pair(0.55, 0.0)));
  EXPECT_DOUBLE_EQ(allowedSpeedFraction(pair(0.53, 0.0)), 0.0);
  EXPECT_DOUBLE_EQ(allowedSpeedFraction(pair(0.2, 1.0)), 0.0);
  SpeedSeparationInput z = pair(0.55, 0.0);
  z.uncertainty = 0.02;  // Z counts like C
  EXPECT_TRUE(separationLost(z));
}

TEST(SpeedSeparation, Monotonic) {
  double last = -1.0;
  for (double d = 0.4; d < 5.0; d += 0.05) {
    const double f = allowedSpeedFraction(pair(d, 1.5));
    EXPECT_GE(f, last) << d;
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    last = f;
  }
  EXPECT_DOUBLE_EQ(last, 1.0);
  last = 2.0;
  for (double v = 0.05; v < 3.0; v += 0.05) {
    const double f = allowedSpeedFraction(pair(1.0, v));
    EXPECT_LE(f, last) << v;
    last = f;
  }
  EXPECT_LT(last, 0.1);
}

}  // namespace
}  // namespace cellguard::perception
