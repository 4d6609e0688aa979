#include "app/run/histogram.hpp"

#include <algorithm>
#include <cmath>

namespace cellguard::run {

Histogram::Histogram(double resolution, double limit)
    : resolution_(resolution),
      limit_(limit),
      bins_(static_cast<size_t>(std::ceil(limit / resolution)) + 1, 0) {}

void Histogram::add(double value) {
  if (!(value >= 0.0)) value = 0.0;  // NaN and negatives count as 0
  const double bin = std::ceil(value / resolution_);
  const size_t k =
      bin >= static_cast<double>(bins_.size() - 1) ? bins_.size() - 1 : static_cast<size_t>(bin);
  ++bins_[k];
  ++count_;
  max_ = std::max(max_, value);
}

double Histogram::quantile(double q) const {
  if (count_ == 0) return 0.0;
  const auto rank = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  for (size_t k = 0; k < bins_.size(); ++k) {
    seen += bins_[k];
    if (seen >= rank) return std::min(max_, std::min(limit_, k * resolution_));
  }
  return max_;
}

Stats Histogram::stats() const { return {quantile(0.5), quantile(0.99), max_}; }

}  // namespace cellguard::run
