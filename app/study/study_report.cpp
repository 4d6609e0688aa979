// writeStudy(): every output file of the study (app/study/study_report.hpp).

#include "app/study/study_report.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

#include "app/study/study_html.hpp"
#include "app/study/study_plots.hpp"
#include "app/study/study_summary.hpp"

namespace cellguard::study {

namespace fs = std::filesystem;

namespace {

/// Writes `bytes` to `dir`/`name` through a temporary file in `dir` and a rename, so that a
/// reader never sees a half-written file.
void writeFile(const fs::path& dir, const std::string& name, const void* bytes, size_t size) {
  const fs::path target = dir / name;
  const fs::path tmp = dir / ("." + name + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(static_cast<const char*>(bytes), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw std::runtime_error("study: cannot write " + target.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("study: cannot write " + target.string() + ": " + ec.message());
  }
}

void writeText(const fs::path& dir, const std::string& name, const std::string& text) {
  writeFile(dir, name, text.data(), text.size());
}

}  // namespace

void writeStudy(const StudyResult& result, const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    throw std::runtime_error("study: cannot create the folder " + out.string() +
                             (ec ? ": " + ec.message() : ": not a folder"));
  }
  writeText(out, "study.json", studyJson(result).dump(2) + "\n");
  writeText(out, "study.md", studyTable(result));
  writeText(out, "study.html", studyHtml(result));
  const StudySummary summary = summariseStudy(result);
  for (const StudyChart& chart : studyCharts()) {
    const std::vector<unsigned char> png = chartPng(chart, summary, result.info);
    writeFile(out, chart.file, png.data(), png.size());
  }
}

}  // namespace cellguard::study
