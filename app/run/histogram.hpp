#pragma once

#include <cstdint>
#include <vector>

#include "app/run/evaluation.hpp"

namespace cellguard::run {

/// Median, 99th percentile and maximum of a stream of non-negative values in constant memory:
/// bins of `resolution` up to `limit`, one overflow bin above (its values count at `limit`
/// for the percentiles; the maximum stays exact). Percentiles are the nearest rank, reported
/// as the upper edge of their bin, so they never understate.
class Histogram {
 public:
  Histogram(double resolution, double limit);
  void add(double value);
  std::uint64_t count() const { return count_; }
  /// Nearest-rank quantile q in [0, 1]; 0 when empty.
  double quantile(double q) const;
  Stats stats() const;

 private:
  double resolution_;
  double limit_;
  std::vector<std::uint64_t> bins_;
  std::uint64_t count_ = 0;
  double max_ = 0.0;
};

}  // namespace cellguard::run
