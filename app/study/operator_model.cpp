#include "app/study/operator_model.hpp"

#include <algorithm>
#include <cmath>

namespace cellguard::study {
namespace {

// Box-Muller on the engine's own uniform draws (std::normal_distribution's algorithm differs
// between standard libraries; this one does not).
double standardNormal(std::mt19937_64& rng) {
  constexpr double kTwoPi = 6.28318530717958647692;
  const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;          // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

double draw(const Duration& d, std::mt19937_64& rng) {
  return d.median * std::exp(d.sigma * standardNormal(rng));
}

template <std::size_t N>
void drawAll(std::array<double, N>& out, const Duration& d, std::mt19937_64& rng) {
  for (double& v : out) v = draw(d, rng);
}

}  // namespace

OperatorDraws drawOperator(const OperatorModel& m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  OperatorDraws o;
  o.walk_speed = std::clamp(m.walk_speed + m.walk_speed_sd * standardNormal(rng), 0.9, 1.8);
  o.hand_speed = std::clamp(m.hand_speed + m.hand_speed_sd * standardNormal(rng), 0.4, 1.4);
  drawAll(o.pick_arm, m.pick_part, rng);
  drawAll(o.fit_arm, m.fit_rocker_arm, rng);
  drawAll(o.pick_screw, m.pick_part, rng);
  drawAll(o.insert_screw, m.insert_screw, rng);
  o.guide_shaft = draw(m.guide_shaft, rng);
  o.place_shaft_by_hand = draw(m.place_shaft_by_hand, rng);
  drawAll(o.pick_nut, m.pick_part, rng);
  drawAll(o.insert_nut, m.insert_nut, rng);
  o.grab_switch = draw(m.grab_switch, rng);
  std::mt19937_64 reactions(seed ^ 0x9e3779b97f4a7c15ULL);
  o.notice.resize(64);
  for (double& v : o.notice) v = draw(m.notice, reactions);
  return o;
}

}  // namespace cellguard::study
