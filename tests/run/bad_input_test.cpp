#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <typeinfo>
#include <vector>

#include "app/dataset/dataset_reader.hpp"
#include "app/run/process_dataset.hpp"
#include "tests/run/run_support.hpp"

namespace cellguard::run {
namespace {

namespace fs = std::filesystem;

/// One small simulated dataset (with clouds), copied per test and then broken.
class BadInputTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    source_ = test::simulateDataset("empty_cell", 1.5, test::freshDir("bad_source"), true);
  }

  void SetUp() override {
    data_ = test::freshDir(std::string("bad_") +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(data_);
    fs::copy(source_, data_, fs::copy_options::recursive);
    out_ = data_.parent_path() / (data_.filename().string() + "_out");
    fs::remove_all(out_);
  }

  ProcessOptions options(bool keep_going, bool clouds = false) const {
    ProcessOptions o;
    o.runner.out = out_;
    o.runner.video = false;
    o.runner.progress = false;
    o.keep_going = keep_going;
    o.list.clouds = clouds;
    return o;
  }

  /// Overwrites frame 8's cloud from the first `text` on with `with` (same length: the body
  /// keeps its size). False when the file does not hold `text`.
  bool editCloud(const std::string& text, const std::string& with) {
    const fs::path pcd = data_ / "clouds" / "000008.pcd";
    std::string bytes;
    {
      std::ifstream in(pcd, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::size_t at = bytes.find(text);
    if (at == std::string::npos) return false;
    bytes.replace(at, with.size(), with);
    std::ofstream(pcd, std::ios::binary) << bytes;
    return true;
  }

  /// Stops with a message containing every part; --keep-going records it as a fault event
  /// and still lists every frame in frames.csv.
  void expectError(const std::vector<std::string>& parts, bool clouds = false,
                   int frames_listed = 45) {
    try {
      processDataset(data_, options(false, clouds));
      ADD_FAILURE() << "no error";
    } catch (const dataset::InputError& e) {
      for (const auto& p : parts)
        EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
    const RunSummary s = processDataset(data_, options(true, clouds));
    EXPECT_GE(s.faults, 1);
    EXPECT_EQ(s.frames, frames_listed);
    bool found = false;
    for (const auto& line : test::readLines(out_ / "events.jsonl")) {
      found |= line.find("\"kind\":\"fault\"") != std::string::npos &&
               line.find(parts.front()) != std::string::npos;
    }
    EXPECT_TRUE(found) << "no fault event naming " << parts.front();
  }

  static fs::path source_;
  fs::path data_;
  fs::path out_;
};

fs::path BadInputTest::source_;

TEST_F(BadInputTest, IntactDatasetRuns) {
  const RunSummary s = processDataset(data_, options(false));
  EXPECT_EQ(s.frames, 45);
  EXPECT_EQ(s.faults, 0);
}

TEST_F(BadInputTest, MissingFile) {
  fs::remove(data_ / "depth" / "000005.png");
  expectError({"000005.png", "frame 5", "missing file"});
}

TEST_F(BadInputTest, TruncatedPcd) {
  const fs::path pcd = data_ / "clouds" / "000007.pcd";
  fs::resize_file(pcd, fs::file_size(pcd) / 2);
  expectError({"000007.pcd", "frame 7"}, /*clouds=*/true);
}

// PCL's reader crashes on a float field that is not 4 or 8 bytes long (found by fuzz_pcd).
TEST_F(BadInputTest, PcdFloatFieldOfOneByte) {
  ASSERT_TRUE(editCloud("\nSIZE 4 4 4\n", "\nSIZE 4 1 4\n"));
  expectError({"000008.pcd", "frame 8", "TYPE F has SIZE 1"}, /*clouds=*/true);
}

// A binary body that begins like a header line: PCL's reader reads on past DATA and took it for
// one (found by fuzz_pcd: a std::out_of_range thrown out of PCL's header parser).
TEST_F(BadInputTest, PcdBodyThatReadsAsAHeaderLine) {
  // The body's first 8 bytes become an empty line and "SIZE 1".
  ASSERT_TRUE(editCloud("\nDATA binary\n", "\nDATA binary\n\nSIZE 1\n"));
  expectError({"000008.pcd", "frame 8", "begins with 'SIZE', which PCL's reader would take"},
              /*clouds=*/true);
}

// A header line of blanks only: PCL's reader stops reading the header there and crashed on the
// rest (found by fuzz_pcd: a SEGV).
TEST_F(BadInputTest, PcdHeaderLineOfBlanksOnly) {
  ASSERT_TRUE(editCloud("\nVERSION", "\n \nERSION"));
  expectError({"000008.pcd", "frame 8", "a header line of blanks only"}, /*clouds=*/true);
}

// A file that starts almost as a PNG does: OpenCV's DICOM decoder claimed one such (found by
// fuzz_depth_png) and aborted the process.
TEST_F(BadInputTest, ImageThatIsNoPngOrTiff) {
  std::ofstream(data_ / "depth" / "000009.png", std::ios::binary)
      << std::string("\x89PNG\rDR\0\0\0\x04\0\0\0\x03\x10", 15) << std::string(64, '\xff');
  expectError({"000009.png", "frame 9", "not a PNG or TIFF image"});
}

TEST_F(BadInputTest, ImageSizeNotMatchingCamera) {
  cv::imwrite((data_ / "depth" / "000009.png").string(),
              cv::Mat(100, 120, CV_16UC1, cv::Scalar(1000)));
  expectError({"000009.png", "120x100", "512x424"});
}

TEST_F(BadInputTest, EightBitImageIsNotDepth) {
  cv::imwrite((data_ / "depth" / "000009.png").string(),
              cv::Mat(424, 512, CV_8UC1, cv::Scalar(10)));
  expectError({"000009.png", "16-bit"});
}

TEST_F(BadInputTest, TimestampGap) {
  auto lines = test::readLines(data_ / "frames.csv");
  for (size_t k = 21; k < lines.size(); ++k) {
    const auto comma = lines[k].find(',');
    const double t = std::stod(lines[k].substr(comma + 1)) + 2.0;
    lines[k] = lines[k].substr(0, comma) + "," + std::to_string(t);
  }
  test::writeLines(data_ / "frames.csv", lines);
  expectError({"frames.csv:22", "gap of"});
}

TEST_F(BadInputTest, JointsEndEarly) {
  auto lines = test::readLines(data_ / "joints.csv");
  lines.resize(lines.size() / 2);
  test::writeLines(data_ / "joints.csv", lines);
  expectError({"joints.csv", "ends at"});
}

TEST_F(BadInputTest, BadCsvRow) {
  auto lines = test::readLines(data_ / "frames.csv");
  lines[8] = "7,abc";
  test::writeLines(data_ / "frames.csv", lines);
  // The row is bad, so 44 frames are listed and the fault stands for the 45th.
  expectError({"frames.csv:9", "bad row"}, false, 44);
}

TEST_F(BadInputTest, BadJointRow) {
  auto lines = test::readLines(data_ / "joints.csv");
  lines[3] = "0.02,1,2,x,4,5,6,0,";
  test::writeLines(data_ / "joints.csv", lines);
  expectError({"joints.csv:4", "bad row"});
}

TEST_F(BadInputTest, PlainFolderNeedsConfig) {
  const fs::path plain = test::freshDir("plain_no_config");
  fs::copy(data_ / "depth" / "000000.png", plain / "000000.png");
  try {
    processDataset(plain, options(false));
    ADD_FAILURE() << "no error";
  } catch (const dataset::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--config"), std::string::npos) << e.what();
  }
}

/// Writes a truth.csv with the given data rows under a fresh folder.
fs::path truthFile(const std::string& name, const std::vector<std::string>& rows) {
  const fs::path dir = test::freshDir(name);
  std::vector<std::string> lines{
      "frame,timestamp,person_present,person_in_danger,danger_overlap_cells,min_distance_xy_m,"
      "person_visible_cells,robot_moving,carried_object,buttons_pressed,fault"};
  lines.insert(lines.end(), rows.begin(), rows.end());
  test::writeLines(dir / "truth.csv", lines);
  return dir / "truth.csv";
}

// truth.csv's danger_overlap_cells (column 5) is parsed; a value that is not a non-negative
// integer is an InputError naming the file, the line and the column.
TEST(TruthCsv, ParsesDangerOverlapCellsAndRejectsABadValueWithFileAndLine) {
  const auto good = dataset::readTruth(
      truthFile("truth_good", {"0,0.000000,1,0,7,0.5,30,1,,,", "1,0.033333,1,1,120,,40,1,,,"}));
  ASSERT_EQ(good.size(), 2u);
  EXPECT_EQ(good[0].danger_overlap_cells, 7);
  EXPECT_FALSE(good[0].person_in_danger);
  EXPECT_EQ(good[1].danger_overlap_cells, 120);
  EXPECT_TRUE(good[1].person_in_danger);
  for (const std::string bad : {"x", "-1", "2.5", "", "1e3"}) {
    const fs::path path = truthFile(
        "truth_bad", {"0,0.000000,1,0,0,0.5,30,1,,,", "1,0.033333,1,0," + bad + ",0.5,30,1,,,"});
    try {
      dataset::readTruth(path);
      ADD_FAILURE() << "no error for '" << bad << "'";
    } catch (const dataset::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("truth.csv:3"), std::string::npos) << what;
      EXPECT_NE(what.find("danger_overlap_cells"), std::string::npos) << what;
    }
  }
}

// A value too large for 64 bits is a bad value like any other: an InputError naming the file and
// line, not a std::out_of_range escaping from the number conversion.
// FAILS at the time of writing (reported): toIndex() calls std::stoull unguarded.
TEST(TruthCsv, AnOverflowingDangerOverlapCellsIsAnInputError) {
  const fs::path path =
      truthFile("truth_overflow", {"0,0.000000,1,0,99999999999999999999999,0.5,30,1,,,"});
  try {
    dataset::readTruth(path);
    ADD_FAILURE() << "no error";
  } catch (const dataset::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truth.csv:2"), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << typeid(e).name() << ": " << e.what();
  }
}

}  // namespace
}  // namespace cellguard::run
