// Steps 4 and 5 as the monitor runs them every frame: the vectorised compare and the clusterer
// reusing its output, each against a straightforward reference on random inputs (fixed seeds).
// The opening on 64-cell words is tested against the written-out opening in
// change_detection_test.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "perception/change_detection.hpp"

namespace cellguard::perception {
namespace {

using Mask8 = std::vector<std::uint8_t>;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

int referenceMarkChanges(const std::vector<float>& model, const std::vector<float>& current,
                         float tau, Mask8& changed, const Mask8* observed) {
  changed.assign(current.size(), 0);
  int count = 0;
  for (size_t c = 0; c < current.size(); ++c) {
    const float now = current[c], ref = model[c];
    if (std::isnan(now)) continue;
    const bool upper_bound = observed && !(*observed)[c];
    const bool is_changed =
        std::isnan(ref) || (upper_bound ? now - ref >= tau : std::abs(ref - now) >= tau);
    changed[c] = is_changed ? 1 : 0;
    count += is_changed ? 1 : 0;
  }
  return count;
}

TEST(MarkChangesWords, MatchesTheReferenceOnRandomRastersWithUnknownCells) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> height(-0.1f, 0.3f);
  std::bernoulli_distribution unknown(0.1), seen(0.8);
  for (int trial = 0; trial < 20; ++trial) {
    const size_t n = 1 + static_cast<size_t>(trial) * 97;
    std::vector<float> model(n), current(n);
    Mask8 observed(n);
    for (size_t c = 0; c < n; ++c) {
      model[c] = unknown(rng) ? kNaN : height(rng);
      // Some readings exactly τ away, to pin the >= at the threshold.
      current[c] = unknown(rng) ? kNaN : c % 13 == 0 ? model[c] + 0.04f : height(rng);
      observed[c] = seen(rng) ? 1 : 0;
    }
    const Mask8* const cases[] = {nullptr, &observed};
    for (const Mask8* obs : cases) {
      Mask8 expected, actual(3, 7);
      const int want = referenceMarkChanges(model, current, 0.04f, expected, obs);
      EXPECT_EQ(markChanges(model, current, 0.04f, actual, obs), want) << trial;
      EXPECT_EQ(actual, expected) << trial;
    }
  }
}

struct Scene {
  Mask8 changed;
  std::vector<Eigen::Vector3f> points;
};

Scene randomScene(int w, int h, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Scene s;
  s.changed.assign(static_cast<size_t>(w * h), 0);
  s.points.assign(s.changed.size(), Eigen::Vector3f::Zero());
  const int bx = static_cast<int>(u(rng) * (w - 12)), by = static_cast<int>(u(rng) * (h - 12));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t c = static_cast<size_t>(y * w + x);
      const bool blob = x >= bx && x < bx + 12 && y >= by && y < by + 12;
      s.changed[c] = blob || u(rng) < 0.08f ? 1 : 0;
      s.points[c] = {x * 0.01f, y * 0.01f, blob ? 0.2f : u(rng) * 0.3f};
    }
  }
  return s;
}

// The monitor hands the clusterer last frame's result to fill again: that must give what a
// fresh result gives, frame after frame.
TEST(GridClustererWords, AReusedResultEqualsAFreshOne) {
  std::mt19937 rng(8);
  ChangeDetectionConfig cfg;
  cfg.min_cluster_size = 4;
  const int w = 70, h = 45;
  GridClusterer reused_clusterer(w, h, 0.01, cfg);
  ChangeClusters reused;
  for (int frame = 0; frame < 25; ++frame) {
    Scene s = randomScene(w, h, rng);
    if (frame % 6 == 5) s.changed.assign(s.changed.size(), 0);  // nothing changed
    GridClusterer fresh_clusterer(w, h, 0.01, cfg);
    ChangeClusters fresh;
    fresh_clusterer.cluster(s.changed, s.points, fresh);
    reused_clusterer.cluster(s.changed, s.points, reused);
    EXPECT_EQ(reused.count, fresh.count) << frame;
    EXPECT_EQ(reused.label, fresh.label) << frame;
    EXPECT_EQ(reused.start, fresh.start) << frame;
    EXPECT_EQ(reused.cells, fresh.cells) << frame;
  }
}

}  // namespace
}  // namespace cellguard::perception
