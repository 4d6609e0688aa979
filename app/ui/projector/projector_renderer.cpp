#include "app/ui/projector/projector_renderer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "app/ui/projector/table_contours.hpp"
#include "app/ui/projector/table_text.hpp"

namespace cellguard::ui::projector {
namespace {

using perception::SafetyState;

// Fixed point with 4 fractional bits, so that lines land between pixels where they should.
constexpr int kShift = 4;
cv::Point fixedPoint(const Eigen::Vector2d& p) {
  return {int(std::lround(p.x() * (1 << kShift))), int(std::lround(p.y() * (1 << kShift)))};
}

void drawSegments(cv::Mat& image, const ProjectorModel& model, const std::vector<Segment>& segs,
                  const cv::Scalar& colour, double width_px) {
  const int thickness = std::max(1, int(std::lround(width_px)));
  for (const Segment& s : segs)
    cv::line(image, fixedPoint(model.table(s.a)), fixedPoint(model.table(s.b)), colour, thickness,
             cv::LINE_AA, kShift);
}

// A disk on the table as a polygon of projected points.
std::vector<cv::Point> diskPolygon(const ProjectorModel& model, const Eigen::Vector2d& c,
                                   double radius) {
  std::vector<cv::Point> poly;
  constexpr int kSides = 64;
  for (int i = 0; i < kSides; ++i) {
    const double a = 2 * M_PI * i / kSides;
    poly.push_back(fixedPoint(model.table(c + radius * Eigen::Vector2d(std::cos(a), std::sin(a)))));
  }
  return poly;
}

cv::Scalar lookColour(ButtonLook look) {
  switch (look) {
    case ButtonLook::kIdle:
      return {170, 170, 170};
    case ButtonLook::kTouched:
      return {0, 255, 255};
    case ButtonLook::kHeld:
      return {0, 255, 0};
    case ButtonLook::kObstructed:
      return {255, 0, 255};
    case ButtonLook::kFired:
      return {255, 255, 255};
  }
  return {170, 170, 170};
}

cv::Scalar stateColour(SafetyState s) {
  switch (s) {
    case SafetyState::kRun:
      return {0, 255, 0};
    case SafetyState::kHalt:
      return {0, 140, 255};
    case SafetyState::kWaitConfirm:
      return {255, 255, 0};
    case SafetyState::kStop:
      return {255, 255, 255};
    case SafetyState::kFault:
      return {255, 0, 255};
  }
  return {255, 255, 255};
}

}  // namespace

std::string statusText(const UiFrame& f) {
  std::string s;
  switch (f.state) {
    case SafetyState::kRun:
      s = "RUN";
      break;
    case SafetyState::kHalt:
      s = "HALT";
      break;
    case SafetyState::kWaitConfirm:
      s = "WAIT CONFIRM";
      break;
    case SafetyState::kStop:
      s = "STOP";
      break;
    case SafetyState::kFault:
      s = "FAULT";
      break;
  }
  if (f.learning) s = "LEARNING - " + s;
  for (size_t i = 0; i < f.reasons.size() && f.state != SafetyState::kRun; ++i)
    s += (i == 0 ? ": " : ", ") + f.reasons[i];
  return s;
}

ProjectorRenderer::ProjectorRenderer(const calib::ProjectorResult& calibration,
                                     RenderOptions options)
    : model_(calibration), options_(std::move(options)) {
  if (options_.operator_side.norm() < 1e-9) options_.operator_side = {0, 1};
  options_.operator_side.normalize();
}

double ProjectorRenderer::dangerCentreOffset(const geometry::GridConfig& g) const {
  // The smallest scale over the part of the grid the projector lights (9 × 9 samples; the
  // homography's scale changes smoothly, so its extremes there are at the samples' edges).
  // Points off the image or behind the projector draw nothing and do not count.
  double scale = 1e12;
  const Eigen::Matrix3d& h = model_.calibration().H_projector_table;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j) {
      const Eigen::Vector2d p(g.origin_x + g.width * g.cell_size * i / 8.0,
                              g.origin_y + g.height * g.cell_size * j / 8.0);
      if ((h * p.homogeneous()).z() <= 0) continue;
      const Eigen::Vector2d px = model_.table(p);
      if (px.x() < 0 || px.y() < 0 || px.x() > model_.width() || px.y() > model_.height()) continue;
      scale = std::min(scale, model_.minPixelsPerMetre(p));
    }
  if (scale == 1e12)
    scale = model_.minPixelsPerMetre(
        {g.origin_x + g.width * g.cell_size / 2, g.origin_y + g.height * g.cell_size / 2});
  // Two pixels more than half the width: OpenCV's antialiased thick line lights pixels up to
  // about a pixel beyond its nominal width, and a lit pixel lights its whole footprint (up to
  // 0.71 px from its centre).
  const double line =
      options_.danger_outset + (options_.danger_width_px / 2.0 + 2.0) / std::max(scale, 1e-6);
  // Around Z_d's convex corners the contour's chords cut inwards by up to this much.
  return line + interpolationSlack(g, line);
}

