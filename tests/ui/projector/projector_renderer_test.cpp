#include "app/ui/projector/projector_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/ui/projector/table_contours.hpp"
#include "tests/ui/projector/projector_fixture.hpp"

namespace cellguard::ui::projector {
namespace {

using testing::CellBox;
using testing::knownFrame;
using testing::syntheticProjector;
using testing::tableOfPixel;

// Red light of a pixel: how much more red than green or blue.
double redness(const cv::Vec3b& p) {
  return std::max(0, int(p[2]) - std::max(int(p[0]), int(p[1])));
}

double redAt(const cv::Mat& img, const Eigen::Vector2d& px) {
  const int u = int(std::floor(px.x())), v = int(std::floor(px.y()));
  if (u < 0 || v < 0 || u + 1 >= img.cols || v + 1 >= img.rows) return 0;
  const double a = px.x() - u, b = px.y() - v;
  return (1 - a) * (1 - b) * redness(img.at<cv::Vec3b>(v, u)) +
         a * (1 - b) * redness(img.at<cv::Vec3b>(v, u + 1)) +
         (1 - a) * b * redness(img.at<cv::Vec3b>(v + 1, u)) +
         a * b * redness(img.at<cv::Vec3b>(v + 1, u + 1));
}

struct CurvePoint {
  Eigen::Vector2d p, normal;
};

// The curve at distance d outside a box of cells: its straight sides and quarter circles.
std::vector<CurvePoint> offsetCurve(const geometry::GridConfig& g, const CellBox& b, double d,
                                    double step) {
  const double x0 = g.origin_x + b.x0 * g.cell_size, x1 = g.origin_x + b.x1 * g.cell_size;
  const double y0 = g.origin_y + b.y0 * g.cell_size, y1 = g.origin_y + b.y1 * g.cell_size;
  std::vector<CurvePoint> out;
  for (double x = x0; x <= x1; x += step) {
    out.push_back({{x, y0 - d}, {0, -1}});
    out.push_back({{x, y1 + d}, {0, 1}});
  }
  for (double y = y0; y <= y1; y += step) {
    out.push_back({{x0 - d, y}, {-1, 0}});
    out.push_back({{x1 + d, y}, {1, 0}});
  }
  const Eigen::Vector2d corners[] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (int c = 0; c < 4; ++c)
    for (double a = 0; a < M_PI / 2; a += step / d) {
      const double angle = M_PI + c * M_PI / 2 + a;
      const Eigen::Vector2d n(std::cos(angle), std::sin(angle));
      out.push_back({corners[c] + d * n, n});
    }
  return out;
}

TEST(ProjectorRenderer, DangerBorderLandsWithinTwoPixelsOfWhereTheCalibrationPutsIt) {
  const calib::ProjectorResult cal = syntheticProjector();
  RenderOptions o;
  o.status_at = {0.0, 0.8};
  const ProjectorRenderer renderer(cal, o);
  const UiFrame frame = knownFrame();
  const cv::Mat img = renderer.render(frame);
  if (const char* dump = std::getenv("CELLGUARD_TEST_DUMP"))
    cv::imwrite(std::string(dump) + "/projector_known.png", img);
  ASSERT_EQ(img.cols, 1280);
  ASSERT_EQ(img.rows, 800);
  const double d = renderer.dangerCentreOffset(frame.grid);
  EXPECT_GT(d, o.danger_outset);
  EXPECT_LT(d, o.danger_outset + 0.015);
  // Where the calibration puts the border: the full projection (pose and intrinsics, not the
  // homography the renderer uses) of the curve at d outside the box of cells.
  const ProjectorModel model(cal);
  double worst = 0;
  int checked = 0;
  for (const CurvePoint& c : offsetCurve(frame.grid, {40, 110, 50, 100}, d, 0.005)) {
    const Eigen::Vector2d px = *model.point({c.p.x(), c.p.y(), 0.0});
    ASSERT_TRUE(px.x() > 20 && px.y() > 20 && px.x() < img.cols - 20 && px.y() < img.rows - 20)
        << "the test's zone must lie in the projector image";
    const Eigen::Vector2d n =
        (*model.point({c.p.x() + 1e-3 * c.normal.x(), c.p.y() + 1e-3 * c.normal.y(), 0.0}) - px)
            .normalized();
    // The centre of the red across the line, from the projector image alone.
    double sum = 0, moment = 0;
    for (double t = -12; t <= 12; t += 0.25) {
      const double w = redAt(img, px + t * n);
      sum += w;
      moment += w * t;
    }
    ASSERT_GT(sum, 0) << "no red border near (" << c.p.transpose() << ")";
    worst = std::max(worst, std::abs(moment / sum));
    ++checked;
  }
  EXPECT_GT(checked, 300);
  EXPECT_LE(worst, 2.0) << "projector pixels between the drawn and the calibrated border";
  std::cout << "border: " << checked << " points, worst " << worst << " px off\n";
}

TEST(ProjectorRenderer, DangerBorderIsNeverInsideTheDangerZone) {
  const calib::ProjectorResult cal = syntheticProjector();
  for (const CellBox& box : {CellBox{40, 110, 50, 100}, CellBox{70, 75, 60, 64}}) {
    RenderOptions o;
    o.status_at = {0.0, 0.8};
    const ProjectorRenderer renderer(cal, o);
    UiFrame frame = knownFrame(box, {0, 0, 0, 0});
    frame.confirm.clear();
    const cv::Mat img = renderer.render(frame);
    int red = 0;
    double nearest = 1e9;
    for (int v = 0; v < img.rows; ++v)
      for (int u = 0; u < img.cols; ++u) {
        if (redness(img.at<cv::Vec3b>(v, u)) == 0) continue;
        ++red;
        // Every corner of the lit pixel's footprint on the table.
        for (const auto& [du, dv] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}) {
          const auto p = tableOfPixel(cal, u + du, v + dv);
          ASSERT_TRUE(p);
          ASSERT_FALSE(box.contains(frame.grid, *p)) << "red light inside Z_d at " << u << "," << v;
          nearest = std::min(nearest, box.distance(frame.grid, *p));
        }
      }
    EXPECT_GT(red, 500);
    // Not only outside: at least the stated outset away.
    EXPECT_GE(nearest, o.danger_outset - 1e-4);
    EXPECT_LT(nearest, o.danger_outset + 0.002);
  }
}

// The pixel of a table point through the homography.
cv::Vec3b pixelAt(const cv::Mat& img, const ProjectorModel& m, double x, double y) {
  const Eigen::Vector2d px = m.table({x, y});
  return img.at<cv::Vec3b>(int(std::lround(px.y())), int(std::lround(px.x())));
}

TEST(ProjectorRenderer, ButtonsShowTheirLookRegionsFillWhilePressed) {
  const calib::ProjectorResult cal = syntheticProjector();
  RenderOptions o;
  o.status_at = {0.0, 0.8};
  const ProjectorRenderer renderer(cal, o);
  UiFrame frame = knownFrame();
  const cv::Mat img = renderer.render(frame);
  const ProjectorModel& m = renderer.model();
  const auto at = [&](int i) { return pixelAt(img, m, frame.buttons[i].x, frame.buttons[i].y); };
  EXPECT_EQ(at(0), cv::Vec3b(0, 0, 0));        // idle: a ring only
  EXPECT_EQ(at(2), cv::Vec3b(0, 255, 0));      // held: filled green
  EXPECT_EQ(at(4), cv::Vec3b(255, 255, 255));  // fired: filled white
  // Touched: an inner disk for the covered share, in dim yellow.
  EXPECT_EQ(at(1), cv::Vec3b(0, 128, 128));
  // Idle ring in grey on its rim.
  EXPECT_EQ(pixelAt(img, m, frame.buttons[0].x + 0.05, frame.buttons[0].y),
            cv::Vec3b(170, 170, 170));
  // Obstructed: magenta stripes across the disk.
  int magenta = 0;
  for (double x = -0.04; x <= 0.04; x += 0.002)
    magenta +=
        pixelAt(img, m, frame.buttons[3].x + x, frame.buttons[3].y) == cv::Vec3b(255, 0, 255);
  EXPECT_GE(magenta, 3);
  // The pressed confirm region is filled; once released only its outline stays.
  EXPECT_EQ(pixelAt(img, m, 0.475, -0.55), cv::Vec3b(153, 153, 0));
  frame.confirm[0].pressed = false;
  EXPECT_EQ(pixelAt(renderer.render(frame), m, 0.475, -0.55), cv::Vec3b(0, 0, 0));
}

// The centroid of the pixels of one colour.
std::optional<Eigen::Vector2d> centroidOf(const cv::Mat& img, const cv::Vec3b& colour) {
  Eigen::Vector2d sum(0, 0);
  int n = 0;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u)
      if (img.at<cv::Vec3b>(v, u) == colour) sum += Eigen::Vector2d(u, v), ++n;
  if (n == 0) return std::nullopt;
  return sum / n;
}

