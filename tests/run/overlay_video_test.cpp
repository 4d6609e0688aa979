#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include "app/run/overlay.hpp"
#include "tests/run/run_support.hpp"

namespace cellguard::run {
namespace {

namespace fs = std::filesystem;

// Debian 12's OpenCV 4.6 with FFmpeg 5.1 writes MP4 (H.264); the probe must find a format a
// browser plays, or the report has no video.
TEST(OverlayVideoTest, ProbeFindsABrowserFormat) {
  const std::optional<VideoFormat> f = browserVideoFormat();
  ASSERT_TRUE(f.has_value()) << "OpenCV's FFmpeg backend writes neither MP4 (H.264) nor WebM";
  EXPECT_TRUE(f->extension == ".mp4" || f->extension == ".webm") << f->extension;
  EXPECT_EQ(f->mime, f->extension == ".mp4" ? "video/mp4" : "video/webm");
  EXPECT_EQ(browserVideoFormat()->name, f->name);  // probed once, the same answer
}

TEST(OverlayVideoTest, OddSizedFramesAreCroppedToEvenAndCounted) {
  const std::optional<VideoFormat> f = browserVideoFormat();
  ASSERT_TRUE(f.has_value());
  const fs::path file = test::freshDir("overlay_video") / ("v" + f->extension);
  OverlayVideo video;
  ASSERT_TRUE(video.open(file, *f, cv::Size(65, 47), 30.0));
  for (int k = 0; k < 10; ++k) {
    video.write(cv::Mat(47, 65, CV_8UC3, cv::Scalar(20 * k, 100, 200)));
  }
  EXPECT_EQ(video.frames(), 10);
  video.close();
  EXPECT_FALSE(video.isOpen());
  cv::VideoCapture in(file.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(in.isOpened());
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_WIDTH), 64);
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_HEIGHT), 46);
  int frames = 0;
  for (cv::Mat m; in.read(m);) ++frames;
  EXPECT_EQ(frames, 10);
}

}  // namespace
}  // namespace cellguard::run
