#include "app/coverage/coverage_image.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace cellguard::app::coverage {
namespace {

// BGR colours of the classes and outlines.
const cv::Vec3b kSeenAll(235, 235, 235);
const cv::Vec3b kSeenOnly[2] = {cv::Vec3b(230, 170, 90), cv::Vec3b(80, 170, 250)};
const cv::Vec3b kSeenSome(200, 200, 120);  // teal
const cv::Vec3b kShadowed(60, 40, 220);
const cv::Vec3b kNever(40, 40, 40);
const cv::Vec3b kTableLine(40, 160, 40);
const cv::Vec3b kZoneLine(0, 200, 255);

constexpr int kLegendWidth = 300;
constexpr int kLineHeight = 20;

cv::Vec3b classColour(const geometry::CoverageResult& r, int i) {
  if (r.never_seen.at(i)) return kNever;
  if (r.fused_shadowed.at(i)) return kShadowed;
  if (r.seen_all.at(i)) return kSeenAll;
  if (r.seen.size() <= 2) {
    for (size_t k = 0; k < r.seen.size(); ++k) {
      if (r.seen[k].at(i)) return kSeenOnly[k];
    }
  }
  return kSeenSome;
}

// A cell of the mask with a 4-neighbour outside it (or at the grid's edge).
bool onOutline(const geometry::Mask& m, int x, int y) {
  if (!m.get(x, y)) return false;
  if (x == 0 || y == 0 || x == m.width() - 1 || y == m.height() - 1) return true;
  return !m.get(x - 1, y) || !m.get(x + 1, y) || !m.get(x, y - 1) || !m.get(x, y + 1);
}

void paintCell(cv::Mat& image, int scale, int x, int y, int height, const cv::Vec3b& colour) {
  const int row = (height - 1 - y) * scale;
  for (int dy = 0; dy < scale; ++dy) {
    for (int dx = 0; dx < scale; ++dx) image.at<cv::Vec3b>(row + dy, x * scale + dx) = colour;
  }
}

void drawLegendRow(cv::Mat& image, int x, int& y, const cv::Vec3b& colour, const std::string& text,
                   bool line) {
  const cv::Scalar c(colour[0], colour[1], colour[2]);
  if (line) {
    cv::line(image, {x, y - 5}, {x + 14, y - 5}, c, 2);
  } else {
    cv::rectangle(image, {x, y - 12}, {x + 14, y + 2}, c, cv::FILLED);
    cv::rectangle(image, {x, y - 12}, {x + 14, y + 2}, cv::Scalar(0, 0, 0), 1);
  }
  cv::putText(image, text, {x + 22, y}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  y += kLineHeight;
}

void drawLegend(cv::Mat& image, int x, int scale, const geometry::CoverageResult& r,
                const CoverageOverlay& overlay) {
  int y = 24;
  const size_t n = r.seen.size();
  drawLegendRow(image, x, y, kSeenAll, n == 1 ? "seen" : "seen by all cameras", false);
  if (n == 2) {
    for (size_t k = 0; k < 2; ++k) {
      const std::string name = k < overlay.camera_names.size() ? overlay.camera_names[k] : "";
      drawLegendRow(image, x, y, kSeenOnly[k], "seen only by " + name, false);
    }
  } else if (n > 2) {
    drawLegendRow(image, x, y, kSeenSome, "seen by some cameras", false);
  }
  drawLegendRow(image, x, y, kShadowed, "robot-shadowed (fused) at a pose", false);
  drawLegendRow(image, x, y, kNever, "never seen", false);
  drawLegendRow(image, x, y, kTableLine, "table outline", true);
  drawLegendRow(image, x, y, kZoneLine, "danger zone Z_d at rest", true);
  for (const std::string& note : {std::to_string(r.poses) + " robot poses tested",
                                  std::to_string(scale) + " px per cell; +x right, +y up"}) {
    cv::putText(image, note, {x, y + 6}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
    y += kLineHeight;
  }
}

}  // namespace

int coverageScale(const geometry::WorkspaceGrid& grid) {
  return grid.width() < 300 && grid.height() < 300 ? 2 : 1;
}

bool writeCoverageImage(const std::filesystem::path& path, const geometry::WorkspaceGrid& grid,
                        const geometry::CoverageResult& result, const CoverageOverlay& overlay) {
  const int s = coverageScale(grid);
  const int w = grid.width();
  const int h = grid.height();
  cv::Mat image(std::max(h * s, 200), w * s + kLegendWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      cv::Vec3b colour = classColour(result, y * w + x);
      if (overlay.table.size() == grid.size() && onOutline(overlay.table, x, y)) {
        colour = kTableLine;
      }
      if (overlay.robot_zones.size() == grid.size() && onOutline(overlay.robot_zones, x, y)) {
        colour = kZoneLine;
      }
      paintCell(image, s, x, y, h, colour);
    }
  }
  drawLegend(image, w * s + 12, s, result, overlay);
  try {
    return cv::imwrite(path.string(), image);
  } catch (const cv::Exception&) {
    return false;
  }
}

}  // namespace cellguard::app::coverage
