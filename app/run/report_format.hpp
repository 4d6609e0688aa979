#pragma once

#include <string>

#include "app/run/html_escape.hpp"

namespace cellguard::run::fmt {

/// Numbers as the report prints them: fixed point with at most 4 decimals (the caller's
/// `decimals` is clamped to [0, 4]), "-" for NaN, "∞" / "-∞" for infinities, never "-0".
std::string fixed(double value, int decimals);

/// `digits` significant digits (1..6), but never more than 4 decimals and never an exponent:
/// 1.4812 -> "1.48", 0.012345 -> "0.0123", 42.433 -> "42.4", 1234.6 -> "1235".
std::string significant(double value, int digits = 3);

/// A value with its unit, separated by a space: withUnit(1.48, "ms") -> "1.48 ms" (3 significant
/// digits); infinities and NaN as in fixed(), without the unit.
std::string withUnit(double value, const std::string& unit, int digits = 3);

/// Seconds: "42.4 s"; from 100 s on, minutes too: "612 s (10 min 12 s)".
std::string seconds(double value);

/// A fraction as a percentage with one decimal: 0.3861 -> "38.6 %".
std::string percent(double fraction);

/// "1 halt" / "3 halts": the count and the singular or plural noun.
std::string count(long long n, const std::string& singular, const std::string& plural);

}  // namespace cellguard::run::fmt
