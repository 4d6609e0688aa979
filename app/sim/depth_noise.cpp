#include "app/sim/depth_noise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/sim/fast_random.hpp"

namespace cellguard::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kNone = std::numeric_limits<float>::infinity();
// The tabulated angle term covers cos θ from here to 1 (θ up to 75.5°); steeper pixels, most of
// which the steep-surface dropout removes, take the exact formula.
constexpr double kTableCos0 = 0.25;
constexpr int kTableSize = 4097;

double angleTerm(double theta) {
  theta = std::clamp(theta, 0.0, 89.0 * kPi / 180.0);
  return theta * theta / ((kPi / 2 - theta) * (kPi / 2 - theta));
}

// Sliding min and max along one row of `len` values over a window of radius r. `lo_in` holds +inf
// where there is no surface, so it never wins the minimum.
void minMaxRow(const float* lo_in, const float* hi_in, int len, int r, float* lo_out,
               float* hi_out) {
  for (int k = 0; k < len; ++k) {
    float lo = kNone, hi = 0.0f;
    const int j1 = std::min(len - 1, k + r);
    for (int j = std::max(0, k - r); j <= j1; ++j) {
      lo = std::min(lo, lo_in[j]);
      hi = std::max(hi, hi_in[j]);
    }
    lo_out[k] = lo;
    hi_out[k] = hi;
  }
}

// The same across rows: output row v is the element-wise min / max of input rows v - r .. v + r.
// Walking whole rows keeps the memory access sequential (a column walk strides by the image
// width, a power of two, and thrashes the cache).
void minMaxColumns(const std::vector<float>& lo_in, const std::vector<float>& hi_in, int w, int h,
                   int r, std::vector<float>& lo_out, std::vector<float>& hi_out) {
  const size_t width = static_cast<size_t>(w);
  for (int v = 0; v < h; ++v) {
    float* lo = &lo_out[static_cast<size_t>(v) * width];
    float* hi = &hi_out[static_cast<size_t>(v) * width];
    std::fill(lo, lo + w, kNone);
    std::fill(hi, hi + w, 0.0f);
    for (int j = std::max(0, v - r); j <= std::min(h - 1, v + r); ++j) {
      const float* li = &lo_in[static_cast<size_t>(j) * width];
      const float* hj = &hi_in[static_cast<size_t>(j) * width];
      for (size_t u = 0; u < width; ++u) {
        lo[u] = std::min(lo[u], li[u]);
        hi[u] = std::max(hi[u], hj[u]);
      }
    }
  }
}

// σ_z [m] from z [m] and cos θ, the angle term interpolated in `table` (cos θ = kTableCos0 +
// k / scale) where it covers cos θ, exact below.
inline double sigmaFromCos(const DepthNoiseConfig& m, const std::vector<double>& table,
                           double scale, double z, double c) {
  double angle = 0.0;
  const double pos = (c - kTableCos0) * scale;
  if (pos >= 0.0) {
    const size_t k = std::min(static_cast<size_t>(pos), table.size() - 2);
    const double w = std::min(pos - static_cast<double>(k), 1.0);
    angle = table[k] + w * (table[k + 1] - table[k]);
  } else {
    angle = angleTerm(std::acos(std::max(c, 0.0)));
  }
  const double mm = m.sigma_a0_mm + z * (m.sigma_a1_mm + m.sigma_a2_mm * z) +
                    m.sigma_a3_mm * z * std::sqrt(z) * angle;
  return std::max(mm, 0.0) * 1e-3;
}

// dark[id]: object id's material is Material::kDark.
std::vector<char> darkIds(const Scene& scene) {
  std::vector<char> dark(static_cast<size_t>(scene.objectCount()) + 1, 0);
  for (int id = 1; id <= scene.objectCount(); ++id)
    dark[static_cast<size_t>(id)] =
        scene.info(static_cast<std::uint16_t>(id)).material == Material::kDark;
  return dark;
}

}  // namespace

DepthNoise::DepthNoise(const DepthNoiseConfig& config, double min_range_m, double max_range_m)
    : config_(config), min_range_(min_range_m), max_range_(max_range_m) {
  angle_scale_ = (kTableSize - 1) / (1.0 - kTableCos0);
  angle_term_.resize(kTableSize);
  for (int k = 0; k < kTableSize; ++k)
    angle_term_[static_cast<size_t>(k)] =
        angleTerm(std::acos(std::min(1.0, kTableCos0 + k / angle_scale_)));
}

