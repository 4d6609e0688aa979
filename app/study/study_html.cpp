#include "app/study/study_html.hpp"

#include "app/study/study_canvas.hpp"
#include "app/study/study_format.hpp"
#include "app/study/study_plots.hpp"
#include "app/study/study_summary.hpp"
#include "app/study/study_table.hpp"

namespace cellguard::study {

namespace {

constexpr const char* kStyle = R"(
body { font-family: Helvetica, Arial, sans-serif; color: #1e1e1e; max-width: 1250px;
       margin: 1.5em auto; padding: 0 1em; line-height: 1.45; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #ddd; }
h3 { font-size: 1.05em; margin-top: 1.2em; }
.meta { color: #555; }
dt { font-weight: bold; font-family: monospace; font-size: 1.05em; }
dd { margin: 0 0 0.6em 1.5em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.92em; }
th, td { border: 1px solid #d0d0d0; padding: 0.25em 0.6em; text-align: right; }
th { background: #f2f2f2; }
td:first-child, th:first-child { text-align: left; }
figure { margin: 1em 0 2em; }
figure svg { width: 100%; height: auto; border: 1px solid #e4e4e4; }
figcaption { color: #555; font-size: 0.9em; }
)";

std::string htmlTable(const TextTable& t) {
  std::string out = "<h3>" + escapeXml(t.title) + "</h3>\n<table>\n<tr>";
  for (const std::string& h : t.header) out += "<th>" + escapeXml(h) + "</th>";
  out += "</tr>\n";
  for (const auto& row : t.rows) {
    out += "<tr>";
    for (const std::string& cell : row) out += "<td>" + escapeXml(cell) + "</td>";
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string modesSection() {
  std::string out = "<h2>The modes</h2>\n<dl>\n";
  for (Mode m : kModes) {
    out += "<dt>" + std::string(modeName(m)) + "</dt><dd>" + escapeXml(modeDescription(m)) +
           ".</dd>\n";
  }
  return out + "</dl>\n";
}

std::string ratiosSection(const TextTable& ratios) {
  return "<h2>Against the paper</h2>\n<p>Hietanen et al. report that the shared workspace "
         "made the assembly 21–24 % faster in total time (ratio shared / fenced " +
         rangeText(kPaperTotalRatio) + ") and cut the robot's idle time by 57–64 % (ratio " +
         rangeText(kPaperIdleRatio) +
         "). The ratios here are the ratio of each mode's mean to fenced's mean, and the mean "
         "and 95 % confidence interval of the paired per-seed ratios (the same seed in both "
         "modes, both runs finished).</p>\n" +
         htmlTable(ratios);
}

std::string chartsSection(const StudySummary& s, const StudyInfo& info) {
  std::string out = "<h2>Charts</h2>\n";
  for (const StudyChart& chart : studyCharts()) {
    out += "<figure>\n" + chartSvg(chart, s, info) + "<figcaption>" + escapeXml(chart.title) +
           " (also as <a href=\"" + chart.file + "\">" + chart.file + "</a>)</figcaption>\n" +
           "</figure>\n";
  }
  return out;
}

}  // namespace

std::string studyHtml(const StudyResult& result) {
  const StudySummary s = summariseStudy(result);
  const std::vector<TextTable> tables = studyTables(s, result.info);
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>cellguard study: the engine assembly</title>\n<style>" +
      std::string(kStyle) +
      "</style>\n</head>\n<body>\n<h1>cellguard study: the engine assembly</h1>\n"
      "<p class=\"meta\">" +
      escapeXml(studyLine(result.info)) +
      " The assembly of Hietanen et al. (five sub-tasks, H: by hand, R: by the robot) is run "
      "in closed-loop simulation in each mode with the same seeds.</p>\n";
  out += modesSection();
  out += ratiosSection(tables.at(kRatiosTable));
  out += chartsSection(s, result.info);
  out += "<h2>Tables</h2>\n";
  for (size_t k = 0; k < tables.size(); ++k) {
    if (k != kRatiosTable) out += htmlTable(tables[k]);
  }
  return out + "</body>\n</html>\n";
}

}  // namespace cellguard::study