TEST(ProjectorRenderer, StatusStripAtAHeightUsesTheFullProjection) {
  const calib::ProjectorResult cal = syntheticProjector();
  const ProjectorModel model(cal);
  UiFrame frame = knownFrame();
  const cv::Vec3b halt(0, 140, 255);
  for (double height : {0.0, 0.4}) {
    RenderOptions o;
    o.status_at = {0.1, 0.40};
    o.status_height = height;
    const auto c = centroidOf(ProjectorRenderer(cal, o).render(frame), halt);
    ASSERT_TRUE(c) << "no status strip drawn at height " << height;
    const Eigen::Vector2d expected = *model.point({0.1, 0.40, height});
    EXPECT_LT((*c - expected).norm(), 6.0) << "height " << height;
    if (height > 0) {
      EXPECT_GT((*c - model.table({0.1, 0.40})).norm(), 40.0);
    }
  }
  EXPECT_EQ(statusText(frame), "HALT: intrusion");
  frame.state = perception::SafetyState::kRun;
  EXPECT_EQ(statusText(frame), "RUN");
  frame.state = perception::SafetyState::kWaitConfirm;
  frame.reasons = {"still_region"};
  EXPECT_EQ(statusText(frame), "WAIT CONFIRM: still_region");
}

TEST(TableContours, OffsetContourStaysAtTheOffsetFromTheCells) {
  const geometry::GridConfig g{-0.5, -0.5, 0.01, 100, 100};
  std::vector<std::uint8_t> mask(100 * 100, 0);
  // An L shape and a lone cell touching the grid's edge.
  for (int iy = 20; iy < 60; ++iy)
    for (int ix = 20; ix < 30; ++ix) mask[size_t(iy * 100 + ix)] = 1;
  for (int iy = 20; iy < 30; ++iy)
    for (int ix = 30; ix < 70; ++ix) mask[size_t(iy * 100 + ix)] = 1;
  mask[99 * 100 + 99] = 1;
  auto distance = [&](const Eigen::Vector2d& p) {
    double best = 1e9;
    for (int i = 0; i < 100 * 100; ++i) {
      if (!mask[size_t(i)]) continue;
      const double cx = -0.5 + (i % 100 + 0.5) * 0.01, cy = -0.5 + (i / 100 + 0.5) * 0.01;
      best = std::min(best, std::hypot(std::max(0.0, std::abs(p.x() - cx) - 0.005),
                                       std::max(0.0, std::abs(p.y() - cy) - 0.005)));
    }
    return best;
  };
  for (double offset : {0.0, 0.02, 0.035}) {
    const std::vector<Segment> segs = offsetContour(mask, g, offset);
    ASSERT_GT(segs.size(), 50u);
    // Never farther out than asked; inside only by the chords' cut at convex corners.
    const double slack = interpolationSlack(g, offset);
    for (size_t i = 0; i < segs.size(); i += 3) {
      EXPECT_LE(distance(segs[i].a), offset + 1e-6) << "offset " << offset;
      EXPECT_GE(distance(segs[i].a), offset - slack - 1e-6) << "offset " << offset;
    }
  }
  EXPECT_TRUE(offsetContour(std::vector<std::uint8_t>(100 * 100, 0), g, 0.02).empty());
  EXPECT_TRUE(offsetContour(std::vector<std::uint8_t>(10, 1), g, 0.02).empty());
}

}  // namespace
}  // namespace cellguard::ui::projector
