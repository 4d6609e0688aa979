#include "app/ui/projector/table_contours.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace cellguard::ui::projector {
namespace {

// Which square edges each corner case joins: corners n0 (r, c), n1 (r, c+1), n2 (r+1, c+1),
// n3 (r+1, c); edges 0: n0-n1, 1: n1-n2, 2: n3-n2, 3: n0-n3. -1 ends a list. The saddles
// (5, 10) are resolved by the value at the square's centre, in emit().
constexpr int kEdges[16][4] = {{-1, -1, -1, -1}, {3, 0, -1, -1}, {0, 1, -1, -1}, {3, 1, -1, -1},
                               {1, 2, -1, -1},   {3, 0, 1, 2},   {0, 2, -1, -1}, {3, 2, -1, -1},
                               {2, 3, -1, -1},   {0, 2, -1, -1}, {0, 1, 2, 3},   {1, 2, -1, -1},
                               {1, 3, -1, -1},   {0, 1, -1, -1}, {0, 3, -1, -1}, {-1, -1, -1, -1}};

struct Square {
  float v[4];            // distance [cells] at n0..n3
  Eigen::Vector2d p[4];  // table points of n0..n3
};

Eigen::Vector2d crossing(const Square& s, int edge, double level) {
  static constexpr int kEnds[4][2] = {{0, 1}, {1, 2}, {3, 2}, {0, 3}};
  const int a = kEnds[edge][0], b = kEnds[edge][1];
  const double t = (level - s.v[a]) / (double(s.v[b]) - s.v[a]);
  return s.p[a] + std::clamp(t, 0.0, 1.0) * (s.p[b] - s.p[a]);
}

void emit(const Square& s, double level, std::vector<Segment>& out) {
  int index = 0;
  for (int i = 0; i < 4; ++i)
    if (s.v[i] < level) index |= 1 << i;
  int edges[4];
  std::copy(kEdges[index], kEdges[index] + 4, edges);
  const bool centre_inside = (s.v[0] + s.v[1] + s.v[2] + s.v[3]) / 4.0 < level;
  // Inside corners joined through an inside centre: cut off the outside corners instead.
  if (index == 5 && centre_inside) std::copy_n(kEdges[10], 4, edges);
  if (index == 10 && centre_inside) std::copy_n(kEdges[5], 4, edges);
  for (int i = 0; i < 4 && edges[i] >= 0; i += 2)
    out.push_back({crossing(s, edges[i], level), crossing(s, edges[i + 1], level)});
}

// The distance [cells] from a point to the nearest marked square, exactly: `dist` (to the nearest
// marked centre) bounds it within [dist - sqrt(2) / 2, dist - 1 / 2], so only the marked cells
// within dist + 1 need a look, and only near the level does the exact value matter; elsewhere
// dist - 1/2 has the right side of the level. Marked centres get -1/2.
void exactNearLevel(const cv::Mat& src, cv::Mat& dist, double level, cv::Rect roi) {
  roi &= cv::Rect(0, 0, dist.cols, dist.rows);
  for (int r = roi.y; r < roi.y + roi.height; ++r)
    for (int c = roi.x; c < roi.x + roi.width; ++c) {
      float& d = dist.at<float>(r, c);
      // A marked centre lies at least half a cell inside its square's edge: a level of 0 then
      // crosses exactly at the edge between a marked and an unmarked neighbour.
      if (d == 0) {
        d = -0.5f;
        continue;
      }
      if (d - std::sqrt(0.5) > level + 1 || d - 0.5 < level - 1) {
        d = std::max(0.0f, d - 0.5f);
        continue;
      }
      const int reach = int(std::ceil(d)) + 1;
      double best = d;
      for (int rr = std::max(0, r - reach); rr <= std::min(src.rows - 1, r + reach); ++rr)
        for (int cc = std::max(0, c - reach); cc <= std::min(src.cols - 1, c + reach); ++cc) {
          if (src.at<std::uint8_t>(rr, cc) != 0) continue;
          const double dx = std::max(0.0, std::abs(cc - c) - 0.5);
          const double dy = std::max(0.0, std::abs(rr - r) - 0.5);
          best = std::min(best, std::hypot(dx, dy));
        }
      d = float(best);
    }
}

}  // namespace

std::vector<Segment> offsetContour(const std::vector<std::uint8_t>& mask,
                                   const geometry::GridConfig& g, double offset) {
  std::vector<Segment> out;
  if (g.width <= 0 || g.height <= 0 || mask.size() != size_t(g.width) * size_t(g.height))
    return out;
  const double level = std::max(0.0, offset) / g.cell_size;
  const int pad = int(std::ceil(level)) + 2;
  cv::Mat src(g.height + 2 * pad, g.width + 2 * pad, CV_8U, cv::Scalar(255));
  int x0 = g.width, x1 = -1, y0 = g.height, y1 = -1;
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix)
      if (mask[size_t(iy) * size_t(g.width) + size_t(ix)]) {
        src.at<std::uint8_t>(iy + pad, ix + pad) = 0;
        x0 = std::min(x0, ix), x1 = std::max(x1, ix), y0 = std::min(y0, iy), y1 = std::max(y1, iy);
      }
  if (x1 < 0) return out;
  cv::Mat dist;
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  // Only the squares that can hold the level set: the marked box grown by the level.
  const int grow = int(std::ceil(level)) + 1;
  const int c0 = x0 + pad - grow, c1 = x1 + pad + grow, r0 = y0 + pad - grow, r1 = y1 + pad + grow;
  exactNearLevel(src, dist, level, cv::Rect(c0, r0, c1 - c0 + 1, r1 - r0 + 1));
  auto node = [&](int r, int c) {
    return Eigen::Vector2d(g.origin_x + (c - pad + 0.5) * g.cell_size,
                           g.origin_y + (r - pad + 0.5) * g.cell_size);
  };
  for (int r = std::max(0, r0); r < std::min(dist.rows - 1, r1); ++r)
    for (int c = std::max(0, c0); c < std::min(dist.cols - 1, c1); ++c) {
      Square s{{dist.at<float>(r, c), dist.at<float>(r, c + 1), dist.at<float>(r + 1, c + 1),
                dist.at<float>(r + 1, c)},
               {node(r, c), node(r, c + 1), node(r + 1, c + 1), node(r + 1, c)}};
      emit(s, level, out);
    }
  return out;
}

}  // namespace cellguard::ui::projector
