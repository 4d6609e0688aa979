#include "app/run/report_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cellguard::run::fmt {

namespace {

// The largest decimals the report prints (issue 21: never more than 4).
constexpr int kMaxDecimals = 4;

}  // namespace

std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return v > 0 ? "∞" : "-∞";
  decimals = std::clamp(decimals, 0, kMaxDecimals);
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  std::string s = buf;
  // "-0.00" reads as a negative value; a rounded zero has no sign.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string significant(double v, int digits) {
  if (!std::isfinite(v) || v == 0.0) return fixed(v, 0);
  digits = std::clamp(digits, 1, 6);
  const int magnitude = static_cast<int>(std::floor(std::log10(std::fabs(v))));
  int decimals = std::clamp(digits - 1 - magnitude, 0, kMaxDecimals);
  // Rounding can carry into the next power of ten (9.996 -> "10.00"): one decimal fewer then.
  const double rounded = std::round(std::fabs(v) * std::pow(10.0, decimals));
  if (decimals > 0 && rounded >= std::pow(10.0, digits)) --decimals;
  return fixed(v, decimals);
}

std::string withUnit(double v, const std::string& unit, int digits) {
  if (!std::isfinite(v)) return fixed(v, 0);
  return significant(v, digits) + " " + unit;
}

std::string seconds(double v) {
  if (!std::isfinite(v)) return fixed(v, 0);
  if (std::fabs(v) < 100.0) return withUnit(v, "s");
  const long long total = std::llround(v);
  return fixed(v, 0) + " s (" + std::to_string(total / 60) + " min " + std::to_string(total % 60) +
         " s)";
}

std::string percent(double fraction) {
  if (!std::isfinite(fraction)) return fixed(fraction, 0);
  return fixed(100.0 * fraction, 1) + " %";
}

std::string count(long long n, const std::string& singular, const std::string& plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

}  // namespace cellguard::run::fmt
