// writeStudy(): the files, the PNGs, the page and the errors.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <stdexcept>

#include "app/study/study_chart_parts.hpp"
#include "app/study/study_html.hpp"
#include "app/study/study_report.hpp"
#include "tests/study/study_fixture.hpp"

namespace cellguard::study {
namespace {

namespace fs = std::filesystem;

const char* const kFiles[] = {"study.json",   "study.md",   "study.html",     "total_idle.png",
                              "subtasks.png", "ratios.png", "sensitivity.png"};
const char* const kPngs[] = {"total_idle.png", "subtasks.png", "ratios.png", "sensitivity.png"};

fs::path freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("cellguard_study_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t k = text.find(part); k != std::string::npos; k = text.find(part, k + 1)) ++n;
  return n;
}

/// Whether the image holds a pixel of exactly this colour (the bars' and markers' fill).
bool hasColour(const cv::Mat& img, cv::Vec3b bgr) {
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      if (img.at<cv::Vec3b>(y, x) == bgr) return true;
    }
  }
  return false;
}

size_t colourCount(const cv::Mat& img) {
  std::set<int> colours;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
    }
  }
  return colours.size();
}

const cv::Vec3b kFenced(176, 114, 76), kShared(82, 132, 221), kIdeal(104, 168, 85);

TEST(StudyOutputsTest, WritesEveryFileAndNoTemporaryOne) {
  const fs::path dir = freshDir("all") / "nested";
  const StudyResult study = test::knownStudy();
  writeStudy(study, dir);
  for (const char* f : kFiles) EXPECT_GT(fs::file_size(dir / f), 100u) << f;
  size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
  EXPECT_EQ(entries, std::size(kFiles));
  EXPECT_EQ(nlohmann::json::parse(readAll(dir / "study.json")), studyJson(study));
  EXPECT_EQ(readAll(dir / "study.md"), studyTable(study));
  // A second write replaces the files.
  writeStudy(test::knownStudy(), dir);
  EXPECT_EQ(readAll(dir / "study.md"), studyTable(study));
  fs::remove_all(dir.parent_path());
}

TEST(StudyOutputsTest, PngsHaveTheSizeTheModesColoursAndText) {
  const fs::path dir = freshDir("png");
  writeStudy(test::knownStudy(), dir);
  for (const char* f : kPngs) {
    const cv::Mat img = cv::imread((dir / f).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << f;
    EXPECT_EQ(img.cols, 1200) << f;
    EXPECT_EQ(img.rows, 700) << f;
    EXPECT_EQ(img.at<cv::Vec3b>(2, 2), cv::Vec3b(255, 255, 255)) << f << ": white background";
    EXPECT_GT(colourCount(img), 20u) << f;  // bars, bands, anti-aliased text
    EXPECT_TRUE(hasColour(img, kShared)) << f;
    EXPECT_TRUE(hasColour(img, kIdeal)) << f;
    // Some dark text (titles, labels) is there.
    cv::Mat gray;
    cv::extractChannel(img, gray, 1);
    EXPECT_GT(cv::countNonZero(gray < 60), 500) << f;
  }
  for (const char* f : {"total_idle.png", "subtasks.png"}) {
    EXPECT_TRUE(hasColour(cv::imread((dir / f).string()), kFenced)) << f;
  }
  fs::remove_all(dir);
}

TEST(StudyOutputsTest, PageHasAnSvgPerChartTheModesAndTheTables) {
  const std::string html = studyHtml(test::knownStudy());
  EXPECT_EQ(count(html, "<svg "), 4u);
  EXPECT_EQ(count(html, "</svg>"), 4u);
  for (const char* part : {"fenced", "shared_ideal", "<dt>shared</dt>", "0.76–0.79", "0.36–0.43",
                           "<table>", "110.0 ± 10.0", "0.814", "Task 5: nuts on the shaft (H)",
                           "total_idle.png", "sensitivity.png", "config/cell.yaml", "<style>"}) {
    EXPECT_NE(html.find(part), std::string::npos) << part;
  }
  // Self-contained: nothing is fetched.
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(count(html, "<table>"), 6u);
}

TEST(StudyOutputsTest, PageEscapesText) {
  StudyResult study = test::knownStudy();
  study.info.cell = "cells/<a&b>.yaml";
  const std::string html = studyHtml(study);
  EXPECT_NE(html.find("cells/&lt;a&amp;b&gt;.yaml"), std::string::npos);
  EXPECT_EQ(html.find("<a&b>"), std::string::npos);
}

void expectTicks(const std::vector<double>& ticks, const std::vector<double>& expected) {
  ASSERT_EQ(ticks.size(), expected.size());
  for (size_t k = 0; k < ticks.size(); ++k) EXPECT_NEAR(ticks[k], expected[k], 1e-9) << k;
}

TEST(StudyOutputsTest, AxisTicksAreRoundAndCoverTheRange) {
  expectTicks(niceTicks(0, 410, 6), {0, 100, 200, 300, 400, 500});
  expectTicks(niceTicks(0, 1.1, 6), {0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2});
  expectTicks(niceTicks(0, 150, 6), {0, 25, 50, 75, 100, 125, 150});
  expectTicks(niceTicks(0, 0, 6), {0, 0.2, 0.4, 0.6, 0.8, 1.0});  // an empty range gets [0, 1]
}

TEST(StudyOutputsTest, AnEmptyStudyStillWritesEveryFile) {
  const fs::path dir = freshDir("empty");
  writeStudy(StudyResult{}, dir);
  for (const char* f : kFiles) EXPECT_TRUE(fs::exists(dir / f)) << f;
  for (const char* f : kPngs) EXPECT_EQ(cv::imread((dir / f).string()).cols, 1200) << f;
  EXPECT_EQ(count(readAll(dir / "study.html"), "no data"), 5u);  // 3 charts, 2 sweep panels
  fs::remove_all(dir);
}

TEST(StudyOutputsTest, AFolderThatCannotBeMadeIsNamed) {
  const fs::path dir = freshDir("blocked");
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "x";
  const fs::path out = dir / "file" / "study";
  try {
    writeStudy(test::knownStudy(), out);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(out.string()), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(StudyOutputsTest, AFileThatCannotBeWrittenIsNamed) {
  const fs::path dir = freshDir("file_blocked");
  fs::create_directories(dir / "study.html" / "occupied");  // a folder where the page goes
  try {
    writeStudy(test::knownStudy(), dir);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "study.html").string()), std::string::npos)
        << e.what();
  }
  // The files before it are whole, the temporary one is gone.
  EXPECT_EQ(readAll(dir / "study.md"), studyTable(test::knownStudy()));
  EXPECT_FALSE(fs::exists(dir / ".study.html.tmp"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cellguard::study