double DepthNoise::axialSigma(double z, double theta) const {
  const double mm = config_.sigma_a0_mm + config_.sigma_a1_mm * z + config_.sigma_a2_mm * z * z +
                    config_.sigma_a3_mm * std::pow(z, 1.5) * angleTerm(theta);
  return std::max(mm, 0.0) * 1e-3;
}

double DepthNoise::axialSigmaFromCos(double z, double c) const {
  return sigmaFromCos(config_, angle_term_, angle_scale_, z, c);
}

// Separable: a pass along rows, then along columns over the row results.
void DepthNoise::neighbourhoodRange(const RenderImage& image) const {
  const int w = image.width, h = image.height;
  const size_t n = image.depth.size();
  const int r = std::max(config_.flying_band_px, 0);
  lo_.resize(n);
  hi_.resize(n);
  row_lo_.resize(n);
  row_hi_.resize(n);
  for (size_t i = 0; i < n; ++i) lo_[i] = image.depth[i] > 0.0f ? image.depth[i] : kNone;
  for (int v = 0; v < h; ++v) {
    const size_t o = static_cast<size_t>(v) * static_cast<size_t>(w);
    minMaxRow(&lo_[o], &image.depth[o], w, r, &row_lo_[o], &row_hi_[o]);
  }
  minMaxColumns(row_lo_, row_hi_, w, h, r, lo_, hi_);
}

// σ of every pixel first, in a loop free of the generator's serial dependency.
void DepthNoise::pixelSigmas(const RenderImage& image) const {
  sigma_.resize(image.depth.size());
  for (size_t i = 0; i < sigma_.size(); ++i)
    sigma_[i] = image.depth[i] > 0.0f
                    ? static_cast<float>(sigmaFromCos(config_, angle_term_, angle_scale_,
                                                      image.depth[i], image.cos_incidence[i]))
                    : 0.0f;
}

void DepthNoise::apply(const RenderImage& image, const Scene& scene, std::mt19937_64& rng,
                       std::vector<std::uint16_t>& out) const {
  const size_t n = image.depth.size();
  out.assign(n, 0);
  const bool flying = config_.flying_band_px > 0 && config_.flying_probability > 0.0;
  if (flying) neighbourhoodRange(image);
  const std::vector<char> dark = darkIds(scene);
  pixelSigmas(image);
  // Locals, not members, in the loop, so that the compiler need not reload them per pixel.
  const NormalSampler& normal = NormalSampler::instance();
  Xoshiro256 draw(rng());  // one draw of the caller's generator per frame
  const double steep0 = std::cos(config_.steep_start_deg * kPi / 180.0);
  const double steep1 = std::cos(config_.steep_end_deg * kPi / 180.0);
  const double min_range = std::max(min_range_, 0.0), max_range = max_range_;
  const double edge = config_.edge_threshold_m, p_flying = config_.flying_probability;
  const double p_dark = config_.dark_dropout;
  const float* lo = lo_.data();
  const float* hi = hi_.data();
  const float* sigma = sigma_.data();
  std::uint16_t* depth = out.data();
  for (size_t i = 0; i < n; ++i) {
    double z = image.depth[i];
    if (z <= 0.0) continue;
    const double c = image.cos_incidence[i];
    if (c < steep0) {
      const double p = steep0 > steep1 ? (steep0 - c) / (steep0 - steep1) : 1.0;
      if (uniform01(draw) < p) continue;
    }
    if (dark[image.id[i]] && uniform01(draw) < p_dark) continue;
    double s = sigma[i];
    if (flying && hi[i] - lo[i] > edge && uniform01(draw) < p_flying) {
      z = lo[i] + uniform01(draw) * (hi[i] - lo[i]);
      s = sigmaFromCos(config_, angle_term_, angle_scale_, z, c);
    }
    z += normal(draw) * s;
    if (z < min_range || z > max_range) continue;
    // z >= min_range >= 0, so adding 0.5 and truncating rounds to the nearest millimetre.
    depth[i] = static_cast<std::uint16_t>(z * 1000.0 + 0.5);
  }
}

}  // namespace cellguard::sim