cv::Mat ProjectorRenderer::render(const UiFrame& frame) const {
  cv::Mat image(model_.height(), model_.width(), CV_8UC3, cv::Scalar(0, 0, 0));
  drawRegions(image, frame);
  drawMarkers(image);
  drawZones(image, frame);
  drawButtons(image, frame);
  drawStatus(image, frame);
  return image;
}

void ProjectorRenderer::drawZones(cv::Mat& image, const UiFrame& f) const {
  drawSegments(image, model_, offsetContour(f.robot, f.grid, 0.0), robotColour(),
               options_.robot_width_px);
  // Z_d excludes Z_r (a ring around it): the border a person must not cross goes around both.
  std::vector<std::uint8_t> zone = f.danger;
  if (f.robot.size() == zone.size())
    for (size_t i = 0; i < zone.size(); ++i) zone[i] = zone[i] || f.robot[i];
  // Red last among the zones, so that nothing covers the danger border.
  drawSegments(image, model_, offsetContour(zone, f.grid, dangerCentreOffset(f.grid)),
               dangerColour(), options_.danger_width_px);
}

void ProjectorRenderer::drawRegions(cv::Mat& image, const UiFrame& f) const {
  const size_t n = size_t(f.grid.width) * size_t(f.grid.height);
  for (const RegionView& r : f.confirm) {
    std::vector<std::uint8_t> mask(n, 0);
    for (int c : r.cells)
      if (c >= 0 && size_t(c) < n) mask[size_t(c)] = 1;
    if (r.pressed) {
      const double s = f.grid.cell_size;
      for (int c : r.cells) {
        if (c < 0 || size_t(c) >= n) continue;
        const double x = f.grid.origin_x + (c % f.grid.width) * s;
        const double y = f.grid.origin_y + (c / f.grid.width) * s;
        const std::vector<cv::Point> quad = {
            fixedPoint(model_.table({x, y})), fixedPoint(model_.table({x + s, y})),
            fixedPoint(model_.table({x + s, y + s})), fixedPoint(model_.table({x, y + s}))};
        cv::fillConvexPoly(image, quad, regionColour() * 0.6, cv::LINE_8, kShift);
      }
    }
    drawSegments(image, model_, offsetContour(mask, f.grid, 0.0), regionColour(),
                 options_.region_width_px);
  }
}

