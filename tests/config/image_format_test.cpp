// config::imageFormat: the formats cellguard lets OpenCV decode are told by their first bytes,
// whatever the file's name; anything else (a file that starts almost as a PNG does, which
// OpenCV's DICOM decoder claims and aborts on) is "".
#include "config/image_format.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace cellguard::config {
namespace {

class ImageFormat : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("cellguard_image_format_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // The format of a file holding `bytes`, named `name` (the name never matters).
  std::string of(const std::string& bytes, const std::string& name = "image.png") {
    const auto file = dir_ / name;
    std::ofstream(file, std::ios::binary) << bytes;
    return imageFormat(file);
  }

  std::filesystem::path dir_;
};

TEST_F(ImageFormat, EachFormatIsToldByItsFirstBytes) {
  const std::string tail(32, '\0');
  EXPECT_EQ(of(std::string("\x89PNG\r\n\x1a\n", 8) + tail), "png");
  EXPECT_EQ(of(std::string("II*\0", 4) + tail, "depth.png"), "tiff");
  EXPECT_EQ(of(std::string("MM\0*", 4) + tail), "tiff");
  EXPECT_EQ(of("\xff\xd8\xff\xe0" + tail, "board.png"), "jpeg");
  EXPECT_EQ(of("BM" + tail), "bmp");
  EXPECT_EQ(of("P5\n512 424\n255\n" + tail), "pnm");
  EXPECT_EQ(of("P2 4 4 255 " + tail), "pnm");
}

TEST_F(ImageFormat, AnythingElseIsNone) {
  // What fuzz_depth_png found OpenCV handing to its DICOM decoder, which aborted.
  EXPECT_EQ(of(std::string("\x89PNG\rDR\0\0\0\x04\0\0\0\x03\x10", 15)), "");
  EXPECT_EQ(of(std::string("\x89PNG", 4)), "");  // too short for the signature
  EXPECT_EQ(of(""), "");
  EXPECT_EQ(of("P7\nWIDTH 4\n"), "");  // PAM
  EXPECT_EQ(of("Pf\n4 4\n-1\n"), "");  // PFM
  EXPECT_EQ(of("#?RADIANCE\n"), "");   // HDR
  EXPECT_EQ(of("DICM"), "");
  EXPECT_EQ(imageFormat(dir_ / "missing.png"), "");
}

}  // namespace
}  // namespace cellguard::config
