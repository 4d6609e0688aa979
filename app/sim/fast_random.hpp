#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace cellguard::sim {

/// xoshiro256** (Blackman and Vigna, "Scrambled linear pseudorandom number generators", ACM
/// TOMS 2021): 64-bit output, period 2^256 − 1, passes BigCrush; several times cheaper per draw
/// than std::mt19937_64. The noise model seeds one per frame from the simulator's generator.
/// Satisfies UniformRandomBitGenerator.
class Xoshiro256 {
 public:
  using result_type = std::uint64_t;
  /// The state from `seed` by SplitMix64, as the authors recommend (never all zero).
  explicit Xoshiro256(std::uint64_t seed);

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() {
    const std::uint64_t out = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return out;
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::array<std::uint64_t, 4> s_{};
};

/// Uniform double in [0, 1) from the top 53 bits of one 64-bit draw. Fully specified (unlike
/// std::uniform_real_distribution, whose algorithm is up to the standard library), so a seed
/// gives the same numbers with any standard library.
template <class Engine>
double uniform01(Engine& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Standard normal deviates N(0, 1) by Marsaglia and Tsang's ziggurat ("The Ziggurat Method for
/// Generating Random Variables", J. Statistical Software 5(8), 2000) with 256 strips of equal
/// area: about 99 % of draws cost one 64-bit draw, a table look-up and a multiplication, the
/// rest a wedge or tail test. Exact up to the resolution of the uniform draws (53 bits).
/// Deterministic: the same generator state gives the same sequence. Thread-safe (the tables
/// are built once and then only read). `Engine` must return 64 random bits per call.
class NormalSampler {
 public:
  /// The shared sampler (tables built on first use).
  static const NormalSampler& instance();

  template <class Engine>
  double operator()(Engine& rng) const {
    for (;;) {
      const std::uint64_t r = rng();
      // Bits 0-7 pick the strip, bit 8 the sign, bits 11-63 the position within the strip.
      const unsigned strip = static_cast<unsigned>(r & 0xFFu);
      const double x = static_cast<double>(r >> 11) * 0x1.0p-53 * x_[strip];
      const double sign = (r & 0x100u) != 0 ? -1.0 : 1.0;
      if (x < x_[strip + 1]) return sign * x;  // inside the strip's part below the curve
      if (strip == 0) return sign * tail(rng);
      // The wedge between the strip's inner rectangle and the curve; else draw again.
      if (f_[strip] + uniform01(rng) * (f_[strip + 1] - f_[strip]) < std::exp(-0.5 * x * x))
        return sign * x;
    }
  }

  static constexpr int kStrips = 256;
  /// Right end of the base strip's rectangle, where the tail starts (Marsaglia and Tsang).
  static constexpr double kTailStart = 3.6541528853610088;
  /// Area of every strip under exp(-x²/2) (Marsaglia and Tsang).
  static constexpr double kStripArea = 4.92867323399e-3;

 private:
  NormalSampler();
  /// Marsaglia's tail method: the excess a over the tail start is exponential, accepted with
  /// probability exp(-a²/2). 1 - u keeps the logarithm's argument in (0, 1].
  template <class Engine>
  static double tail(Engine& rng) {
    double a = 0.0, b = 0.0;
    do {
      a = -std::log(1.0 - uniform01(rng)) / kTailStart;
      b = -std::log(1.0 - uniform01(rng));
    } while (b + b < a * a);
    return kTailStart + a;
  }

  /// x_[0] = kStripArea / f(kTailStart) (the base strip with its tail as a rectangle),
  /// x_[1] = kTailStart > x_[2] > ... > x_[256] = 0; f_[k] = exp(-x_[k]²/2).
  std::array<double, kStrips + 1> x_{};
  std::array<double, kStrips + 1> f_{};
};

}  // namespace cellguard::sim
