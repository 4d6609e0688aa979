#include "app/study/study_sweep_plot.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/study/study_chart_parts.hpp"
#include "app/study/study_format.hpp"

namespace cellguard::study {

namespace {

/// One panel's x range: the sweep's values with a margin (a single value gets one around it).
Scale xScale(const std::vector<SweepPoint>& points, const PlotArea& area) {
  double lo = points.front().value, hi = points.back().value;
  if (!(hi > lo)) {
    const double pad = std::max(0.1, 0.5 * std::abs(lo));
    lo -= pad;
    hi += pad;
  }
  const double pad = 0.08 * (hi - lo);
  return {lo - pad, hi + pad, area.left, area.right};
}

double ratioMax(const std::vector<SweepPoint>& points) {
  std::vector<double> v = {1.1, kPaperTotalRatio.high};
  for (const SweepPoint& p : points) {
    v.insert(v.end(), p.total_ratio.begin(), p.total_ratio.end());
    v.insert(v.end(), p.idle_ratio.begin(), p.idle_ratio.end());
  }
  return finiteMax(v) * 1.08;
}

void drawSeries(Canvas& c, const std::vector<SweepPoint>& points, const Scale& x, const Scale& y,
                Mode mode, bool idle) {
  const int m = static_cast<int>(mode);
  const Stroke stroke{modeColour(mode), 3, idle};
  const SweepPoint* last = nullptr;
  for (const SweepPoint& p : points) {
    const double v = idle ? p.idle_ratio[m] : p.total_ratio[m];
    if (!std::isfinite(v)) {
      last = nullptr;
      continue;
    }
    if (last) {
      const double lv = idle ? last->idle_ratio[m] : last->total_ratio[m];
      c.line(x(last->value), y(lv), x(p.value), y(v), stroke);
    }
    c.marker(x(p.value), y(v), 6, modeColour(mode), idle);
    last = &p;
  }
}

void drawBand(Canvas& c, const PlotArea& area, const Scale& y, const PaperRange& r, Colour col) {
  c.rect(area.left, y(r.high), area.right - area.left, y(r.low) - y(r.high), col, 0.3);
}

void drawPanel(Canvas& c, const PlotArea& area, const std::vector<SweepPoint>& points,
               const std::string& title, const std::string& x_label, double nominal, int digits) {
  c.text((area.left + area.right) / 2, area.top - 40, title, 18, palette::kText, Anchor::kMiddle,
         true);
  const Scale y = drawValueAxis(c, area, ratioMax(points), "ratio to fenced", 1);
  c.text((area.left + area.right) / 2, area.bottom + 56, x_label, 16, palette::kText,
         Anchor::kMiddle, true);
  if (points.empty()) {
    drawNoData(c, area);
    return;
  }
  const Scale x = xScale(points, area);
  drawBand(c, area, y, kPaperTotalRatio, palette::kTotalBand);
  drawBand(c, area, y, kPaperIdleRatio, palette::kIdleBand);
  c.line(area.left, y(1.0), area.right, y(1.0), {palette::kMuted, 1.5, true});
  if (nominal > x.lo && nominal < x.hi) {
    c.line(x(nominal), area.top, x(nominal), area.bottom, {palette::kMuted, 1, true});
    c.text(x(nominal) + 6, area.top + 16, "nominal", 14, palette::kMuted);
  }
  for (const SweepPoint& p : points) {
    c.line(x(p.value), area.bottom, x(p.value), area.bottom + 6, {palette::kAxis, 1.5, false});
    c.text(x(p.value), area.bottom + 26, fixed(p.value, digits), 15, palette::kText,
           Anchor::kMiddle);
  }
  for (Mode m : {Mode::kShared, Mode::kSharedIdeal}) {
    drawSeries(c, points, x, y, m, false);
    drawSeries(c, points, x, y, m, true);
  }
}

}  // namespace

void drawSensitivity(Canvas& c, const StudySummary& s, const StudyInfo& info) {
  c.text(Canvas::kWidth / 2.0, 38, kSensitivityTitle, 26, palette::kText, Anchor::kMiddle, true);
  c.text(Canvas::kWidth / 2.0, 64,
         "mean of each mode / mean of fenced at each point; the same seeds at every point: " +
             seedList(s.sweep_seeds),
         16, palette::kMuted, Anchor::kMiddle);
  drawLegend(c, 90, 96,
             {{"shared: total", modeColour(Mode::kShared), Key::kLine},
              {"shared: idle", modeColour(Mode::kShared), Key::kDashedLine},
              {"shared_ideal: total", modeColour(Mode::kSharedIdeal), Key::kLine},
              {"shared_ideal: idle", modeColour(Mode::kSharedIdeal), Key::kDashedLine}});
  drawLegend(c, 90, 122,
             {{"paper total " + rangeText(kPaperTotalRatio), palette::kTotalBand, Key::kBand},
              {"paper idle " + rangeText(kPaperIdleRatio), palette::kIdleBand, Key::kBand},
              {"fenced = 1", palette::kMuted, Key::kDashedLine}});
  PlotArea left;
  left.top = 205;
  left.bottom = 600;
  left.left = 90;
  left.right = 570;
  PlotArea right = left;
  right.left = 690;
  right.right = Canvas::kWidth - 30;
  drawPanel(c, left, s.speed, "Robot speed", "robot speed scale (× nominal)", 1.0, 2);
  drawPanel(c, right, s.margin, "Danger margin",
            "danger margin Δω [m] (nominal " + fixed(info.nominal_danger_margin, 3) + " m)",
            info.nominal_danger_margin, 3);
}

}  // namespace cellguard::study