void ProjectorRenderer::drawButtons(cv::Mat& image, const UiFrame& f) const {
  const Eigen::Vector2d towards = options_.operator_side;
  const Eigen::Vector2d right(-towards.y(), towards.x());
  for (const ButtonView& b : f.buttons) {
    if (b.radius <= 0) continue;
    const Eigen::Vector2d c(b.x, b.y);
    const cv::Scalar colour = lookColour(b.look);
    const std::vector<cv::Point> disk = diskPolygon(model_, c, b.radius);
    const bool filled = b.look == ButtonLook::kHeld || b.look == ButtonLook::kFired;
    if (filled)
      cv::fillPoly(image, std::vector<std::vector<cv::Point>>{disk}, colour, cv::LINE_AA, kShift);
    if (b.look == ButtonLook::kTouched) {
      // The covered share as an inner disk growing with the coverage.
      const double inner = b.radius * std::sqrt(std::clamp(b.coverage, 0.0, 1.0));
      if (inner > 0)
        cv::fillPoly(image, std::vector<std::vector<cv::Point>>{diskPolygon(model_, c, inner)},
                     colour * 0.5, cv::LINE_AA, kShift);
    }
    if (b.look == ButtonLook::kObstructed) {
      // Hatched: stripes across the disk (light on, light off) that no other look has.
      for (double t = -b.radius; t <= b.radius; t += b.radius / 3) {
        const double h = std::sqrt(std::max(0.0, b.radius * b.radius - t * t));
        cv::line(image, fixedPoint(model_.table(c + t * right - h * towards)),
                 fixedPoint(model_.table(c + t * right + h * towards)), colour, 2, cv::LINE_AA,
                 kShift);
      }
    }
    cv::polylines(image, disk, true, colour, 3, cv::LINE_AA, kShift);
    const double gap = b.radius + 0.6 * options_.label_letter;
    TextPlacement name{Eigen::Vector3d(0, 0, 0), right, options_.label_letter, true};
    name.centre.head<2>() = c - gap * towards;
    drawTableText(image, model_, b.name, name, colour);
    if (b.look != ButtonLook::kIdle) {
      TextPlacement word = name;
      word.centre.head<2>() = c + gap * towards;
      std::string w = toString(b.look);
      std::transform(w.begin(), w.end(), w.begin(),
                     [](unsigned char ch) { return std::toupper(ch); });
      drawTableText(image, model_, w, word, colour);
    }
  }
}

void ProjectorRenderer::drawMarkers(cv::Mat& image) const {
  const Eigen::Vector2d towards = options_.operator_side;
  const Eigen::Vector2d right(-towards.y(), towards.x());
  const cv::Scalar white(255, 255, 255);
  const double arm = options_.marker_size / 2;
  for (size_t i = 0; i < options_.markers.size(); ++i) {
    const Eigen::Vector2d c = options_.markers[i].head<2>();
    // A symmetric cross-hair and ring, so that the lit pixels' centre is the marker's point;
    // thin lines, so that the ring stays open at a projector's few pixels per centimetre.
    for (const Eigen::Vector2d& d : {right, towards})
      cv::line(image, fixedPoint(model_.table(c - arm * d)), fixedPoint(model_.table(c + arm * d)),
               white, 1, cv::LINE_AA, kShift);
    cv::polylines(image, diskPolygon(model_, c, 0.8 * arm), true, white, 1, cv::LINE_AA, kShift);
    // The number (as tall as the cross-hair) beyond its upper right, as the operator reads it.
    const double gap = arm + 0.7 * options_.marker_size;
    TextPlacement number{Eigen::Vector3d(0, 0, 0), right, options_.marker_size, true};
    number.centre.head<2>() = c + gap * right - gap * towards;
    drawTableText(image, model_, std::to_string(i + 1), number, white);
  }
}

void ProjectorRenderer::drawStatus(cv::Mat& image, const UiFrame& f) const {
  const Eigen::Vector2d towards = options_.operator_side;
  const Eigen::Vector2d right(-towards.y(), towards.x());
  const std::string text = statusText(f);
  const Eigen::Vector3d centre(options_.status_at.x(), options_.status_at.y(),
                               f.table_height + options_.status_height);
  const cv::Scalar colour = stateColour(f.state);
  // The strip's frame: the text box grown by half a letter, through the full projection.
  const Eigen::Vector2d box =
      textBox(text, options_.status_letter) + Eigen::Vector2d::Constant(options_.status_letter);
  const Eigen::Vector2d up = -towards;
  std::vector<cv::Point> frame_px;
  for (const Eigen::Vector2d& s : {Eigen::Vector2d(-1, 1), Eigen::Vector2d(1, 1),
                                   Eigen::Vector2d(1, -1), Eigen::Vector2d(-1, -1)}) {
    const Eigen::Vector2d xy =
        centre.head<2>() + 0.5 * (s.x() * box.x() * right + s.y() * box.y() * up);
    const auto px = model_.point({xy.x(), xy.y(), centre.z()});
    if (!px) return;
    frame_px.push_back(fixedPoint(*px));
  }
  cv::polylines(image, frame_px, true, colour, 3, cv::LINE_AA, kShift);
  drawTableText(image, model_, text, {centre, right, options_.status_letter, false}, colour);
}

}  // namespace cellguard::ui::projector
