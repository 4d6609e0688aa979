#include "app/sim/fast_random.hpp"

namespace cellguard::sim {
namespace {

double gauss(double x) { return std::exp(-0.5 * x * x); }

}  // namespace

Xoshiro256::Xoshiro256(std::uint64_t seed) {
  for (auto& word : s_) {  // SplitMix64
    seed += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = seed;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    word = z ^ (z >> 31);
  }
}

const NormalSampler& NormalSampler::instance() {
  static const NormalSampler sampler;
  return sampler;
}

// Strip k >= 1 is the rectangle [0, x_k] x [f(x_k), f(x_{k+1})] of area kStripArea, so
// f(x_{k+1}) = f(x_k) + kStripArea / x_k; strip 0 is [0, x_1] x [0, f(x_1)] plus the tail.
NormalSampler::NormalSampler() {
  x_[0] = kStripArea / gauss(kTailStart);
  x_[1] = kTailStart;
  for (int k = 1; k < kStrips - 1; ++k)
    x_[k + 1] = std::sqrt(-2.0 * std::log(kStripArea / x_[k] + gauss(x_[k])));
  x_[kStrips] = 0.0;
  for (int k = 0; k <= kStrips; ++k) f_[k] = gauss(x_[k]);
}

}  // namespace cellguard::sim
