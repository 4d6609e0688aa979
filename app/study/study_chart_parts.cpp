#include "app/study/study_chart_parts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/study/study_format.hpp"

namespace cellguard::study {

namespace {

void drawWhisker(Canvas& c, double x, double lo, double hi, double cap) {
  const Stroke s{palette::kWhisker, 1.5, false};
  c.line(x, lo, x, hi, s);
  c.line(x - cap, lo, x + cap, lo, s);
  c.line(x - cap, hi, x + cap, hi, s);
}

void drawKey(Canvas& c, double x, double y, const LegendEntry& e) {
  switch (e.key) {
    case Key::kBar:
      c.rect(x, y - 12, 22, 14, e.colour);
      break;
    case Key::kLine:
      c.line(x, y - 5, x + 22, y - 5, {e.colour, 3, false});
      break;
    case Key::kDashedLine:
      c.line(x, y - 5, x + 22, y - 5, {e.colour, 3, true});
      break;
    case Key::kBand:
      c.rect(x, y - 12, 22, 14, e.colour, 0.3);
      break;
    case Key::kWhisker:
      drawWhisker(c, x + 11, y + 2, y - 14, 5);
      break;
    case Key::kInterval:
      c.rect(x + 7, y - 14, 8, 16, e.colour, 0.85);
      break;
  }
}

}  // namespace

Colour modeColour(Mode mode) {
  switch (mode) {
    case Mode::kFenced:
      return {76, 114, 176};
    case Mode::kShared:
      return {221, 132, 82};
    case Mode::kSharedIdeal:
      return {85, 168, 104};
  }
  return palette::kMuted;
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + 1.0;
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude * 10.0;
  for (double f : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (f * magnitude >= raw) {
      step = f * magnitude;
      break;
    }
  }
  std::vector<double> ticks;
  const double first = std::floor(lo / step) * step;
  for (int k = 0; k < 100; ++k) {
    const double v = first + k * step;
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    if (v >= hi - step * 1e-9) break;
  }
  return ticks;
}

void drawTitle(Canvas& c, const std::string& title, const std::string& subtitle) {
  c.text(Canvas::kWidth / 2.0, 38, title, 26, palette::kText, Anchor::kMiddle, true);
  if (!subtitle.empty()) {
    c.text(Canvas::kWidth / 2.0, 66, subtitle, 16, palette::kMuted, Anchor::kMiddle);
  }
}

Scale drawValueAxis(Canvas& c, const PlotArea& area, double max, const std::string& label,
                    int digits) {
  const std::vector<double> ticks = niceTicks(0.0, max > 0 ? max : 1.0, 6);
  // As many decimals as the step needs (0.25, not a rounded 0.2 and 0.8).
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  while (digits < 4 &&
         std::abs(step * std::pow(10.0, digits) - std::round(step * std::pow(10.0, digits))) > 1e-6)
    ++digits;
  const Scale y{0.0, ticks.back(), area.bottom, area.top};
  for (double t : ticks) {
    c.line(area.left, y(t), area.right, y(t), {palette::kGrid, 1, false});
    c.line(area.left - 6, y(t), area.left, y(t), {palette::kAxis, 1.5, false});
    c.text(area.left - 10, y(t) + 5, fixed(t, digits), 15, palette::kText, Anchor::kEnd);
  }
  c.line(area.left, area.top, area.left, area.bottom, {palette::kAxis, 1.5, false});
  c.line(area.left, area.bottom, area.right, area.bottom, {palette::kAxis, 1.5, false});
  c.text(area.left - 10, area.top - 14, label, 16, palette::kText, Anchor::kStart, true);
  return y;
}

void drawLegend(Canvas& c, double x, double y, const std::vector<LegendEntry>& entries) {
  for (const LegendEntry& e : entries) {
    drawKey(c, x, y, e);
    c.text(x + 30, y, e.label, 15, palette::kText);
    x += 30 + c.textWidth(e.label, 15) + 26;
  }
}

double groupWidth(const PlotArea& area, int n) { return (area.right - area.left) / std::max(1, n); }

double groupLeft(const PlotArea& area, int g, int n) { return area.left + g * groupWidth(area, n); }

double barCentre(const PlotArea& area, int g, int n, int b, int m) {
  const double w = groupWidth(area, n), bars = 0.7 * w, bw = bars / std::max(1, m);
  return groupLeft(area, g, n) + 0.15 * w + (b + 0.5) * bw;
}

void drawBars(Canvas& c, const PlotArea& area, const Scale& y,
              const std::vector<std::vector<Bar>>& groups, const std::vector<std::string>& labels,
              int digits) {
  const int n = static_cast<int>(groups.size());
  for (int g = 0; g < n; ++g) {
    const int m = static_cast<int>(groups[g].size());
    const double bw = 0.7 * groupWidth(area, n) / std::max(1, m) * 0.84;
    for (int b = 0; b < m; ++b) {
      const Bar& bar = groups[g][b];
      if (!std::isfinite(bar.value)) continue;
      const double x = barCentre(area, g, n, b, m);
      c.rect(x - bw / 2, y(bar.value), bw, y(0) - y(bar.value), bar.colour);
      double top = y(bar.value);
      if (std::isfinite(bar.ci_low) && std::isfinite(bar.ci_high)) {
        const double lo = y(std::max(y.lo, bar.ci_low)), hi = y(bar.ci_high);
        c.rect(x - bw * 0.09, hi, bw * 0.18, lo - hi, palette::kWhisker, 0.85);
        top = std::min(top, hi);
      }
      if (std::isfinite(bar.sd) && bar.sd > 0) {
        const double hi = y(bar.value + bar.sd);
        drawWhisker(c, x, y(std::max(y.lo, bar.value - bar.sd)), hi, bw * 0.18);
        top = std::min(top, hi);
      }
      c.text(x, top - 8, fixed(bar.value, digits), 14, palette::kText, Anchor::kMiddle);
    }
    const std::string& label = g < static_cast<int>(labels.size()) ? labels[g] : "";
    const double mid = groupLeft(area, g, n) + groupWidth(area, n) / 2;
    const size_t split = label.find('\n');
    c.text(mid, area.bottom + 28, label.substr(0, split), 16, palette::kText, Anchor::kMiddle,
           true);
    if (split != std::string::npos) {
      c.text(mid, area.bottom + 50, label.substr(split + 1), 15, palette::kText, Anchor::kMiddle);
    }
  }
}

double finiteMax(const std::vector<double>& values) {
  double m = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) m = std::max(m, v);
  }
  return m;
}

void drawNoData(Canvas& c, const PlotArea& area) {
  c.text((area.left + area.right) / 2, (area.top + area.bottom) / 2, "no data", 22, palette::kMuted,
         Anchor::kMiddle);
}

}  // namespace cellguard::study
