#include "app/study/study_plots.hpp"

#include <algorithm>
#include <cmath>

#include "app/study/study_chart_parts.hpp"
#include "app/study/study_format.hpp"
#include "app/study/study_sweep_plot.hpp"

namespace cellguard::study {

namespace {

int index(Mode m) { return static_cast<int>(m); }

std::vector<LegendEntry> modeLegend(const std::vector<Mode>& modes) {
  std::vector<LegendEntry> out;
  for (Mode m : modes) out.push_back({modeName(m), modeColour(m), Key::kBar});
  return out;
}

Bar bar(const Summary& s, Mode m, bool interval) {
  const double nan = std::nan("");
  return {s.mean, s.sd, interval ? s.ci_low : nan, interval ? s.ci_high : nan, modeColour(m)};
}

double barsMax(const std::vector<std::vector<Bar>>& groups) {
  std::vector<double> tops;
  for (const auto& g : groups) {
    for (const Bar& b : g) {
      tops.push_back(b.value);
      tops.push_back(b.value + (std::isfinite(b.sd) ? b.sd : 0.0));
      tops.push_back(b.ci_high);
    }
  }
  return finiteMax(tops);
}

std::string finishedText(const StudySummary& s) {
  std::string out;
  for (Mode m : kModes) {
    const ModeSummary& x = s.modes[index(m)];
    out += (out.empty() ? "" : ", ") + std::string(modeName(m)) + " " + std::to_string(x.finished) +
           "/" + std::to_string(x.runs);
  }
  return "finished runs: " + out;
}

void drawTotalIdle(Canvas& c, const StudySummary& s, const StudyInfo&) {
  drawTitle(c, "Total task time and robot idle time per mode",
            finishedText(s) + "; bar: mean, whisker: ± sd, dark inner bar: 95 % CI of the mean");
  std::vector<std::vector<Bar>> groups(2);
  for (Mode m : kModes) {
    groups[0].push_back(bar(s.modes[index(m)].total, m, true));
    groups[1].push_back(bar(s.modes[index(m)].idle, m, true));
  }
  std::vector<LegendEntry> legend = modeLegend({kModes.begin(), kModes.end()});
  legend.push_back({"± sd", palette::kWhisker, Key::kWhisker});
  legend.push_back({"95 % CI of the mean", palette::kWhisker, Key::kInterval});
  const PlotArea area;
  drawLegend(c, area.left, 98, legend);
  const Scale y = drawValueAxis(c, area, barsMax(groups) * 1.08, "time [s]", 0);
  drawBars(c, area, y, groups, {"Total task time", "Robot idle time"}, 1);
  if (barsMax(groups) <= 0) drawNoData(c, area);
}

void drawSubtasks(Canvas& c, const StudySummary& s, const StudyInfo&) {
  drawTitle(c, "Sub-task times per mode",
            "bar: mean over the runs that reached the sub-task, whisker: ± sd; "
            "H: by hand, R: by the robot");
  std::vector<std::vector<Bar>> groups(kTaskCount);
  std::vector<std::string> labels;
  for (int t = 0; t < kTaskCount; ++t) {
    for (Mode m : kModes) groups[t].push_back(bar(s.modes[index(m)].tasks[t], m, false));
    std::string label = taskLabel(t);
    const size_t colon = label.find(": ");
    if (colon != std::string::npos) label.replace(colon, 2, "\n");
    labels.push_back(label);
  }
  const PlotArea area;
  drawLegend(c, area.left, 98, modeLegend({kModes.begin(), kModes.end()}));
  const Scale y = drawValueAxis(c, area, barsMax(groups) * 1.08, "time [s]", 0);
  drawBars(c, area, y, groups, labels, 1);
  if (barsMax(groups) <= 0) drawNoData(c, area);
}

void drawPaperBand(Canvas& c, const PlotArea& area, const Scale& y, int g, const PaperRange& r) {
  const double left = groupLeft(area, g, 2) + 0.08 * groupWidth(area, 2);
  const double width = 0.84 * groupWidth(area, 2);
  c.rect(left, y(r.high), width, y(r.low) - y(r.high), palette::kBand, 0.5);
}

void drawRatios(Canvas& c, const StudySummary& s, const StudyInfo&) {
  drawTitle(c, "Shared workspace against the fenced baseline",
            "bar: ratio of the means (mode / fenced), dark inner bar: 95 % CI of the paired "
            "per-seed ratios; grey band: the paper's range");
  const std::vector<Mode> modes = {Mode::kShared, Mode::kSharedIdeal};
  std::vector<std::vector<Bar>> groups(2);
  const double nan = std::nan("");
  for (Mode m : modes) {
    const RatioSummary& r = s.ratios[index(m)];
    groups[0].push_back(
        {r.total, nan, r.per_seed_total.ci_low, r.per_seed_total.ci_high, modeColour(m)});
    groups[1].push_back(
        {r.idle, nan, r.per_seed_idle.ci_low, r.per_seed_idle.ci_high, modeColour(m)});
  }
  std::vector<LegendEntry> legend = modeLegend(modes);
  legend.push_back({"paper's range", palette::kBand, Key::kBand});
  legend.push_back({"95 % CI of the per-seed ratios", palette::kWhisker, Key::kInterval});
  legend.push_back({"fenced = 1", palette::kMuted, Key::kDashedLine});
  const PlotArea area;
  drawLegend(c, area.left, 98, legend);
  const Scale y =
      drawValueAxis(c, area, std::max(1.1, barsMax(groups) * 1.08), "ratio to fenced", 1);
  c.line(area.left, y(1.0), area.right, y(1.0), {palette::kMuted, 1.5, true});
  drawBars(c, area, y, groups,
           {"Total task time\npaper: " + rangeText(kPaperTotalRatio),
            "Robot idle time\npaper: " + rangeText(kPaperIdleRatio)},
           3);
  // Over the bars (translucent), so that a bar reaching into the paper's range shows it.
  drawPaperBand(c, area, y, 0, kPaperTotalRatio);
  drawPaperBand(c, area, y, 1, kPaperIdleRatio);
  if (barsMax(groups) <= 0) drawNoData(c, area);
}

}  // namespace

const std::vector<StudyChart>& studyCharts() {
  static const std::vector<StudyChart> kCharts = {
      {"total_idle.png", "Total task time and robot idle time per mode", drawTotalIdle},
      {"subtasks.png", "Sub-task times per mode", drawSubtasks},
      {"ratios.png", "Shared workspace against the fenced baseline", drawRatios},
      {"sensitivity.png", kSensitivityTitle, drawSensitivity},
  };
  return kCharts;
}

std::vector<unsigned char> chartPng(const StudyChart& chart, const StudySummary& summary,
                                    const StudyInfo& info) {
  PngCanvas canvas;
  chart.draw(canvas, summary, info);
  return canvas.png();
}

std::string chartSvg(const StudyChart& chart, const StudySummary& summary, const StudyInfo& info) {
  SvgCanvas canvas;
  chart.draw(canvas, summary, info);
  return canvas.svg(chart.title);
}

}  // namespace cellguard::study
