#pragma once

// The parts the study's charts are built from: titles, value axes, legends and grouped bars,
// drawn on a Canvas (app/study/study_canvas.hpp).

#include <string>
#include <vector>

#include "app/study/study_canvas.hpp"
#include "app/study/study_result.hpp"

namespace cellguard::study {

/// The chart colours.
namespace palette {
constexpr Colour kText = {30, 30, 30};
constexpr Colour kMuted = {100, 100, 100};
constexpr Colour kGrid = {225, 225, 225};
constexpr Colour kAxis = {60, 60, 60};
constexpr Colour kWhisker = {45, 45, 45};
constexpr Colour kBand = {150, 150, 150};
constexpr Colour kTotalBand = {90, 110, 200};
constexpr Colour kIdleBand = {200, 90, 150};
}  // namespace palette

/// One colour per mode (fenced blue, shared orange, shared_ideal green).
Colour modeColour(Mode mode);

/// The plot area [px].
struct PlotArea {
  double left = 90, top = 150, right = Canvas::kWidth - 40, bottom = 590;
};

/// A linear map from data to pixels.
struct Scale {
  double lo = 0, hi = 1;        ///< data range
  double px_lo = 0, px_hi = 1;  ///< the pixels lo and hi map to
  double operator()(double v) const { return px_lo + (v - lo) / (hi - lo) * (px_hi - px_lo); }
};

/// About `target` round tick values from lo to at least hi (steps of 1, 2, 2.5 or 5 × 10^k).
std::vector<double> niceTicks(double lo, double hi, int target);

/// The title (and a smaller subtitle below it) at the top of the picture.
void drawTitle(Canvas& c, const std::string& title, const std::string& subtitle);

/// A value axis from 0 to at least `max` on the left of `area`: grid lines, tick labels with
/// `digits` decimals, the label above the axis. Returns the scale.
Scale drawValueAxis(Canvas& c, const PlotArea& area, double max, const std::string& label,
                    int digits);

/// What a legend entry shows.
enum class Key { kBar, kLine, kDashedLine, kBand, kWhisker, kInterval };
struct LegendEntry {
  std::string label;
  Colour colour;
  Key key = Key::kBar;
};
/// The entries in one row from (x, y), each a small key then its label.
void drawLegend(Canvas& c, double x, double y, const std::vector<LegendEntry>& entries);

/// One bar: its height, and the optional sd whisker and 95 % interval (NaN = not drawn).
struct Bar {
  double value = 0, sd = 0, ci_low = 0, ci_high = 0;
  Colour colour;
};

/// The x extent [px] of group g of n across `area`, and of bar b of m inside it.
double groupLeft(const PlotArea& area, int g, int n);
double groupWidth(const PlotArea& area, int n);
double barCentre(const PlotArea& area, int g, int n, int b, int m);

/// Grouped bars: groups[g][b], the value printed above each bar with `digits` decimals, the
/// sd as a thin whisker with caps, the 95 % CI as a dark thick inner bar. NaN values are left
/// out. Each group's label is centred below it ("\n" splits it over two lines).
void drawBars(Canvas& c, const PlotArea& area, const Scale& y,
              const std::vector<std::vector<Bar>>& groups, const std::vector<std::string>& labels,
              int digits);

/// The largest of the finite values (0 when none).
double finiteMax(const std::vector<double>& values);

/// "no data" in the middle of `area`.
void drawNoData(Canvas& c, const PlotArea& area);

}  // namespace cellguard::study
