// The AR view's registration markers: where ui::registrationMarkers puts them (on the table,
// inside the grid, inside the projector's image) and where the projector draws them (each
// cross-hair's centre within 2 projector pixels of where the calibration puts its point).
#include "app/ui/registration_markers.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "app/ui/projector/projector_calibration.hpp"
#include "app/ui/projector/projector_options.hpp"
#include "app/ui/projector/projector_renderer.hpp"
#include "config/cell_config.hpp"
#include "tests/support/data.hpp"
#include "tests/ui/projector/projector_fixture.hpp"

namespace cellguard::ui::projector {
namespace {

using test::sourcePath;

bool insideGrid(const geometry::GridConfig& g, const Eigen::Vector3d& p, double margin) {
  return p.x() >= g.origin_x + margin - 1e-9 &&
         p.x() <= g.origin_x + g.width * g.cell_size - margin + 1e-9 &&
         p.y() >= g.origin_y + margin - 1e-9 &&
         p.y() <= g.origin_y + g.height * g.cell_size - margin + 1e-9;
}

TEST(RegistrationMarkers, TheEngineProjectorsLieOnItsTableInsideTheGridAndTheImage) {
  const config::CellConfig cell =
      config::loadCellConfig(sourcePath("config/cells/engine_assembly.yaml"));
  ProjectorArgs args;
  args.calibration = sourcePath("config/cells/engine_assembly_projector.yaml").string();
  const std::vector<Eigen::Vector3d> markers = registrationMarkersFor(args, cell);
  ASSERT_EQ(markers.size(), 4u);
  const calib::ProjectorResult cal = loadProjectorCalibration(args.calibration);
  const ProjectorModel model(cal);
  const MarkerOptions o;
  const Eigen::Vector2d want[] = {{0.2 * 1920, 0.2 * 1080},
                                  {0.8 * 1920, 0.2 * 1080},
                                  {0.8 * 1920, 0.8 * 1080},
                                  {0.2 * 1920, 0.8 * 1080}};
  for (size_t i = 0; i < markers.size(); ++i) {
    const Eigen::Vector3d& m = markers[i];
    EXPECT_EQ(m.z(), cell.workspace.table_height);
    EXPECT_TRUE(insideGrid(cell.workspace.grid, m, o.grid_margin)) << m.transpose();
    // The table top of the engine cell (datasets/scenarios/intrusions.yaml: centre (0, 0.40),
    // 2.4 x 1.9 m), at least 5 cm in from its edges so that a whole cross-hair lies on it.
    EXPECT_LE(std::abs(m.x()), 1.2 - 0.05) << "marker " << i + 1 << ": " << m.transpose();
    EXPECT_LE(std::abs(m.y() - 0.40), 0.95 - 0.05) << "marker " << i + 1 << ": " << m.transpose();
    // Under the image's inset corners (the full projection, not the homography it came from).
    const auto px = model.point(m);
    ASSERT_TRUE(px);
    EXPECT_LT((*px - want[i]).norm(), 0.5) << "marker " << i + 1;
  }
  // Without a calibration: around the robot base.
  args.calibration.clear();
  const std::vector<Eigen::Vector3d> around = registrationMarkersFor(args, cell);
  ASSERT_EQ(around.size(), 4u);
  EXPECT_TRUE(around[0].isApprox(Eigen::Vector3d(-0.4, -0.4, 0.0)));
  EXPECT_TRUE(around[2].isApprox(Eigen::Vector3d(0.4, 0.4, 0.0)));
}

TEST(RegistrationMarkers, MoveInwardsToStayInsideASmallGridAndTheImage) {
  // The synthetic projector on a table 0.1 m above the robot base lights more than this grid.
  const double table = 0.1;
  const calib::ProjectorResult cal = testing::syntheticProjector(table);
  const ProjectorModel model(cal);
  const geometry::GridConfig grid{-0.5, -0.6, 0.01, 100, 90};
  const ProjectorImage image = projectorImage(cal);
  const MarkerOptions o;
  const std::vector<Eigen::Vector3d> markers = registrationMarkers(grid, table, &image, o);
  ASSERT_EQ(markers.size(), 4u);
  int on_edge = 0;
  for (const Eigen::Vector3d& m : markers) {
    EXPECT_DOUBLE_EQ(m.z(), table);
    EXPECT_TRUE(insideGrid(grid, m, o.grid_margin)) << m.transpose();
    const auto px = model.point(m);
    ASSERT_TRUE(px);
    EXPECT_GT(px->x(), 0.2 * 1280 - 1);
    EXPECT_LT(px->x(), 0.8 * 1280 + 1);
    EXPECT_GT(px->y(), 0.2 * 800 - 1);
    EXPECT_LT(px->y(), 0.8 * 800 + 1);
    // Moved in until inside: close to the grid's inner edge (within a 0.5 % step of the image).
    on_edge += !insideGrid(grid, m, o.grid_margin + 0.02);
  }
  EXPECT_GE(on_edge, 2) << "the grid is smaller than the lit area: markers stop at its edge";
  // Without a projector the square around the base is clamped into the grid.
  const std::vector<Eigen::Vector3d> around =
      registrationMarkers({-0.3, -0.2, 0.01, 100, 100}, table);
  EXPECT_TRUE(around[0].isApprox(Eigen::Vector3d(-0.25, -0.15, table)));
  EXPECT_TRUE(around[2].isApprox(Eigen::Vector3d(0.4, 0.4, table)));
}

TEST(RegistrationMarkers, AProjectorThatMissesTheGridIsAnError) {
  const calib::ProjectorResult cal = testing::syntheticProjector();
  const ProjectorImage image = projectorImage(cal);
  EXPECT_THROW(registrationMarkers({5.0, 5.0, 0.01, 100, 100}, 0.0, &image), std::invalid_argument);
  // A grid too small for four markers far enough apart.
  EXPECT_THROW(registrationMarkers({-0.1, -0.1, 0.01, 20, 20}, 0.0), std::invalid_argument);
}

// The centres of the lit blobs of about a cross-hair's size, weighted by their light.
std::vector<Eigen::Vector2d> crossHairCentres(const cv::Mat& img, double min_px, double max_px) {
  cv::Mat grey, lit, labels, stats, centroids;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  cv::threshold(grey, lit, 0, 255, cv::THRESH_BINARY);
  const int n = cv::connectedComponentsWithStats(lit, labels, stats, centroids, 8);
  std::vector<Eigen::Vector2d> out;
  for (int k = 1; k < n; ++k) {
    const int w = stats.at<int>(k, cv::CC_STAT_WIDTH), h = stats.at<int>(k, cv::CC_STAT_HEIGHT);
    if (w < min_px || h < min_px || w > max_px || h > max_px) continue;
    Eigen::Vector2d sum(0, 0);
    double weight = 0;
    const int x0 = stats.at<int>(k, cv::CC_STAT_LEFT), y0 = stats.at<int>(k, cv::CC_STAT_TOP);
    for (int v = y0; v < y0 + h; ++v)
      for (int u = x0; u < x0 + w; ++u)
        if (labels.at<int>(v, u) == k) {
          sum += grey.at<std::uint8_t>(v, u) * Eigen::Vector2d(u, v);
          weight += grey.at<std::uint8_t>(v, u);
        }
    out.push_back(sum / weight);
  }
  return out;
}

void expectMarkersDrawnWhereTheCalibrationPutsThem(const calib::ProjectorResult& cal,
                                                   const geometry::GridConfig& grid,
                                                   const std::string& name) {
  RenderOptions o;
  const ProjectorImage image = projectorImage(cal);
  o.markers = registrationMarkers(grid, 0.0, &image);
  const ProjectorRenderer renderer(cal, o);
  UiFrame frame;  // nothing else to draw but the status strip
  frame.grid = grid;
  const cv::Mat img = renderer.render(frame);
  if (const char* dump = std::getenv("CELLGUARD_TEST_DUMP"))
    cv::imwrite(std::string(dump) + "/markers_" + name + ".png", img);
  const ProjectorModel& model = renderer.model();
  for (size_t i = 0; i < o.markers.size(); ++i) {
    // Through the full projection (pose and intrinsics), not the renderer's homography.
    const Eigen::Vector2d want = *model.point(o.markers[i]);
    const double span = o.marker_size * model.minPixelsPerMetre(o.markers[i].head<2>());
    ASSERT_GT(span, 8) << "a cross-hair a person can see: " << span << " px";
    double best = 1e9;
    for (const Eigen::Vector2d& c : crossHairCentres(img, 0.7 * span, 2.0 * span))
      best = std::min(best, (c - want).norm());
    EXPECT_LE(best, 2.0) << name << " marker " << i + 1 << " drawn off its calibrated pixel";
    // White (antialiased: grey levels of white light) where its lines cross.
    const cv::Vec3b centre =
        img.at<cv::Vec3b>(int(std::lround(want.y())), int(std::lround(want.x())));
    EXPECT_TRUE(centre[0] > 200 && centre[0] == centre[1] && centre[1] == centre[2])
        << "the cross-hair's centre is white";
  }
}

TEST(RegistrationMarkers, TheProjectorDrawsThemWithinTwoPixelsOfTheirCalibratedPlace) {
  expectMarkersDrawnWhereTheCalibrationPutsThem(testing::syntheticProjector(),
                                                {-0.8, -0.8, 0.01, 160, 160}, "synthetic");
  expectMarkersDrawnWhereTheCalibrationPutsThem(testing::engineProjector(),
                                                {-1.97, -1.97, 0.01, 394, 394}, "engine");
}

}  // namespace
}  // namespace cellguard::ui::projector
