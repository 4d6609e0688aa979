// The projector round trip: the UI of a simulated run is projected on the table, the table is
// rendered as the cell's camera sees it (a pinhole view of the plane lit by the projector
// image), the red border is found again in the camera image and mapped back to the table,
// where it must lie on the border of the danger zone.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/run/scenario_run.hpp"
#include "app/ui/projector/projector_renderer.hpp"
#include "app/ui/projector/table_contours.hpp"
#include "config/cell_config.hpp"
#include "geometry/camera.hpp"
#include "tests/support/data.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/ui/projector/projector_fixture.hpp"

namespace cellguard::ui::projector {
namespace {

namespace fs = std::filesystem;

// Keeps every snapshot it is given (a view that does nothing else).
class KeepSink : public UiSink {
 public:
  void publish(std::shared_ptr<const UiFrame> frame) override {
    std::lock_guard<std::mutex> lock(mutex_);
    frames_.push_back(std::move(frame));
  }
  double maxRateHz() const override { return 10.0; }
  live::LinkHealth health() const override { return {"keep", true, "", 0, -1, 0}; }
  void close() override {}
  std::vector<std::shared_ptr<const UiFrame>> frames() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return frames_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<const UiFrame>> frames_;
};

// The table point a camera pixel position sees (its undistorted ray cut with the table plane).
Eigen::Vector2d tableSeen(const geometry::PinholeCamera& cam, double u, double v, double table) {
  const Eigen::Vector2d n = cam.undistort(u, v);
  const Eigen::Vector3d ray =
      cam.config().T_robot_camera.linear() * Eigen::Vector3d(n.x(), n.y(), 1);
  const double t = (table - cam.origin().z()) / ray.z();
  return (cam.origin() + t * ray).head<2>();
}

cv::Vec3f sample(const cv::Mat& img, const Eigen::Vector2d& px) {
  const int u = int(std::floor(px.x())), v = int(std::floor(px.y()));
  if (u < 0 || v < 0 || u + 1 >= img.cols || v + 1 >= img.rows) return {0, 0, 0};
  const float a = float(px.x() - u), b = float(px.y() - v);
  cv::Vec3f s = cv::Vec3f(img.at<cv::Vec3b>(v, u)) * (1 - a) * (1 - b);
  s += cv::Vec3f(img.at<cv::Vec3b>(v, u + 1)) * a * (1 - b);
  s += cv::Vec3f(img.at<cv::Vec3b>(v + 1, u)) * (1 - a) * b;
  s += cv::Vec3f(img.at<cv::Vec3b>(v + 1, u + 1)) * a * b;
  return s;
}

// What the camera sees of the table lit by the projector: each camera pixel averages 4 × 4
// points of its footprint (a grey table of albedo 0.8, no ambient light).
cv::Mat cameraView(const geometry::PinholeCamera& cam, const ProjectorModel& projector,
                   const cv::Mat& projected, double table) {
  cv::Mat out(cam.height(), cam.width(), CV_8UC3);
  for (int v = 0; v < cam.height(); ++v)
    for (int u = 0; u < cam.width(); ++u) {
      cv::Vec3f sum(0, 0, 0);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const Eigen::Vector2d xy =
              tableSeen(cam, u - 0.375 + 0.25 * i, v - 0.375 + 0.25 * j, table);
          const auto px = projector.point({xy.x(), xy.y(), table});
          if (px) sum += sample(projected, *px);
        }
      out.at<cv::Vec3b>(v, u) = cv::Vec3b(sum * (0.8f / 16));
    }
  return out;
}

double distanceToCells(const std::vector<std::uint8_t>& m, const geometry::GridConfig& g,
                       const Eigen::Vector2d& p, int reach) {
  double best = 1e9;
  const int cx = int(std::floor((p.x() - g.origin_x) / g.cell_size));
  const int cy = int(std::floor((p.y() - g.origin_y) / g.cell_size));
  for (int y = std::max(0, cy - reach); y <= std::min(g.height - 1, cy + reach); ++y)
    for (int x = std::max(0, cx - reach); x <= std::min(g.width - 1, cx + reach); ++x) {
      if (!m[size_t(y) * size_t(g.width) + size_t(x)]) continue;
      const double x0 = g.origin_x + x * g.cell_size, y0 = g.origin_y + y * g.cell_size;
      const double dx = std::max({x0 - p.x(), 0.0, p.x() - x0 - g.cell_size});
      const double dy = std::max({y0 - p.y(), 0.0, p.y() - y0 - g.cell_size});
      best = std::min(best, std::hypot(dx, dy));
    }
  return best;
}

TEST(ProjectorRoundTrip, BorderSeenByTheCameraLandsOnTheDangerZoneBorder) {
  const fs::path out = test::scratchFile("projector_round_trip");
  auto keep = std::make_unique<KeepSink>();
  KeepSink* kept = keep.get();
  const fs::path scenario = test::sourcePath("datasets/scenarios/intrusions.yaml");
  const config::CellConfig cell =
      config::loadCellConfig(test::sourcePath("config/cells/engine_assembly.yaml"));
  std::vector<std::unique_ptr<UiSink>> sinks;
  sinks.push_back(std::move(keep));
  UiFeed feed(cell, std::move(sinks));
  run::ScenarioRunOptions o;
  o.duration = 4.0;  // learning, the operator at the buttons, the arm at its dwell pose
  o.runner.out = out;
  o.runner.video = false;
  o.runner.key_frames = false;
  o.runner.progress = false;
  o.runner.views = &feed;
  run::runScenario(scenario, o);
  feed.close();
  const auto frames = kept->frames();
  ASSERT_GT(frames.size(), 10u);
  // The README's picture (docs/images/projector.png): the moment ENABLE fires while GO is
  // still touched, turned to read as the operator at the table's +y edge sees it.
  if (const char* picture = std::getenv("CELLGUARD_PROJECTOR_PICTURE")) {
    const auto fired = std::find_if(frames.begin(), frames.end(), [](const auto& k) {
      return std::any_of(k->buttons.begin(), k->buttons.end(),
                         [](const ButtonView& b) { return b.look == ButtonLook::kFired; });
    });
    ASSERT_NE(fired, frames.end()) << "no button fired in the run";
    cv::Mat shown = ProjectorRenderer(testing::engineProjector()).render(**fired), small;
    cv::rotate(shown, shown, cv::ROTATE_180);
    cv::resize(shown, small, cv::Size(960, 540), 0, 0, cv::INTER_AREA);
    ASSERT_TRUE(cv::imwrite(picture, small)) << picture;
  }
  const UiFrame& f = *frames.back();

  const calib::ProjectorResult cal = testing::engineProjector();
  const ProjectorRenderer renderer(cal);
  const auto t0 = std::chrono::steady_clock::now();
  const cv::Mat projected = renderer.render(f);
  const double render_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const geometry::PinholeCamera cam(cell.cameras.at(0));
  const double table = cell.workspace.table_height;
  const cv::Mat seen = cameraView(cam, renderer.model(), projected, table);
  if (const char* dir = std::getenv("CELLGUARD_TEST_DUMP")) {
    cv::imwrite(std::string(dir) + "/round_trip_projector.png", projected);
    cv::imwrite(std::string(dir) + "/round_trip_camera.png", seen);
  }
  // The border a person must not cross: around Z_d and the robot zone inside it.
  std::vector<std::uint8_t> zone = f.danger;
  for (size_t i = 0; i < zone.size(); ++i) zone[i] = zone[i] || f.robot[i];
  const double centre = renderer.dangerCentreOffset(f.grid);
  // A camera pixel's footprint on the table (2.5 m away, fx 365 px): the bound of the trip.
  const double footprint = (cam.origin().z() - table) / cell.cameras[0].intrinsics.fx;
  int found = 0;
  double worst_in = 0, worst_out = 0;
  for (int v = 0; v < seen.rows; ++v)
    for (int u = 0; u < seen.cols; ++u) {
      const cv::Vec3b p = seen.at<cv::Vec3b>(v, u);
      // Red: the border (and nothing else of the UI) lights red much more than green or blue.
      if (!(p[2] > 60 && p[2] > 3 * std::max(p[0], p[1]))) continue;
      ++found;
      const double d = distanceToCells(zone, f.grid, tableSeen(cam, u, v, table), 10);
      worst_in = std::max(worst_in, centre - d);
      worst_out = std::max(worst_out, d - centre);
    }
  EXPECT_GT(found, 300) << "camera pixels that see the red border";
  // Back on the table, the border lies at its centre offset from the zone within half the
  // border's width plus one camera pixel's footprint either way, and never inside the zone.
  const double half_width = renderer.options().danger_width_px / 2 / 1400 * 2.7;
  EXPECT_LE(worst_in, half_width + footprint) << "m inside the drawn border's centre";
  EXPECT_LE(worst_out, half_width + footprint) << "m outside the drawn border's centre";
  EXPECT_LT(worst_in, centre) << "a red camera pixel sees the inside of the zone";
  EXPECT_LT(centre + half_width + footprint, 0.06);
  // And all around: every visible piece of the border is seen red within two camera pixels.
  cv::Mat red(seen.size(), CV_8U, cv::Scalar(0));
  for (int v = 0; v < seen.rows; ++v)
    for (int u = 0; u < seen.cols; ++u) {
      const cv::Vec3b p = seen.at<cv::Vec3b>(v, u);
      if (p[2] > 60 && p[2] > 3 * std::max(p[0], p[1])) red.at<std::uint8_t>(v, u) = 255;
    }
  cv::dilate(red, red, cv::Mat::ones(5, 5, CV_8U));
  int visible = 0, seen_red = 0;
  for (const Segment& s : offsetContour(zone, f.grid, centre)) {
    const Eigen::Vector2d px = renderer.model().table(s.a);
    if (px.x() < 5 || px.y() < 5 || px.x() > projected.cols - 5 || px.y() > projected.rows - 5)
      continue;  // outside the projector's image: not drawn
    const auto c = cam.project({s.a.x(), s.a.y(), table});
    if (!c || c->x() < 2 || c->y() < 2 || c->x() > seen.cols - 3 || c->y() > seen.rows - 3)
      continue;
    ++visible;
    seen_red += red.at<std::uint8_t>(int(std::lround(c->y())), int(std::lround(c->x()))) != 0;
  }
  EXPECT_GT(visible, 200);
  EXPECT_GE(seen_red, visible * 99 / 100) << seen_red << " of " << visible << " border points";
  std::cout << "round trip: " << found << " red camera pixels, the border " << worst_in * 1000
            << " mm in / " << worst_out * 1000 << " mm out of its centre line at " << centre * 1000
            << " mm from the zone (camera footprint " << footprint * 1000 << " mm); rendering took "
            << render_ms << " ms\n";
}

}  // namespace
}  // namespace cellguard::ui::projector
