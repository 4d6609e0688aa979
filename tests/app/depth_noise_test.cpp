// The noise model's random draws and its σ evaluation: the fast versions must keep the model's
// statistics (RendererTest checks the resulting table noise against Fankhauser et al.).
#include "app/sim/depth_noise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "app/sim/fast_random.hpp"

namespace cellguard::sim {
namespace {

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Moments, tail shares and the Kolmogorov-Smirnov distance of 4e5 deviates from `rng`.
template <class Engine>
void expectStandardNormal(Engine rng, const char* name) {
  SCOPED_TRACE(name);
  const NormalSampler& normal = NormalSampler::instance();
  const int n = 400000;
  std::vector<double> x(n);
  for (auto& v : x) v = normal(rng);
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  int beyond2 = 0, tail = 0;
  for (double v : x) {
    sum += v;
    sum2 += v * v;
    sum4 += v * v * v * v;
    beyond2 += std::abs(v) > 2.0;
    tail += std::abs(v) > NormalSampler::kTailStart;
  }
  // Standard errors at n = 4e5: mean 0.0016, variance 0.0022, fourth moment 0.015.
  EXPECT_NEAR(sum / n, 0.0, 0.008);
  EXPECT_NEAR(sum2 / n, 1.0, 0.011);
  EXPECT_NEAR(sum4 / n, 3.0, 0.075);
  // P(|x| > 2) = 0.0455 (± 0.0003 at this n); the tail beyond 3.654 (2.58e-4, ~103 draws)
  // comes from Marsaglia's tail method.
  EXPECT_NEAR(static_cast<double>(beyond2) / n, 2.0 * (1.0 - normalCdf(2.0)), 0.0015);
  EXPECT_NEAR(tail, 2.0 * (1.0 - normalCdf(NormalSampler::kTailStart)) * n, 45.0);
  // Kolmogorov-Smirnov distance to Φ; the 1 % critical value is 1.63 / sqrt(n) = 0.0026.
  std::sort(x.begin(), x.end());
  double ks = 0.0;
  for (int i = 0; i < n; ++i) {
    const double F = normalCdf(x[static_cast<size_t>(i)]);
    ks = std::max({ks, F - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - F});
  }
  ::testing::Test::RecordProperty(std::string("ks_distance_") + name, std::to_string(ks));
  EXPECT_LT(ks, 1.63 / std::sqrt(static_cast<double>(n)));
}

TEST(NormalSamplerTest, MatchesTheStandardNormal) {
  expectStandardNormal(Xoshiro256(17), "xoshiro256");  // what the noise model uses
  expectStandardNormal(std::mt19937_64(17), "mt19937_64");
}

TEST(NormalSamplerTest, SameSeedSameSequence) {
  const NormalSampler& normal = NormalSampler::instance();
  Xoshiro256 a(3), b(3), c(4);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double va = normal(a);
    EXPECT_EQ(va, normal(b));
    differs |= va != normal(c);
  }
  EXPECT_TRUE(differs);
}

TEST(NormalSamplerTest, UniformIsInTheHalfOpenUnitInterval) {
  Xoshiro256 rng(5);
  double lo = 1.0, hi = 0.0, sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = uniform01(rng);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(sum / 100000, 0.5, 0.003);
}

// The per-pixel σ (angle term tabulated over cos θ) is the published formula.
TEST(DepthNoiseTest, SigmaFromCosIsTheFormula) {
  const DepthNoise noise(DepthNoiseConfig{}, 0.5, 4.5);
  double worst = 0.0;
  for (double z : {0.5, 1.0, 2.5, 3.25, 4.5}) {
    for (int k = 0; k <= 100000; ++k) {
      const double c = k / 100000.0;
      const double exact = noise.axialSigma(z, std::acos(c));
      worst = std::max(worst, std::abs(noise.axialSigmaFromCos(z, c) - exact) / exact);
    }
  }
  RecordProperty("worst_relative_error_ppm", std::to_string(worst * 1e6));
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(noise.axialSigmaFromCos(2.5, 1.0), 2.125e-3, 1e-12);
}

}  // namespace
}  // namespace cellguard::sim
