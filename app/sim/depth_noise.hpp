#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "app/sim/renderer.hpp"
#include "app/sim/scene.hpp"

namespace cellguard::sim {

/// Parameters of the Kinect V2 depth noise model (docs/simulator.md gives the sources).
struct DepthNoiseConfig {
  /// Axial noise σ_z(z, θ) = a0 + a1·z + a2·z² + a3·z^1.5·θ²/(π/2 − θ)² [mm], z [m], θ the
  /// incidence angle [rad]: Fankhauser et al. 2015, indoor model.
  double sigma_a0_mm = 1.5;
  double sigma_a1_mm = -0.5;
  double sigma_a2_mm = 0.3;
  double sigma_a3_mm = 0.1;
  /// Steep surfaces: pixels whose incidence angle exceeds steep_start_deg are dropped with a
  /// probability rising linearly to 1 at steep_end_deg.
  double steep_start_deg = 70.0;
  double steep_end_deg = 85.0;
  /// Probability that a pixel on a Material::kDark surface returns no measurement.
  double dark_dropout = 0.6;
  /// Flying pixels: a pixel within flying_band_px (Chebyshev distance) of a depth jump larger
  /// than edge_threshold_m becomes, with probability flying_probability, a mix of the
  /// foreground and background depths (uniform between the nearest and farthest true depth in
  /// its neighbourhood).
  double edge_threshold_m = 0.05;
  int flying_band_px = 1;
  double flying_probability = 0.5;
};

/// Turns an exact render into a Kinect-V2-like uint16 depth image: flying pixels at depth edges,
/// axial Gaussian noise σ_z(z, θ), dropouts on dark and steep surfaces and outside
/// [min_range, max_range], and quantisation to whole millimetres (0 = no measurement). All
/// randomness comes from the caller's generator: one draw per frame seeds a Xoshiro256 whose
/// fully specified draws (uniform01, NormalSampler) serve the pixels in a fixed order, so the
/// same generator state and input give the same image, with any standard library. Pixels
/// without a surface cost no draws.
///
/// Not thread-safe: apply() reuses scratch buffers held by the object; use one DepthNoise per
/// thread.
class DepthNoise {
 public:
  DepthNoise(const DepthNoiseConfig& config, double min_range_m, double max_range_m);

  /// σ_z [m] at depth z [m] and incidence angle θ [rad] (clamped below 89°).
  double axialSigma(double z_m, double incidence_rad) const;
  /// σ_z [m] at depth z [m] from cos θ, as apply() evaluates it per pixel: the angle term is
  /// tabulated over cos θ (linear interpolation, within 1e-6 relative of axialSigma) for
  /// θ ≤ 75.5° (cos θ ≥ 0.25), and exact beyond.
  double axialSigmaFromCos(double z_m, double cos_incidence) const;

  /// Applies the model. `scene` gives each id's material. `out` is resized to width * height.
  void apply(const RenderImage& image, const Scene& scene, std::mt19937_64& rng,
             std::vector<std::uint16_t>& out) const;

  const DepthNoiseConfig& config() const { return config_; }

 private:
  /// Per pixel: nearest and farthest true depth within the flying band into lo_ and hi_ (+inf
  /// and 0 where the band holds no surface).
  void neighbourhoodRange(const RenderImage& image) const;
  /// Per pixel: σ_z [m] of its true depth and incidence into sigma_ (0 without a surface).
  void pixelSigmas(const RenderImage& image) const;

  DepthNoiseConfig config_;
  double min_range_;
  double max_range_;
  /// θ²/(π/2 − θ)² at cos θ = 0.25 + k / angle_scale_, k = 0 .. size - 1 (θ up to 75.5°).
  std::vector<double> angle_term_;
  double angle_scale_ = 0.0;
  // Scratch of apply(), kept between calls so a frame allocates nothing.
  mutable std::vector<float> lo_, hi_, row_lo_, row_hi_, sigma_;
};

}  // namespace cellguard::sim
