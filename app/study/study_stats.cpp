#include "app/study/study_stats.hpp"

#include <cmath>
#include <limits>

namespace cellguard::study {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

double tQuantile975(int dof) {
  // Two-sided 95 % quantiles of Student's t (any statistics table, e.g. NIST/SEMATECH
  // e-Handbook of Statistical Methods, section 1.3.6.7.2).
  static const double kTable[30] = {
      12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
      2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
      2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423,
  };
  if (dof < 1) return kNaN;
  if (dof <= 30) return kTable[dof - 1];
  return 1.96;
}

Summary summarise(const std::vector<double>& values) {
  Summary s;
  double sum = 0.0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    sum += v;
    ++s.n;
  }
  if (s.n == 0) {
    s.mean = s.sd = s.ci_low = s.ci_high = kNaN;
    return s;
  }
  s.mean = sum / s.n;
  if (s.n == 1) {
    s.sd = 0.0;
    s.ci_low = s.ci_high = kNaN;
    return s;
  }
  double squares = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) squares += (v - s.mean) * (v - s.mean);
  }
  s.sd = std::sqrt(squares / (s.n - 1));
  const double half = tQuantile975(s.n - 1) * s.sd / std::sqrt(static_cast<double>(s.n));
  s.ci_low = s.mean - half;
  s.ci_high = s.mean + half;
  return s;
}

double ratio(double numerator, double denominator) {
  if (!std::isfinite(numerator) || !std::isfinite(denominator) || denominator == 0.0) return kNaN;
  return numerator / denominator;
}

std::vector<double> pairedRatios(const std::vector<SeedValue>& numerator,
                                 const std::vector<SeedValue>& denominator) {
  std::vector<double> out;
  for (const SeedValue& a : numerator) {
    for (const SeedValue& b : denominator) {
      if (b.seed != a.seed) continue;
      const double r = ratio(a.value, b.value);
      if (std::isfinite(r)) out.push_back(r);
      break;
    }
  }
  return out;
}

}  // namespace cellguard::study
